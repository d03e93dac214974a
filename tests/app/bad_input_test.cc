// The bad-input corpus (docs/reliability.md): each case runs the real CLI on a bad input and
// expects a non-zero exit, a message naming the file or field, and every pre-existing file
// byte for byte as it was. Covered: outputs that are inputs (by file identity, "./" included),
// a run directory that holds a run, --resume with --set that changes the env, a spent
// max_iterations or a snapshot to go back to, a directory in use by another process, NaN
// weights in a policy file, metrics rows after the checkpoint (a kill between two saves), a
// policy run on an env of another contract (action scale, decimation, swapped terms), command-
// line numbers out of range and a directory given as --config.
#include <gtest/gtest.h>

#include <H5Cpp.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "app/run_directory.h"
#include "policy/nn/hdf5_io.h"
#include "rl/checkpoint.h"
#include "tests/app/read_file.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

// Every regular file under `dir` with its size and a hash of its bytes (readable when a test
// fails); run.lock, which names its latest owner, aside.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != "run.lock") {
      const std::string bytes = ReadAll(e.path());
      files[e.path().string()] =
          std::to_string(bytes.size()) + " bytes, hash " +
          std::to_string(std::hash<std::string>{}(bytes));
    }
  }
  return files;
}

// The iteration column of a metrics.csv, row by row.
std::vector<int> Iterations(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<int> iterations;
  while (std::getline(in, line)) iterations.push_back(std::stoi(line.substr(0, line.find(','))));
  return iterations;
}

void ExpectFailureNaming(const Outcome& o, const std::vector<std::string>& parts) {
  EXPECT_NE(o.rc, 0);
  for (const std::string& p : parts) {
    EXPECT_NE(o.err.find(p), std::string::npos) << "message lacks '" << p << "':\n" << o.err;
  }
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmloco_bad_input_test_" + std::to_string(::getpid()) +
                                        "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A tiny flat run in dir_/name (save_interval 1: model_1.h5 too).
  fs::path TrainRun(const std::string& name, std::vector<std::string> extra = {}) {
    const fs::path run = dir_ / name;
    std::vector<std::string> args = {"train", "--config",
                                     std::string(HMLOCO_SOURCE_DIR) + "/configs/train/flat.yaml",
                                     "--run-dir", run.string(), "--set", "runner.save_interval=1"};
    const std::vector<std::string> tiny = TinyTrainSets();
    args.insert(args.end(), tiny.begin(), tiny.end());
    args.insert(args.end(), extra.begin(), extra.end());
    EXPECT_EQ(RunHmloco(args), 0);
    // In-process, the run's logger would stay installed and log the next commands' errors into
    // its log.txt: back to a console logger, as a new process would start.
    spdlog::set_default_logger(
        std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::stderr_sink_mt>()));
    return run;
  }

  fs::path dir_;
};

TEST_F(BadInput, AnOutputThatIsAnInputIsRefusedByFileIdentity) {
  const fs::path run = TrainRun("run");
  const std::string checkpoint = (run / "checkpoint.h5").string();
  const std::string same = (run / "." / "checkpoint.h5").string();  // another string, same file
  const auto before = Snapshot(dir_);
  ExpectFailureNaming(RunCapturing({"export-policy", "--checkpoint", checkpoint, "--out", same}),
                      {same, "--out is the same file as --checkpoint"});
  ExpectFailureNaming(RunCapturing({"dataset", "--checkpoint", checkpoint, "--out", same}),
                      {"--out is the same file as --checkpoint"});
  ExpectFailureNaming(RunCapturing({"render", "--checkpoint", checkpoint, "--out", same}),
                      {"--out is the same file as --checkpoint"});
  ExpectFailureNaming(RunCapturing({"render", "--checkpoint", checkpoint, "--out",
                           (dir_ / "v.mp4").string(), "--strip", same}),
                      {"--strip is the same file as --checkpoint"});
  fs::create_symlink(checkpoint, dir_ / "link.h5");
  ExpectFailureNaming(RunCapturing({"export-policy", "--checkpoint", (dir_ / "link.h5").string(), "--out",
                           checkpoint}),
                      {"--out is the same file as --checkpoint"});
  fs::remove(dir_ / "link.h5");
  EXPECT_EQ(Snapshot(dir_), before);
}

TEST_F(BadInput, ARunDirectoryThatHoldsARunIsNotOverwrittenWithoutBeingAsked) {
  const fs::path run = TrainRun("run");
  const auto before = Snapshot(dir_);
  std::vector<std::string> args = {"train", "--config",
                                   std::string(HMLOCO_SOURCE_DIR) + "/configs/train/flat.yaml",
                                   "--run-dir", run.string()};
  const std::vector<std::string> tiny = TinyTrainSets();
  args.insert(args.end(), tiny.begin(), tiny.end());
  ExpectFailureNaming(RunCapturing(args), {run.string(), "holds a run", "--resume", "--overwrite"});
  EXPECT_EQ(Snapshot(dir_), before);

  // --overwrite starts a new run in its place: one header, one row for iteration 1.
  std::ofstream(run / "notes.txt") << "not a run file";
  args.push_back("--overwrite");
  ASSERT_EQ(RunHmloco(args), 0);
  const std::string metrics = ReadAll(run / "metrics.csv");
  EXPECT_EQ(std::count(metrics.begin(), metrics.end(), '\n'), 2) << metrics;
  EXPECT_FALSE(fs::exists(run / "model_1.h5"));  // the old run's snapshot went with it
  EXPECT_EQ(ReadAll(run / "notes.txt"), "not a run file");
}

TEST_F(BadInput, AResumeThatWouldChangeTheRunIsRefusedBeforeAnythingIsWritten) {
  const fs::path run = TrainRun("run");
  const auto before = Snapshot(dir_);
  ExpectFailureNaming(RunCapturing({"train", "--resume", run.string(), "--set", "env.num_envs=8"}),
                      {"env.num_envs=8", "keeps its env and networks", "--init-from"});
  ExpectFailureNaming(RunCapturing({"train", "--resume", run.string(), "--set",
                           "policy.actor_hidden_dims=[8]"}),
                      {"keeps its env and networks"});
  // The budget is spent: max_iterations 1 at iteration 1.
  ExpectFailureNaming(RunCapturing({"train", "--resume", run.string()}),
                      {"ppo.max_iterations", "not above the iteration 1"});
  ExpectFailureNaming(RunCapturing({"train", "--resume", (run / "missing_model.h5").string()}),
                      {"missing_model.h5", "--resume needs a run directory"});
  ExpectFailureNaming(RunCapturing({"train", "--resume", run.string(), "--run-dir", run.string()}),
                      {"--resume names its run directory"});
  EXPECT_EQ(Snapshot(dir_), before);
}

TEST_F(BadInput, AResumeFromACheckpointOfAnotherRobotOrEnvIsRefused) {
  const fs::path run = TrainRun("run");
  // Another run whose robot differs in its action scale only (same sizes everywhere).
  const fs::path other = TrainRun("other", {"--set", "robot.action_scale=0.5"});
  fs::copy_file(other / "checkpoint.h5", run / "checkpoint.h5",
                fs::copy_options::overwrite_existing);
  const auto before = Snapshot(run);
  ExpectFailureNaming(
      RunCapturing({"train", "--resume", run.string(), "--set", "ppo.max_iterations=2"}),
      {(run / "checkpoint.h5").string(), "another robot or env", "action_scale"});
  EXPECT_EQ(Snapshot(run), before);
}

TEST_F(BadInput, ADirectoryInUseByAnotherProcessIsRefused) {
  const fs::path run = TrainRun("run");
  const auto before = Snapshot(run);
  {
    const RunDirectory owner = RunDirectory::Open("owner", run.string());  // holds the lock
    ExpectFailureNaming(
        RunCapturing({"train", "--resume", run.string(), "--set", "ppo.max_iterations=2"}),
        {run.string(), "in use by another process", "pid"});
    EXPECT_EQ(Snapshot(run), before);
  }
  // The owner is gone (as after kill -9: the kernel drops the lock): the resume runs.
  EXPECT_EQ(RunHmloco({"train", "--resume", run.string(), "--set", "ppo.max_iterations=2"}), 0);
}

TEST_F(BadInput, ResumeFromASnapshotKeepsTheNewerCheckpointAndEveryRowOnce) {
  const fs::path run = TrainRun("run", {"--set", "ppo.max_iterations=3"});
  const std::string metrics_before = ReadAll(run / "metrics.csv");
  ASSERT_EQ(RunHmloco({"train", "--resume", (run / "model_1.h5").string(), "--set",
                       "ppo.max_iterations=2"}),
            0);
  // The checkpoint of iteration 3 survives as its own snapshot.
  EXPECT_EQ(rl::ReadCheckpointInfo((run / "model_3.h5").string()).iteration, 3);
  EXPECT_EQ(rl::ReadCheckpointInfo((run / "checkpoint.h5").string()).iteration, 2);
  // metrics.csv: iterations 1 and 2 once each; the replaced file whole in metrics.csv.old.
  EXPECT_EQ(Iterations(run / "metrics.csv"), (std::vector<int>{1, 2}));
  EXPECT_EQ(ReadAll(run / "metrics.csv.old"), metrics_before);
  const std::string invocations = ReadAll(run / "invocations.txt");
  EXPECT_EQ(std::count(invocations.begin(), invocations.end(), '\n'), 2) << invocations;
  EXPECT_NE(invocations.find("--resume"), std::string::npos) << invocations;
}

TEST_F(BadInput, MetricsRowsAfterTheCheckpointAreDroppedOnResume) {
  const fs::path run = TrainRun("run");
  // A run killed after writing rows 2 and a cut row 3 but before saving iteration 2.
  const std::string original = ReadAll(run / "metrics.csv");
  const std::string row1 = original.substr(original.find('\n') + 1);
  std::string row2 = row1;
  row2.replace(0, row2.find(','), "2");
  std::ofstream(run / "metrics.csv", std::ios::app) << row2 << "3,12";
  const std::string killed = ReadAll(run / "metrics.csv");
  ASSERT_EQ(RunHmloco({"train", "--resume", run.string(), "--set", "ppo.max_iterations=2"}), 0);
  EXPECT_EQ(Iterations(run / "metrics.csv"), (std::vector<int>{1, 2}));
  EXPECT_EQ(ReadAll(run / "metrics.csv.old"), killed);
}

TEST_F(BadInput, APolicyRunOnAnEnvOfAnotherContractIsRefused) {
  const fs::path run = TrainRun("run");
  const std::string policy = (run / "checkpoint.h5").string();
  const auto before = Snapshot(dir_);
  const std::string eval_out = (dir_ / "eval").string();
  ExpectFailureNaming(RunCapturing({"eval", "--checkpoint", policy, "--episodes", "1", "--out", eval_out,
                           "--set", "robot.action_scale=0.5", "--set", "sim.decimation=2"}),
                      {policy, "contract does not match", "action_scale is 0.25 in the policy, "
                       "0.5 in the env", "decimation is 4 in the policy, 2 in the env"});
  // Two terms of equal size swapped: the same dimension, another layout.
  ExpectFailureNaming(
      RunCapturing({"eval", "--checkpoint", policy, "--episodes", "1", "--out", eval_out, "--set",
           "observations.policy.terms=[{name: base_ang_vel, scale: 0.25}, {name: base_lin_vel}, "
           "{name: projected_gravity}, {name: velocity_commands}, {name: gait_phase}, "
           "{name: joint_pos_rel}, {name: joint_vel, scale: 0.05}, {name: last_action}]"}),
      {"obs.policy.slice_names is [base_lin_vel, base_ang_vel"});
  // The noise is not part of the contract: an evaluation may switch it off.
  EXPECT_EQ(RunHmloco({"eval", "--checkpoint", policy, "--episodes", "1", "--out", eval_out,
                       "--set", "observations.policy.noise=false"}),
            0);
  auto after = Snapshot(dir_);
  for (auto it = after.begin(); it != after.end();) {
    it = it->first.find("/eval/") != std::string::npos ? after.erase(it) : std::next(it);
  }
  EXPECT_EQ(after, before);
}

TEST_F(BadInput, NonFiniteWeightsInAPolicyFileAreRefusedNamingTheDataset) {
  const fs::path run = TrainRun("run");
  const std::string policy = (dir_ / "nan.h5").string();
  fs::copy_file(run / "checkpoint.h5", policy);
  {
    H5::H5File file(policy, H5F_ACC_RDWR);
    H5::Group actor = file.openGroup("actor");
    Eigen::MatrixXd w = nn::ReadMatrix<double>(actor, "0.weight", policy);
    w(0, 1) = std::numeric_limits<double>::quiet_NaN();
    nn::WriteMatrix(actor, "0.weight", w);
  }
  const auto before = Snapshot(dir_);
  ExpectFailureNaming(RunCapturing({"eval", "--checkpoint", policy, "--episodes", "1", "--out",
                           (dir_ / "eval").string()}),
                      {policy, "/actor/0.weight", "non-finite"});
  ExpectFailureNaming(
      RunCapturing({"export-policy", "--checkpoint", policy, "--out", (dir_ / "out.h5").string()}),
      {policy, "non-finite"});
  ExpectFailureNaming(RunCapturing({"train", "--config",
                           std::string(HMLOCO_SOURCE_DIR) + "/configs/train/flat.yaml",
                           "--run-dir", (dir_ / "warm").string(), "--init-from", policy}),
                      {policy, "non-finite"});
  EXPECT_FALSE(fs::exists(dir_ / "out.h5"));
  EXPECT_FALSE(fs::exists(dir_ / "warm" / "config.yaml"));
  auto after = Snapshot(dir_);
  for (auto it = after.begin(); it != after.end();) {  // eval's own (empty) output directory
    it = it->first.find("/eval/") != std::string::npos ? after.erase(it) : std::next(it);
  }
  EXPECT_EQ(after, before);
}

TEST_F(BadInput, CommandLineNumbersAndPathsOutOfRangeGetReadableMessages) {
  spdlog::set_default_logger(  // errors to stderr, where RunCapturing looks (spdlog's is stdout)
      std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::stderr_sink_mt>()));
  const std::string policy = std::string(HMLOCO_SOURCE_DIR) + "/assets/policies/flat_walk.h5";
  ExpectFailureNaming(RunCapturing({"eval", "--checkpoint", policy, "--episodes", "0"}),
                      {"--episodes", "must be at least 1 (got 0)"});
  ExpectFailureNaming(RunCapturing({"eval", "--checkpoint", policy, "--episodes", "1e9"}),
                      {"--episodes", "must be at most 1e+06"});
  ExpectFailureNaming(RunCapturing({"bench", "env", "--seconds", "0"}),
                      {"--seconds", "must be greater than 0 (got 0)"});
  ExpectFailureNaming(RunCapturing({"render", "--random-policy", "--out",
                                    (dir_ / "v.mp4").string(), "--width", "100000"}),
                      {"--width", "must be at most 1280"});
  // No message prints a double's full expansion (CLI11's "range 0.000000 to 1797...").
  const Outcome o = RunCapturing({"dataset", "--out", (dir_ / "d.h5").string(), "--samples", "0"});
  ExpectFailureNaming(o, {"--samples", "must be at least 1"});
  EXPECT_EQ(o.err.find("179769"), std::string::npos) << o.err;
  ExpectFailureNaming(RunCapturing({"train", "--config", std::string(HMLOCO_SOURCE_DIR) + "/configs",
                                    "--run-dir", (dir_ / "run").string()}),
                      {"/configs: is a directory, not a config file"});
  EXPECT_FALSE(fs::exists(dir_ / "run"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
  EXPECT_FALSE(fs::exists(dir_ / "d.h5"));
}

}  // namespace
}  // namespace hmloco::app
