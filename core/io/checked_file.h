#pragma once
// Binary artifact files (tables, alias maps, checkpoints): a fixed header
// naming the kind and format version, the payload's size and its XXH3-128
// checksum, then the payload. A file that fails any check is reported as
// corrupt, never trusted; that check is what lets these files skip the fsync
// (Durability::checksummed).

#include <cstdint>
#include <optional>
#include <string>

namespace nefbm {

struct CheckedRead {
  std::optional<std::string> payload;  // empty when the file is missing or corrupt
  std::string problem;                 // why, when it is not usable ("missing", "bad checksum", ...)
};

// kind: up to 8 characters naming the artifact type, e.g. "TABLE", "ALIAS".
void write_checked_file(const std::string& path, const std::string& kind, uint32_t version,
                        const std::string& payload);
CheckedRead read_checked_file(const std::string& path, const std::string& kind, uint32_t version);

// A folder of files as one cache entry (a report's files): `complete`, written
// last, is a checked file listing every other file's name and checksum (not
// temporaries). A folder whose listing or any listed file fails the check is
// not sealed: its producer runs again.
void seal_folder(const std::string& dir);
bool folder_sealed(const std::string& dir);

}  // namespace nefbm
