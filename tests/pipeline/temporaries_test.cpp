// What a kill -9 leaves behind, through the real binary, on a results folder
// that machines share: every run, shard or merge sweeps the temporaries of
// this machine's ended writers, and never another machine's, whose pid says
// nothing here (io/atomic_file.h).

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "io/atomic_file.h"
#include "support/run_command.h"
#include "support/temp_files.h"

namespace nefbm {

using test::run_nefbm;

namespace fs = std::filesystem;

TEST(Temporaries, EveryRunSweepsThisMachinesEndedWritersAndNoOtherMachines) {
  test::SpecDir d("temporaries");
  d.write("lambert.yaml", "camera: {position: [0, -4, 0], look_at: [0, 0, 0]}\nimage: {width: 16, height: 16}\n"
                          "lights: [{type: environment, radiance: [1, 1, 1]}]\n"
                          "objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]\n");
  const std::string job = d.write("job.yaml", "job: small\nscenes:\n  - scene: lambert.yaml\n    spp: 1\n    tile: 4\n");
  const std::string results = d.path + "/res", tiles = results + "/cache/tile/";
  const pid_t ended = ::fork();  // a pid no process here has
  if (ended == 0) ::_exit(0);
  ::waitpid(ended, nullptr, 0);
  const std::string probe = temporary_name("x"), host = probe.substr(6, probe.find('.', 6) - 6);
  const std::string mine = tiles + "0123.tile.tmp." + host + "." + std::to_string(ended) + ".0",
                    old = tiles + "4567.tile.tmp." + std::to_string(ended) + ".0",  // named before hosts were
                    theirs = tiles + "89ab.tile.tmp.other-node." + std::to_string(ended) + ".0";
  fs::create_directories(tiles);
  for (const std::string& t : {mine, old, theirs}) test::write_bytes(t, "half a tile");
  // A shard, which may run beside shards on other machines, sweeps too.
  ASSERT_EQ(run_nefbm("--results " + results + " run " + job + " --run-id s --shard 0/2").status, 0);
  EXPECT_FALSE(fs::exists(mine));
  EXPECT_FALSE(fs::exists(old));
  EXPECT_TRUE(fs::exists(theirs));
  ASSERT_EQ(run_nefbm("--results " + results + " run " + job + " --run-id s --shard 1/2").status, 0);
  ASSERT_EQ(run_nefbm("merge " + results + "/small/s").status, 0);
  EXPECT_TRUE(fs::exists(theirs)) << "another machine's temporary was taken";
}

}  // namespace nefbm
