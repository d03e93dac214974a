// hmloco train --init-from end to end: a blind flat policy warm-starts the heightmap terrain
// recipe (the new checkpoint records its source), and bad inputs (a missing file, other hidden
// sizes, --resume with --init-from) fail before anything in the run directory is touched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rl/checkpoint.h"
#include "tests/app/read_file.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTiny = TinyTrainSets("[flat,stairs_up]");

std::string Config(const std::string& name) {
  return std::string(HMLOCO_SOURCE_DIR) + "/configs/train/" + name;
}

int Train(const std::string& config, const fs::path& dir, std::vector<std::string> extra) {
  std::vector<std::string> args = {"train", "--config", Config(config), "--run-dir", dir.string()};
  args.insert(args.end(), kTiny.begin(), kTiny.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return RunHmloco(args);
}

class TrainInitFrom : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmloco_init_from_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TrainInitFrom, BlindFlatPolicyStartsTheHeightmapRecipe) {
  ASSERT_EQ(Train("flat.yaml", dir_ / "flat", {}), 0);
  const std::string source = (dir_ / "flat" / "checkpoint.h5").string();
  ASSERT_EQ(Train("terrain.yaml", dir_ / "terrain", {"--init-from", source}), 0);
  const rl::CheckpointInfo info = rl::ReadCheckpointInfo((dir_ / "terrain" / "checkpoint.h5").string());
  EXPECT_EQ(info.contract.GetString("init_from"), source);
  EXPECT_EQ(info.iteration, 1);  // counters start fresh
  const std::string log = ReadAll(dir_ / "terrain" / "log.txt");
  EXPECT_NE(log.find("zero-initialised heightmap"), std::string::npos) << log;

  // The checkpoint carries each env's curriculum level, for a resume to continue from.
  EXPECT_EQ(info.curriculum_levels.size(), 4u);
  // A resume of the warm-started run keeps saying where it came from.
  ASSERT_EQ(RunHmloco({"train", "--resume", (dir_ / "terrain").string(), "--set",
                       "ppo.max_iterations=2"}),
            0);
  EXPECT_EQ(rl::ReadCheckpointInfo((dir_ / "terrain" / "checkpoint.h5").string())
                .contract.GetString("init_from"),
            source);
}

TEST_F(TrainInitFrom, BadInputsFailBeforeTheRunDirectoryIsTouched) {
  ASSERT_EQ(Train("flat.yaml", dir_ / "flat", {}), 0);
  const std::string source = (dir_ / "flat" / "checkpoint.h5").string();
  // An existing run directory with a file of its own.
  const fs::path run = dir_ / "existing";
  fs::create_directories(run);
  std::ofstream(run / "notes.txt") << "keep me";

  auto expect_untouched = [&] {
    EXPECT_EQ(ReadAll(run / "notes.txt"), "keep me");
    EXPECT_FALSE(fs::exists(run / "config.yaml"));
    EXPECT_FALSE(fs::exists(run / "checkpoint.h5"));
    EXPECT_FALSE(fs::exists(run / "log.txt"));
  };
  EXPECT_NE(Train("terrain.yaml", run, {"--init-from", (dir_ / "missing.h5").string()}), 0);
  expect_untouched();
  EXPECT_NE(Train("terrain.yaml", run,
                  {"--init-from", source, "--set", "policy.actor_hidden_dims=[64,32]"}),
            0);
  expect_untouched();
  std::ofstream(dir_ / "junk.h5") << "not hdf5";
  EXPECT_NE(Train("terrain.yaml", run, {"--init-from", (dir_ / "junk.h5").string()}), 0);
  expect_untouched();
  EXPECT_NE(RunHmloco({"train", "--resume", (dir_ / "flat").string(), "--init-from", source}), 0);
  // Another action scale or control rate: the copied actions would mean something else.
  for (const char* set : {"robot.action_scale=0.5", "sim.decimation=2"}) {
    std::vector<std::string> args = {"train", "--config", Config("terrain.yaml"), "--run-dir",
                                     run.string(), "--init-from", source};
    args.insert(args.end(), kTiny.begin(), kTiny.end());
    args.insert(args.end(), {"--set", set});
    const Outcome result = RunCapturing(args);
    EXPECT_NE(result.rc, 0) << set;
    const std::string text = set, key = text.substr(text.find('.') + 1, text.find('=') - text.find('.') - 1);
    EXPECT_NE(result.err.find(source), std::string::npos) << result.err;
    EXPECT_NE(result.err.find(key + " is "), std::string::npos) << result.err;
    expect_untouched();
  }
}

}  // namespace
}  // namespace hmloco::app
