// `hmloco dataset --checkpoint POLICY` end to end with the shipped terrain walker: the env takes
// the policy's own robot, observations and heightmap grid from its checkpoint (the dataset
// config's differ), and the robots it drives are recorded walking.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "perception/dataset/dataset_reader.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

TEST(DatasetWithAPolicy, TheTerrainWalkerRecordsEpisodesWithItsOwnEnv) {
  const fs::path out =
      fs::temp_directory_path() / ("hmloco_dataset_policy_" + std::to_string(getpid()) + ".h5");
  const std::string policy =
      std::string(HMLOCO_SOURCE_DIR) + "/assets/policies/terrain_walk.h5";
  ASSERT_EQ(RunHmloco({"dataset", "--checkpoint", policy, "--out", out.string(), "--samples", "48",
                       "--set", "env.num_envs=2", "--set", "terrain.types=[flat,stairs_up]",
                       "--set", "env.threads=1", "--set",
                       "dataset.sequence_length=16", "--set", "sensors.depth.width=16", "--set",
                       "sensors.depth.height=12", "--set", "sensors.lidar.points_per_frame=500"}),
            0);
  DatasetReader reader(out.string());
  EXPECT_EQ(reader.info().driver, "policy");
  EXPECT_EQ(reader.info().num_episodes, 3);
  EXPECT_EQ(reader.info().num_frames, 48);
  // The policy walks: its base moves between the first and the last frame of an episode.
  SequenceBatch batch;
  reader.ReadSequence(0, 0, 16, &batch);
  EXPECT_GT((batch.state.col(15) - batch.state.col(0)).norm(), 1e-3);
  // One env per type: both types are in the file (row 0 of terrain is the type's column).
  std::set<int> types;
  for (int e = 0; e < reader.info().num_episodes; ++e) {
    reader.ReadSequence(e, 0, 1, &batch);
    types.insert(batch.terrain(0, 0));
  }
  EXPECT_EQ(types, (std::set<int>{0, 1}));
  fs::remove(out);
}

// Each env of the VecEnv stays on one terrain type, so fewer envs than types would leave types
// out of the dataset without a word (4 envs once recorded no stairs and no boxes at all).
TEST(DatasetWithAPolicy, FewerEnvsThanTerrainTypesIsAnErrorNamingTheMissingTypes) {
  const fs::path out =
      fs::temp_directory_path() / ("hmloco_dataset_policy_few_" + std::to_string(getpid()) + ".h5");
  const std::string policy =
      std::string(HMLOCO_SOURCE_DIR) + "/assets/policies/terrain_walk.h5";
  const Outcome o = RunCapturing(
      {"dataset", "--checkpoint", policy, "--out", out.string(), "--samples", "16", "--set",
       "env.num_envs=2", "--set", "terrain.types=[flat,rough,stairs_up,boxes]", "--set",
       "env.threads=1"});
  EXPECT_NE(o.rc, 0);
  EXPECT_NE(o.err.find("env.num_envs"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("cover 2 of 4 terrain types"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("stairs_up, boxes would never be recorded"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(out));
  // A type with no share is left out on purpose: then 2 envs cover the 2 wanted types.
  const Outcome shared = RunCapturing(
      {"dataset", "--checkpoint", policy, "--out", out.string(), "--samples", "16", "--set",
       "env.num_envs=2", "--set", "terrain.types=[flat,rough,stairs_up]", "--set",
       "terrain.type_shares=[1,0,1]", "--set", "env.threads=1", "--set",
       "dataset.sequence_length=8", "--set", "sensors.depth.width=16", "--set",
       "sensors.depth.height=12", "--set", "sensors.lidar.points_per_frame=500"});
  EXPECT_EQ(shared.rc, 0) << shared.err;
  fs::remove(out);
}

}  // namespace
}  // namespace hmloco::app
