#pragma once
// The one way nefbm writes a file: to a temporary name in the same folder,
// then renamed into place. A reader never sees a partial file under the final
// name, whatever happens to the writer (kill -9 included).
//
// Beneath the results root (confine_writes_to) every folder is opened one
// component at a time from the root's own folder with O_NOFOLLOW, and the
// file is created and renamed relative to its folder's descriptor
// (openat, renameat): a symbolic link at any depth below the root, also one
// swapped in after a check, stops the write instead of leading it out.

#include <stdexcept>
#include <string>
#include <string_view>

namespace nefbm {

// A file that cannot be written (folder full, read-only, over a size limit,
// ...): what() names the path and the system's reason. Not an internal error:
// the run stops and says so (run_graph.h).
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// flush: the data reaches the disk (fsync) before the rename, so even a
// system crash leaves the old file or the whole new one. checksummed: no
// fsync, for files whose reader verifies a checksum and rebuilds on mismatch
// (cache entries), where an fsync per tile would cost more than the tile.
enum class Durability { flush, checksummed };

// The name `path` is written under before its rename:
// <path>.tmp.<host>.<pid>.<n>, unique per machine, process and call, so
// writers on machines sharing a folder (NFS) never share a temporary, and the
// sweep below can tell whose it is. <host> is this machine's name with '.'
// and '/' made '_', so the name splits back into its parts.
std::string temporary_name(const std::string& path);

// The results root of this process ("" for none): every write, folder or link
// whose path (absolute, lexically normal) lies below it, as given or as the
// root resolves, is confined as above. A path outside it (a file the user
// named on the command line) is written by path. The root itself may be a
// link: it is the user's choice.
void confine_writes_to(const std::string& root);

// Creates missing parent folders. Throws WriteError naming the path
// and the system's reason (disk full, read-only, ...); on failure the final
// name is untouched and the temporary is removed.
void write_file_atomically(const std::string& path, std::string_view bytes, Durability d = Durability::flush);

// Creates the folder `path` and its missing parents, confined as above;
// WriteError naming what is in the way (a file, a symbolic link below the
// results root) or the system's reason.
void create_folders(const std::string& path);

// Makes `link` a symbolic link to `target` (written as given), replacing a
// link there in one rename. A real folder (or file) at `link` is left alone
// and refused with a WriteError saying so.
void point_link(const std::string& link, const std::string& target);

// Writes `path` only if nothing is there yet (a hard link of a finished
// temporary, so readers still never see a partial file); returns false,
// writing nothing, when another writer got there first.
bool write_file_once(const std::string& path, std::string_view bytes);

// Removes the file `path` if it is there (confined as above: never a file
// reached through a link out of the results root).
void remove_file(const std::string& path);

// Removes, under `dir` (recursively), the temporaries of this machine's
// writers that are no longer running (their process id is gone): what a
// kill -9 left behind. A pid says nothing of a process on another machine, so
// other machines' temporaries are left alone; a name from before hosts were
// named (<path>.tmp.<pid>[.<n>]) is taken as this machine's. Returns how many
// were removed.
int remove_stale_temporaries(const std::string& dir);

}  // namespace nefbm
