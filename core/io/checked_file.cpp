#include "io/checked_file.h"

#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "io/atomic_file.h"
#include "util/error.h"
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
  uint32_t header_version;  // 0 in the files before the key was stored
  uint64_t payload_size;
  uint64_t key_lo, key_hi;
  uint64_t checksum_lo, checksum_hi;
};
static_assert(sizeof(Header) == 64);

constexpr uint32_t kSealVersion = 1;

// A sealed folder's key: its name, which in the cache is the report's key.
Hash128 folder_key(const std::string& dir) {
  const std::string name = std::filesystem::path(dir).lexically_normal().filename().string();
  return hash_bytes(name.data(), name.size());
}

Hash128 checksum(const Hash128& key, std::string_view payload) {
  Hasher h;
  h.add(key.lo).add(key.hi).add(payload);
  return h.digest();
}

bool shared_cache() {
  const char* v = std::getenv("NEFBM_SHARED_CACHE");
  return v != nullptr && std::string_view(v) == "1";
}

// The user's own user-private group (named as the user, no other member), if
// it has one: a group-writable file of that group is writable by the user alone.
std::optional<gid_t> private_group() {
  static const std::optional<gid_t> gid = []() -> std::optional<gid_t> {
    std::vector<char> buf(1 << 16);
    struct passwd pw, *pwp = nullptr;
    if (::getpwuid_r(::geteuid(), &pw, buf.data(), buf.size(), &pwp) != 0 || !pwp) return std::nullopt;
    const std::string user = pw.pw_name;
    const gid_t g = pw.pw_gid;
    struct group gr, *grp = nullptr;
    if (::getgrgid_r(g, &gr, buf.data(), buf.size(), &grp) != 0 || !grp || user != gr.gr_name) return std::nullopt;
    for (char** m = gr.gr_mem; *m; ++m)
      if (user != *m) return std::nullopt;
    return g;
  }();
  return gid;
}

// Why `st` is a file or folder another user could have written, or "".
std::string untrusted(const struct stat& st) {
  if (st.st_uid != ::geteuid())
    return "is owned by user " + std::to_string(st.st_uid) + ", not by you (user " + std::to_string(::geteuid()) + ")";
  if (st.st_mode & S_IWOTH) return "is writable by every user";
  if ((st.st_mode & S_IWGRP) && private_group() != st.st_gid)
    return "is writable by the group " + std::to_string(st.st_gid);
  return "";
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw InputError({path, 0, 0}, "cache",
                   why + ": another user could have put any table, tile or report in it; make it yours and not "
                         "writable by others, or set NEFBM_SHARED_CACHE=1 if the cache is shared on purpose "
                         "(jobs/README.md, \"The cache\")");
}

std::optional<std::string> read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

void require_trusted(const std::string& path) {
  if (shared_cache()) return;
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return;
  if (const std::string why = untrusted(st); !why.empty()) refuse(path, why);
}

void write_checked_file(const std::string& path, const std::string& kind, uint32_t version,
                        const std::string& payload, const Hash128& key) {
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  put_kind(h.kind, kind);
  h.version = version;
  h.header_version = kCheckedHeaderVersion;
  h.payload_size = payload.size();
  h.key_lo = key.lo;
  h.key_hi = key.hi;
  const Hash128 sum = checksum(key, payload);
  h.checksum_lo = sum.lo;
  h.checksum_hi = sum.hi;
  std::string bytes(reinterpret_cast<const char*>(&h), sizeof h);
  bytes += payload;
  write_file_atomically(path, bytes, Durability::checksummed);
}

CheckedRead read_checked_file(const std::string& path, const std::string& kind, uint32_t version, const Hash128& key) {
  require_trusted(std::filesystem::path(path).parent_path().string());
  require_trusted(path);
  const std::optional<std::string> file = read_whole(path);
  if (!file) return {std::nullopt, "missing"};
  const std::string& bytes = *file;
  const size_t old_header = 48;  // the layout before header version 2, to name an old file as such
  if (bytes.size() < old_header) return {std::nullopt, "truncated header"};
  Header h{};
  std::memcpy(&h, bytes.data(), std::min(sizeof h, bytes.size()));
  char want_kind[8];
  put_kind(want_kind, kind);
  if (std::memcmp(h.magic, kMagic, 8) != 0) return {std::nullopt, "not an nefbm artifact"};
  if (std::memcmp(h.kind, want_kind, 8) != 0) return {std::nullopt, "wrong artifact kind"};
  if (h.header_version != kCheckedHeaderVersion)
    return {std::nullopt, "header version " + std::to_string(h.header_version) + " (written by another nefbm)"};
  if (bytes.size() < sizeof h) return {std::nullopt, "truncated header"};
  if (h.version != version) return {std::nullopt, "format version " + std::to_string(h.version)};
  if (h.payload_size != bytes.size() - sizeof h) return {std::nullopt, "wrong size"};
  std::string payload = bytes.substr(sizeof h);
  const Hash128 sum = checksum({h.key_lo, h.key_hi}, payload);
  if (sum.lo != h.checksum_lo || sum.hi != h.checksum_hi) return {std::nullopt, "bad checksum"};
  if (h.key_lo != key.lo || h.key_hi != key.hi)
    return {std::nullopt, "made for another key (" + Hash128{h.key_lo, h.key_hi}.hex() + ")"};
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
  write_checked_file(dir + "/complete", "FOLDER", kSealVersion, listing, folder_key(dir));
}

bool folder_sealed(const std::string& dir) {
  const CheckedRead r = read_checked_file(dir + "/complete", "FOLDER", kSealVersion, folder_key(dir));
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
