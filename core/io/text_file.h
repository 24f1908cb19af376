#pragma once
// The one reader of a file a user names by path (job specs, scenes,
// materials, meshes, run.json, submit.json): only a regular
// file is read (not a folder, a device such as /dev/zero, a FIFO or a
// socket, which are refused before a byte is read, so none can hang or fill
// memory), and only up to a size limit stated for its kind (jobs/README.md,
// "Limits").

#include <cstddef>
#include <string>

namespace nefbm {

// YAML files (job specs, scenes, materials) and small JSON descriptions
// (run.json, submit.json): the shipped ones are a few KiB. The bound on
// YAML parsing memory rests on it (io/yaml_field.h).
inline constexpr size_t kMaxSpecFileBytes = size_t{1} << 20;
// Data files a scene names (OBJ meshes) and report files copied from the cache.
inline constexpr size_t kMaxDataFileBytes = size_t{1} << 30;

// The file's bytes. An InputError naming the file (line and column 0) when
// it is missing, unreadable, not a regular file, or over `max_bytes`.
std::string read_text_file(const std::string& path, size_t max_bytes = kMaxSpecFileBytes);

// The same checks, for a file the caller streams in bounded memory (eval
// --geometry FILE): an InputError unless `path` is a regular file it can open.
void require_regular_file(const std::string& path);

}  // namespace nefbm
