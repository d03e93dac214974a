// A full disk, simulated with a file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored: every write past
// the limit fails with EFBIG, as ENOSPC would on a small filesystem, without mounting one): the
// real binary exits 1 with the output's name and the OS reason, is not ended by a signal (HDF5
// used to crash at exit on the file it could not close), leaves no temporary behind, and the
// existing output keeps its bytes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/child_process.h"
#include "tests/app/read_file.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

constexpr rlim_t kLimitBytes = 128 * 1024;  // above every log, below every output written here

// Runs the binary with the file-size limit (inherited by the child); returns its exit status.
int RunOnFullDisk(const std::vector<std::string>& args, const fs::path& log) {
  setenv("OMP_WAIT_POLICY", "passive", 0);
  rlimit saved{};
  getrlimit(RLIMIT_FSIZE, &saved);
  const rlimit limited{kLimitBytes, saved.rlim_max};
  EXPECT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  auto* previous = signal(SIGXFSZ, SIG_IGN);  // ignored dispositions survive posix_spawn
  const pid_t pid = StartProcess(HMLOCO_BINARY, args, log);
  signal(SIGXFSZ, previous);
  setrlimit(RLIMIT_FSIZE, &saved);
  return WaitProcess(pid);
}

class FullDiskTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmloco_full_disk_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(Existing()) << "the previous output";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path Existing() const { return dir_ / "out.h5"; }

  // The failure every case must show.
  void ExpectCleanFailure(int status, const fs::path& output, const fs::path& log) {
    const std::string text = ReadAll(log);
    EXPECT_EQ(status, 1) << "1 = a reported error; 128 + n = killed by signal n\n" << text;
    EXPECT_NE(text.find(output.string()), std::string::npos) << text;
    EXPECT_NE(text.find("File too large"), std::string::npos) << "no OS reason:\n" << text;
    EXPECT_FALSE(fs::exists(output.string() + ".tmp")) << "temporary left behind";
  }
  fs::path dir_;
};

TEST_F(FullDiskTest, ExportKeepsTheExistingFileAndNamesTheReason) {
  const fs::path log = dir_ / "export.log";
  const int status = RunOnFullDisk(
      {"export-policy", "--checkpoint",
       std::string(HMLOCO_SOURCE_DIR) + "/assets/policies/flat_walk.h5", "--out",
       Existing().string()},
      log);
  ExpectCleanFailure(status, Existing(), log);
  EXPECT_EQ(ReadAll(Existing()), "the previous output");
}

TEST_F(FullDiskTest, TrainingStopsWithTheCheckpointNamed) {
  const fs::path run = dir_ / "run", log = dir_ / "train.log";
  const int status = RunOnFullDisk(
      {"train", "--config", std::string(HMLOCO_SOURCE_DIR) + "/configs/train/flat.yaml",
       "--run-dir", run.string(), "--set", "env.num_envs=4", "--set", "env.threads=1", "--set",
       "ppo.num_steps_per_env=8", "--set", "ppo.num_mini_batches=1", "--set",
       "ppo.max_iterations=2", "--set", "runner.save_interval=1"},
      log);
  ExpectCleanFailure(status, run / "checkpoint.h5", log);
  EXPECT_FALSE(fs::exists(run / "checkpoint.h5"));
}

TEST_F(FullDiskTest, RecordingKeepsTheExistingDatasetAndNamesTheReason) {
  const fs::path log = dir_ / "dataset.log";
  const int status = RunOnFullDisk(
      {"dataset", "--out", Existing().string(), "--samples", "64", "--set", "env.num_envs=2",
       "--set", "env.threads=1", "--set", "terrain.num_levels=2", "--set",
       "terrain.types=[flat,stairs_up]", "--set", "dataset.sequence_length=16"},
      log);
  ExpectCleanFailure(status, Existing(), log);
  EXPECT_EQ(ReadAll(Existing()), "the previous output");
}

}  // namespace
}  // namespace hmloco::app
