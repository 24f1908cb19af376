#pragma once
// Binary artifact files (tables, alias maps, checkpoints): a fixed header
// naming the kind and format version, the key the file was made for, the
// payload's size and its XXH3-128 checksum (over the key and the payload),
// then the payload. A file that fails any check is reported as corrupt, never
// trusted; that check is what lets these files skip the fsync
// (Durability::checksummed). A file made for another key (copied over this
// one, or written by `tabulate --out` under another's name) is a miss.
//
// The checks stop accidents, not someone who can write the cache: a writer
// can make a file with any key and checksum. So a file, or the folder it is
// in, owned by another user or writable by others (or by a group that is not
// the owner's own user-private group) is refused unless the cache is declared
// shared (NEFBM_SHARED_CACHE=1; jobs/README.md, "The cache").

#include <cstdint>
#include <optional>
#include <string>

#include "util/hash.h"

namespace nefbm {

struct CheckedRead {
  std::optional<std::string> payload;  // empty when the file is missing, corrupt or another key's
  std::string problem;                 // why, when it is not usable ("missing", "bad checksum", ...)
};

// The header's own layout version, bumped when its bytes change (2: the key).
inline constexpr uint32_t kCheckedHeaderVersion = 2;

// kind: up to 8 characters naming the artifact type, e.g. "TABLE", "ALIAS".
// key: what the file was made for (zero for a file with no key).
void write_checked_file(const std::string& path, const std::string& kind, uint32_t version,
                        const std::string& payload, const Hash128& key);
// Throws InputError (exit status 2) for a file or folder another user could
// have written (above), unless the cache is shared.
CheckedRead read_checked_file(const std::string& path, const std::string& kind, uint32_t version, const Hash128& key);

// Refuses `path` (a file or folder, if it exists) with an InputError when it
// is owned by another user or writable by others, unless NEFBM_SHARED_CACHE=1.
void require_trusted(const std::string& path);

// A folder of files as one cache entry (a report's files): `complete`, written
// last, is a checked file listing every other file's name and checksum (not
// temporaries), keyed by the folder's name (a report's key), so a folder
// copied over another's is not sealed. A folder whose listing or any listed file fails the check is
// not sealed: its producer runs again.
void seal_folder(const std::string& dir);
bool folder_sealed(const std::string& dir);

}  // namespace nefbm
