// hmloco sweep: expansion (grid product, explicit variants, seeds), the errors that must come
// before anything trains (unknown key, wrong type, empty list, naming the sweep file and key),
// and end to end with the real binary: a failing variant is recorded and does not stop the
// other, a second invocation skips the finished run, the summary has a row per run.
#include "app/sweep/sweep_spec.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "app/config/yaml_document.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

class SweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hmloco_sweep_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& body) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << "base: " << HMLOCO_SOURCE_DIR << "/configs/train/terrain.yaml\n" << body;
    return path.string();
  }
  std::string Error(const std::string& path) {
    try {
      ValidateSweep(LoadSweepSpec(path));
    } catch (const ConfigFileError& e) {
      return e.what();
    }
    return "";
  }
  // Two one-iteration variants, the second failing (an unknown heightmap source), evaluated on
  // one short suite entry.
  std::string TinySweep(int episodes, const std::string& episode_length_s) {
    return Write("tiny.yaml",
                 "set:\n"
                 "  env.num_envs: 4\n"
                 "  env.threads: 1\n"
                 "  terrain.num_levels: 2\n"
                 "  terrain.types: [flat, rough]\n"
                 "  ppo.num_steps_per_env: 8\n"
                 "  ppo.num_mini_batches: 1\n"
                 "budget: {iterations: 1}\n"
                 "grid:\n"
                 "  heightmap.source: [ground_truth, no_such_source]\n"
                 "eval:\n"
                 "  episodes: " + std::to_string(episodes) + "\n"
                 "  suite: {short: {env.episode_length_s: " + episode_length_s + "}}\n");
  }
  fs::path dir_;
};

TEST_F(SweepTest, ExpandsTheGridProductAndTheVariantsForEverySeed) {
  const SweepSpec spec = LoadSweepSpec(Write("s.yaml",
                                             "seeds: [1, 2]\n"
                                             "budget: {iterations: 7}\n"
                                             "set: {env.num_envs: 8}\n"
                                             "grid:\n"
                                             "  heightmap.resolution: [0.05, 0.07]\n"
                                             "  terrain.types: [[stairs_up], [boxes]]\n"
                                             "variants:\n"
                                             "  - {heightmap.offset_x: 0.3}\n"));
  ASSERT_EQ(spec.runs.size(), 10u);  // (2 x 2 + 1) variants x 2 seeds
  EXPECT_EQ(spec.runs[0].name, "heightmap.resolution=0.05,terrain.types=_stairs_up_-seed1");
  EXPECT_EQ(spec.runs[1].seed, 2);
  EXPECT_EQ(spec.runs[1].variant, spec.runs[0].variant);
  EXPECT_EQ(spec.runs[2].overrides[1].second, "[boxes]");
  EXPECT_EQ(spec.runs[8].overrides.size(), 1u);
  EXPECT_EQ(spec.runs[8].overrides[0].first, "heightmap.offset_x");
  EXPECT_EQ(spec.grid_keys, (std::vector<std::string>{"heightmap.resolution", "terrain.types"}));
  EXPECT_EQ(TrainOverrides(spec, spec.runs[3]),  // variant (0.05, [boxes]), seed 2
            (std::vector<std::string>{"env.num_envs=8", "heightmap.resolution=0.05",
                                      "terrain.types=[boxes]", "runner.seed=2",
                                      "ppo.max_iterations=7"}));
  EXPECT_NO_THROW(ValidateSweep(spec));
}

TEST_F(SweepTest, BadKeysTypesAndListsNameTheSweepFileAndKey) {
  const std::string unknown = Write("unknown.yaml", "grid: {heightmap.resolutoin: [0.05]}\n");
  EXPECT_NE(Error(unknown).find("unknown.yaml"), std::string::npos) << Error(unknown);
  EXPECT_NE(Error(unknown).find("resolutoin"), std::string::npos) << Error(unknown);
  const std::string type = Write("type.yaml", "grid: {heightmap.resolution: [fine]}\n");
  EXPECT_NE(Error(type).find("type.yaml"), std::string::npos) << Error(type);
  EXPECT_NE(Error(type).find("heightmap.resolution"), std::string::npos) << Error(type);
  const std::string empty = Write("empty.yaml", "grid: {heightmap.resolution: []}\n");
  EXPECT_NE(Error(empty).find("empty.yaml: grid.heightmap.resolution"), std::string::npos)
      << Error(empty);
  const std::string suite = Write("suite.yaml", "eval: {suite: {x: {terrain.typse: [flat]}}}\n");
  EXPECT_NE(Error(suite).find("eval.suite.x"), std::string::npos) << Error(suite);
  const std::string top = Write("top.yaml", "grids: {}\n");
  EXPECT_NE(Error(top).find("top.yaml: grids: unknown key"), std::string::npos) << Error(top);
}

TEST_F(SweepTest, FailedRunIsRecordedFinishedRunIsSkippedOnResume) {
  const std::string file = TinySweep(2, "1.0");
  const fs::path out = dir_ / "out";
  const std::vector<std::string> args = {"sweep", "--config", file, "--out", out.string(),
                                         "--binary", HMLOCO_BINARY};
  EXPECT_EQ(RunHmloco(args), 1);  // one run failed
  const fs::path ok = out / "heightmap.source=ground_truth-seed1";
  const fs::path bad = out / "heightmap.source=no_such_source-seed1";
  const nlohmann::json ok_result = nlohmann::json::parse(std::ifstream(ok / "result.json"));
  EXPECT_EQ(ok_result["status"], "ok");
  EXPECT_EQ(ok_result["eval"]["short"]["episodes"], 2);
  const nlohmann::json bad_result = nlohmann::json::parse(std::ifstream(bad / "result.json"));
  EXPECT_EQ(bad_result["status"], "failed");
  EXPECT_EQ(bad_result["failed_step"], "train");
  EXPECT_NE(bad_result["error"].get<std::string>().find("no_such_source"), std::string::npos);

  std::ifstream csv(out / "summary.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 3);  // header + 2 runs
  std::ifstream md_file(out / "summary.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), std::istreambuf_iterator<char>());
  // The per-entry table pools the seeds' episodes: 2 episodes, a 0 or 50 or 100 % rate.
  EXPECT_NE(md.find("Fall rate per suite entry"), std::string::npos) << md;
  EXPECT_NE(md.find("| variant | short |"), std::string::npos) << md;
  EXPECT_NE(md.find("| heightmap.source=ground_truth | "), std::string::npos) << md;

  const auto trained = fs::last_write_time(ok / "train" / "checkpoint.h5");
  EXPECT_EQ(RunHmloco(args), 1);
  EXPECT_EQ(fs::last_write_time(ok / "train" / "checkpoint.h5"), trained);  // skipped

  // --dry-run prints both runs' commands and trains nothing.
  EXPECT_EQ(RunHmloco({"sweep", "--config", file, "--out", (dir_ / "dry").string(), "--dry-run"}),
            0);
  EXPECT_FALSE(fs::exists(dir_ / "dry"));
}

TEST_F(SweepTest, SlurmArrayScriptRunsOneRunPerTaskAndTheSummaryAfter) {
  const std::string file = TinySweep(1, "0.5");
  const fs::path out = dir_ / "out", script = dir_ / "sweep.sbatch";
  ASSERT_EQ(RunHmloco({"sweep", "--config", file, "--out", out.string(), "--binary", HMLOCO_BINARY,
                       "--slurm", script.string(), "--slurm-cpus", "6", "--slurm-partition",
                       "cpu"}),
            0);
  std::ifstream in(script);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string& line :
       {std::string("#SBATCH --array=0-1\n"), std::string("#SBATCH --cpus-per-task=6\n"),
        std::string("#SBATCH --partition=cpu\n"),
        std::string("--threads \"$SLURM_CPUS_PER_TASK\" --run \"$SLURM_ARRAY_TASK_ID\"\n"),
        std::string("--summary-only"), std::string("sbatch --dependency=afterany:$jid")}) {
    EXPECT_NE(text.find(line), std::string::npos) << line << " not in\n" << text;
  }
  EXPECT_EQ(std::system(("bash -n " + script.string()).c_str()), 0) << text;
  EXPECT_FALSE(fs::exists(out / "heightmap.source=ground_truth-seed1"));  // nothing ran

  // An array task: run 0 alone, then the summary of what finished.
  const std::vector<std::string> base = {"sweep", "--config", file, "--out", out.string(),
                                         "--binary", HMLOCO_BINARY, "--threads", "1"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  EXPECT_EQ(RunHmloco(with({"--run", "0"})), 0);
  EXPECT_TRUE(fs::exists(out / "heightmap.source=ground_truth-seed1" / "result.json"));
  EXPECT_FALSE(fs::exists(out / "heightmap.source=no_such_source-seed1"));
  EXPECT_FALSE(fs::exists(out / "summary.csv"));
  EXPECT_EQ(RunHmloco(with({"--run", "1"})), 1);  // the failing variant
  EXPECT_EQ(RunHmloco(with({"--run", "2"})), 1);  // out of range: an error, not a run
  EXPECT_EQ(RunHmloco(with({"--summary-only"})), 0);
  std::ifstream csv(out / "summary.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 3);
}

}  // namespace
}  // namespace hmloco::app
