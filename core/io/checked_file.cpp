#include "io/checked_file.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/atomic_file.h"
#include "util/hash.h"

namespace nefbm {

namespace {
constexpr char kMagic[8] = {'N', 'E', 'F', 'B', 'M', 'A', 'R', 'T'};

// The kind padded with zeros to 8 bytes (longer kinds are cut).
void put_kind(char (&dst)[8], const std::string& kind) {
  std::memset(dst, 0, 8);
  std::memcpy(dst, kind.data(), std::min<size_t>(kind.size(), 8));
}

struct Header {
  char magic[8];
  char kind[8];
  uint32_t version;
  uint32_t reserved;
  uint64_t payload_size;
  uint64_t checksum_lo, checksum_hi;
};
static_assert(sizeof(Header) == 48);

constexpr uint32_t kSealVersion = 1;

std::optional<std::string> read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

void write_checked_file(const std::string& path, const std::string& kind, uint32_t version,
                        const std::string& payload) {
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  put_kind(h.kind, kind);
  h.version = version;
  h.payload_size = payload.size();
  const Hash128 sum = hash_bytes(payload.data(), payload.size());
  h.checksum_lo = sum.lo;
  h.checksum_hi = sum.hi;
  std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
  bytes += payload;
  write_file_atomically(path, bytes, Durability::checksummed);
}

CheckedRead read_checked_file(const std::string& path, const std::string& kind, uint32_t version) {
  const std::optional<std::string> file = read_whole(path);
  if (!file) return {std::nullopt, "missing"};
  const std::string& bytes = *file;
  if (bytes.size() < sizeof(Header)) return {std::nullopt, "truncated header"};
  Header h;
  std::memcpy(&h, bytes.data(), sizeof h);
  char want_kind[8];
  put_kind(want_kind, kind);
  if (std::memcmp(h.magic, kMagic, 8) != 0) return {std::nullopt, "not an nefbm artifact"};
  if (std::memcmp(h.kind, want_kind, 8) != 0) return {std::nullopt, "wrong artifact kind"};
  if (h.version != version) return {std::nullopt, "format version " + std::to_string(h.version)};
  if (h.payload_size != bytes.size() - sizeof h) return {std::nullopt, "wrong size"};
  std::string payload = bytes.substr(sizeof h);
  const Hash128 sum = hash_bytes(payload.data(), payload.size());
  if (sum.lo != h.checksum_lo || sum.hi != h.checksum_hi) return {std::nullopt, "bad checksum"};
  return {std::move(payload), ""};
}

void seal_folder(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && name != "complete" && name.find(".tmp.") == std::string::npos) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  std::string listing;
  for (const std::string& name : names) {
    const std::optional<std::string> bytes = read_whole(dir + "/" + name);
    if (!bytes) throw std::runtime_error("cannot read " + dir + "/" + name + " back to seal it");
    listing += name + "\t" + hash_bytes(bytes->data(), bytes->size()).hex() + "\n";
  }
  write_checked_file(dir + "/complete", "FOLDER", kSealVersion, listing);
}

bool folder_sealed(const std::string& dir) {
  const CheckedRead r = read_checked_file(dir + "/complete", "FOLDER", kSealVersion);
  if (!r.payload) return false;
  std::istringstream lines(*r.payload);
  std::string name, sum;
  while (std::getline(lines, name, '\t') && std::getline(lines, sum)) {
    const std::optional<std::string> bytes = read_whole(dir + "/" + name);
    if (!bytes || hash_bytes(bytes->data(), bytes->size()).hex() != sum) return false;
  }
  return true;
}

}  // namespace nefbm
