// Checked artifact files: nefbm::read_checked_file on a file holding the
// input's bytes after the first, read for the key kKey. The first byte
// steers: bits 1-2 pick the kind asked for (TABLE, ALIAS, TILE, CHECKPT), bit
// 3 the version (1 or 2), bit 4 writes kKey into the header's key, and bit 0
// patches a valid XXH3-128 checksum (of the header's key and the payload)
// into the header (when there is one), so inputs get past the key and the
// checksum to the other checks. An accepted file must give back exactly the
// bytes after its header.

#include <cstring>

#include "fuzz_support.h"
#include "io/checked_file.h"
#include "util/hash.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* const kinds[] = {"TABLE", "ALIAS", "TILE", "CHECKPT"};
  static const std::string path = (nefbm_fuzz::scratch_dir() / "artifact.bin").string();
  const uint8_t flags = data[0];
  std::string file = nefbm_fuzz::bytes(data + 1, size - 1);
  // magic, kind, version, header version, payload size, key (at 32), checksum (at 48)
  constexpr size_t kHeader = 64;
  static const nefbm::Hash128 kKey = nefbm::hash_bytes("fuzz", 4);
  if ((flags & 16) && file.size() >= kHeader) {
    std::memcpy(file.data() + 32, &kKey.lo, 8);
    std::memcpy(file.data() + 40, &kKey.hi, 8);
  }
  if ((flags & 1) && file.size() >= kHeader) {
    nefbm::Hash128 key;
    std::memcpy(&key.lo, file.data() + 32, 8);
    std::memcpy(&key.hi, file.data() + 40, 8);
    nefbm::Hasher h;
    h.add(key.lo).add(key.hi).add(std::string_view(file).substr(kHeader));
    const nefbm::Hash128 sum = h.digest();
    std::memcpy(file.data() + 48, &sum.lo, 8);
    std::memcpy(file.data() + 56, &sum.hi, 8);
  }
  nefbm_fuzz::write_file(path, file);
  return nefbm_fuzz::guarded([&] {
    const nefbm::CheckedRead r = nefbm::read_checked_file(path, kinds[(flags >> 1) & 3], (flags & 8) ? 2 : 1, kKey);
    if (r.payload && (file.size() < kHeader || *r.payload != file.substr(kHeader))) {
      std::fprintf(stderr, "nefbm-fuzz: accepted payload differs from the file's\n");
      std::abort();
    }
    if (!r.payload && r.problem.empty()) {
      std::fprintf(stderr, "nefbm-fuzz: refused without a problem\n");
      std::abort();
    }
  });
}
