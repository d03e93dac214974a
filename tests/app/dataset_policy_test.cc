// `hmloco dataset --checkpoint POLICY` end to end with the shipped terrain walker: the env takes
// the policy's own robot, observations and heightmap grid from its checkpoint (the dataset
// config's differ), and the robots it drives are recorded walking.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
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
                       "--set", "env.num_envs=2", "--set", "env.threads=1", "--set",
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
  fs::remove(out);
}

}  // namespace
}  // namespace hmloco::app
