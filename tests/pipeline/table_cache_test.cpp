#include "table_cache.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "io/material_file.h"
#include "support/temp_files.h"
#include "util/error.h"

namespace nefbm {

namespace {
const char* kMaterial = R"(id: "7001"
name: Cache Test
category: paint
reference:
  - wavelength_um: 0.55
    n: 1.5
    k: 0.0
    first_surface:
      gaussian: {B: 0.2, s: 0.1}
    rho_d: 0.05
    rho_v: 0.01
    tau_deg: 20
    omega_deg: 40
)";

struct CacheDir : test::TempDir {
  CacheDir() : test::TempDir("cache") {}
};
}  // namespace

TEST(TableCache, SecondRequestComesFromTheCache) {
  CacheDir dir;
  const Material m = parse_material(kMaterial, "m.yaml").material;
  const TableCache cache(dir.path);
  const Channel& g = *find_default_channel("G");
  const TableArtifact first = cache.get(m, g, {8, 8, 16}, true);
  EXPECT_FALSE(first.table_cached);
  EXPECT_FALSE(first.alias_cached);
  const TableArtifact second = cache.get(m, g, {8, 8, 16}, true);
  EXPECT_TRUE(second.table_cached);
  EXPECT_TRUE(second.alias_cached);
  EXPECT_EQ(second.build_seconds, 0.0);
  EXPECT_EQ(first.table->values(), second.table->values());
  const Vec3 wr = direction(Degrees(20), Degrees(0)), wi = direction(Degrees(25), Degrees(175));
  EXPECT_EQ(first.sampler->pdf(first.sampler->receiver(wr), wi), second.sampler->pdf(second.sampler->receiver(wr), wi));
}

TEST(TableCache, CorruptEntriesAreRebuiltNotTrusted) {
  CacheDir dir;
  const Material m = parse_material(kMaterial, "m.yaml").material;
  const TableCache cache(dir.path);
  const Channel& g = *find_default_channel("G");
  const TableArtifact first = cache.get(m, g, {8, 8, 16}, true);
  for (const std::string& path : {first.table_path, first.alias_path}) {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x7f');
  }
  const TableArtifact again = cache.get(m, g, {8, 8, 16}, true);
  EXPECT_FALSE(again.table_cached);
  EXPECT_NE(again.notes.find("bad checksum"), std::string::npos) << again.notes;
  EXPECT_EQ(again.table->values(), first.table->values());
  EXPECT_TRUE(cache.get(m, g, {8, 8, 16}, true).table_cached);  // healed
}

TEST(TableCache, KeyCoversBytesChannelAndResolution) {
  const Material a = parse_material(kMaterial, "a.yaml").material;
  const Material b = parse_material(std::string(kMaterial) + "# a comment\n", "b.yaml").material;
  const Channel& g = *find_default_channel("G");
  const Channel& r = *find_default_channel("R");
  const Hash128 k = TableCache::table_key(a, g, {8, 8, 16});
  EXPECT_EQ(k, TableCache::table_key(parse_material(kMaterial, "elsewhere.yaml").material, g, {8, 8, 16}));
  EXPECT_NE(k, TableCache::table_key(b, g, {8, 8, 16}));
  EXPECT_NE(k, TableCache::table_key(a, r, {8, 8, 16}));
  EXPECT_NE(k, TableCache::table_key(a, g, {8, 8, 17}));
  EXPECT_NE(TableCache::alias_key(k), k);
}

// A valid table and alias file of one material copied over another's: a
// miss, rebuilt and said, never served. Before the key was in the header
// both were trusted and images changed silently.
TEST(TableCache, AnotherKeysFileIsAMissAndRebuilt) {
  CacheDir dir;
  const Material a = parse_material(kMaterial, "a.yaml").material;
  const Material b = parse_material(std::string(kMaterial) + "# another material\n", "b.yaml").material;
  const TableCache cache(dir.path);
  const Channel& g = *find_default_channel("G");
  const TableArtifact ta = cache.get(a, g, {8, 8, 16}, true);
  const TableArtifact tb = cache.get(b, g, {8, 8, 16}, true);
  std::filesystem::copy_file(ta.table_path, tb.table_path, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(ta.alias_path, tb.alias_path, std::filesystem::copy_options::overwrite_existing);
  const TableArtifact again = cache.get(b, g, {8, 8, 16}, true);
  EXPECT_FALSE(again.table_cached);
  EXPECT_FALSE(again.alias_cached);
  EXPECT_NE(again.notes.find(tb.table_path + ": table rebuilt: made for another key"), std::string::npos) << again.notes;
  EXPECT_NE(again.notes.find(tb.alias_path + ": alias maps rebuilt: made for another key"), std::string::npos) << again.notes;
  const TableArtifact healed = cache.get(b, g, {8, 8, 16}, true);
  EXPECT_TRUE(healed.table_cached && healed.alias_cached);
  EXPECT_TRUE(healed.notes.empty()) << healed.notes;  // said once
}

// A cache file or folder another user could write is refused unless the
// cache is declared shared.
TEST(TableCache, ACacheWritableByOthersIsRefusedUnlessShared) {
  namespace fs = std::filesystem;
  CacheDir dir;
  const Material m = parse_material(kMaterial, "m.yaml").material;
  const TableCache cache(dir.path);
  const Channel& g = *find_default_channel("G");
  const TableArtifact first = cache.get(m, g, {8, 8, 16}, false);
  for (const std::string& path : {first.table_path, fs::path(first.table_path).parent_path().string(), dir.path}) {
    const fs::perms before = fs::status(path).permissions();
    fs::permissions(path, fs::perms::others_write, fs::perm_options::add);
    try {
      cache.get(m, g, {8, 8, 16}, false);
      ADD_FAILURE() << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.location().file, path);
      EXPECT_NE(e.message().find("is writable by every user"), std::string::npos) << e.what();
      EXPECT_NE(e.message().find("NEFBM_SHARED_CACHE=1"), std::string::npos) << e.what();
    }
    ::setenv("NEFBM_SHARED_CACHE", "1", 1);
    EXPECT_TRUE(cache.get(m, g, {8, 8, 16}, false).table_cached) << path;
    ::unsetenv("NEFBM_SHARED_CACHE");
    fs::permissions(path, before);
  }
}

// A cache file owned by another user is refused the same way. Changing a
// file's owner takes root, which the suite runs as (CI, tests/run as root).
TEST(TableCache, ACacheFileOwnedByAnotherUserIsRefusedUnlessShared) {
  if (::geteuid() != 0) GTEST_SKIP() << "giving a file to another user takes root";
  CacheDir dir;
  const Material m = parse_material(kMaterial, "m.yaml").material;
  const TableCache cache(dir.path);
  const Channel& g = *find_default_channel("G");
  const TableArtifact first = cache.get(m, g, {8, 8, 16}, false);
  constexpr uid_t kNobody = 65534;
  ASSERT_EQ(::chown(first.table_path.c_str(), kNobody, static_cast<gid_t>(-1)), 0);
  try {
    cache.get(m, g, {8, 8, 16}, false);
    ADD_FAILURE() << "a file of user " << kNobody << " was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location().file, first.table_path);
    EXPECT_NE(e.message().find("is owned by user 65534, not by you"), std::string::npos) << e.what();
  }
  ::setenv("NEFBM_SHARED_CACHE", "1", 1);
  EXPECT_TRUE(cache.get(m, g, {8, 8, 16}, false).table_cached);
  ::unsetenv("NEFBM_SHARED_CACHE");
}

}  // namespace nefbm
