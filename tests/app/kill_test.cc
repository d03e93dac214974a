// kill -9 at a random moment never loses what was already written: the real binary is killed
// mid-training (then resumed and killed again) and mid-recording over an existing dataset; after
// every kill the checkpoint and snapshots load, metrics.csv reads with every iteration once, and
// the existing dataset is byte for byte as it was.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "app/child_process.h"
#include "app/plot/metrics_csv.h"
#include "perception/dataset/dataset_reader.h"
#include "rl/checkpoint.h"
#include "tests/app/read_file.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

// Starts the binary with `args` (output to log), returns its pid.
pid_t Spawn(const std::vector<std::string>& args, const fs::path& log) {
  setenv("OMP_WAIT_POLICY", "passive", 0);
  const pid_t pid = StartProcess(HMLOCO_BINARY, args, log);
  EXPECT_GE(pid, 0) << HMLOCO_BINARY;
  return pid;
}

// Kills `pid` with SIGKILL after `delay` (unless it ended before); returns true if it was killed.
bool KillAfter(pid_t pid, std::chrono::milliseconds delay) {
  std::this_thread::sleep_for(delay);
  const bool alive = ::kill(pid, SIGKILL) == 0;
  int status = 0;
  ::waitpid(pid, &status, 0);
  return alive && WIFSIGNALED(status);
}

// Waits (up to 60 s, so a loaded machine does not fail the test) until `path` exists.
void WaitFor(const fs::path& path) {
  for (int i = 0; i < 6000 && !fs::exists(path); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(fs::exists(path)) << path << " did not appear within 60 s";
}

// Every iteration in metrics.csv once, in order; returns the last.
int CheckMetrics(const fs::path& csv) {
  const plot::MetricsTable t = plot::ReadMetricsCsv(csv.string());
  const std::vector<double>& it = t.Column("iteration");
  for (size_t i = 0; i < it.size(); ++i) EXPECT_EQ(it[i], static_cast<double>(i + 1)) << csv;
  return it.empty() ? 0 : static_cast<int>(it.back());
}

class KillTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmloco_kill_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const std::vector<std::string> kTinyTrain = {
    "--set", "env.num_envs=4",       "--set", "env.threads=1",
    "--set", "ppo.num_steps_per_env=8", "--set", "ppo.num_mini_batches=1",
    "--set", "runner.save_interval=1"};

TEST_F(KillTest, KilledTrainingKeepsLoadableCheckpointsAndEveryIterationOnce) {
  const fs::path run = dir_ / "run";
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> delay_ms(400, 1500);
  int kills = 0;
  for (int trial = 0; trial < 4; ++trial) {
    std::vector<std::string> args;
    if (fs::exists(run / "checkpoint.h5")) {
      args = {"train", "--resume", run.string(), "--set", "ppo.max_iterations=100000"};
    } else {
      args = {"train", "--config", std::string(HMLOCO_SOURCE_DIR) + "/configs/train/flat.yaml",
              "--run-dir", run.string(), "--overwrite", "--set", "ppo.max_iterations=100000"};
      args.insert(args.end(), kTinyTrain.begin(), kTinyTrain.end());
    }
    const bool first = args[1] != "--resume";
    const pid_t pid = Spawn(args, dir_ / "train.log");
    if (first) WaitFor(run / "checkpoint.h5");  // kill mid-training, not mid-start-up
    kills += KillAfter(pid, std::chrono::milliseconds(delay_ms(rng)));
    if (!fs::exists(run / "checkpoint.h5")) continue;  // killed before the first save
    const int saved = rl::ReadCheckpointInfo((run / "checkpoint.h5").string()).iteration;
    EXPECT_GE(saved, 1);
    for (const auto& e : fs::directory_iterator(run)) {
      if (e.path().filename().string().rfind("model_", 0) == 0 && e.path().extension() == ".h5") {
        EXPECT_NO_THROW(rl::LoadPolicy(e.path().string())) << e.path();
      }
    }
    // Rows may run ahead of the checkpoint (the resume trims them), never repeat.
    EXPECT_GE(CheckMetrics(run / "metrics.csv"), saved);
  }
  EXPECT_GE(kills, 3) << ReadAll(dir_ / "train.log");
  ASSERT_TRUE(fs::exists(run / "checkpoint.h5")) << ReadAll(dir_ / "train.log");
  // A last resume runs to its end: one more iteration, every row once.
  const int saved = rl::ReadCheckpointInfo((run / "checkpoint.h5").string()).iteration;
  ASSERT_EQ(WaitProcess(Spawn({"train", "--resume", run.string(), "--set",
                        "ppo.max_iterations=" + std::to_string(saved + 1)},
                       dir_ / "train.log")),
            0)
      << ReadAll(dir_ / "train.log");
  EXPECT_EQ(CheckMetrics(run / "metrics.csv"), saved + 1);
}

TEST_F(KillTest, KilledRecordingLeavesTheExistingDatasetWhole) {
  const fs::path out = dir_ / "data.h5";
  const std::vector<std::string> small = {
      "dataset", "--out", out.string(), "--set", "env.num_envs=2", "--set", "env.threads=1",
      "--set", "terrain.num_levels=2", "--set", "terrain.types=[flat,stairs_up]", "--set",
      "sensors.depth.width=16", "--set", "sensors.depth.height=12", "--set",
      "sensors.lidar.points_per_frame=500", "--set", "dataset.sequence_length=4"};
  std::vector<std::string> first = small;
  first.insert(first.end(), {"--samples", "8"});
  ASSERT_EQ(WaitProcess(Spawn(first, dir_ / "dataset.log")), 0) << ReadAll(dir_ / "dataset.log");
  const std::string before = ReadAll(out);
  ASSERT_FALSE(before.empty());
  std::vector<std::string> longer = small;
  longer.insert(longer.end(), {"--samples", "100000"});
  for (int delay : {100, 600}) {
    fs::remove(out.string() + ".tmp");  // the previous trial's cut recording
    const pid_t pid = Spawn(longer, dir_ / "dataset.log");
    WaitFor(fs::path(out.string() + ".tmp"));  // recording has begun
    EXPECT_TRUE(KillAfter(pid, std::chrono::milliseconds(delay)));
    EXPECT_EQ(ReadAll(out), before) << "the existing dataset changed";
    EXPECT_NO_THROW(DatasetReader reader(out.string()));
  }
}

}  // namespace
}  // namespace hmloco::app
