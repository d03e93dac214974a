// hmloco robustness end to end on a tiny heightmap policy: every kind and level has a row (per
// terrain type too), the closed-loop heightmap error follows the noise put in (per-cell Gaussian
// noise of std s: mean absolute error s sqrt(2 / pi); level 0: exactly 0), the figure is written,
// and bad --kinds / --levels are refused before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

TEST(Robustness, RowsPerKindAndLevelWithTheNoiseItPutIn) {
  const fs::path dir = fs::temp_directory_path() / ("hmloco_robustness_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<std::string> train = {"train", "--config",
                                    std::string(HMLOCO_SOURCE_DIR) + "/configs/train/terrain.yaml",
                                    "--run-dir", (dir / "run").string()};
  for (const std::string& a : TinyTrainSets()) train.push_back(a);
  ASSERT_EQ(RunHmloco(train), 0);
  const std::string checkpoint = (dir / "run" / "checkpoint.h5").string();
  const fs::path out = dir / "robustness";
  ASSERT_EQ(RunHmloco({"robustness", "--checkpoint", checkpoint, "--kinds", "gaussian,dropout",
                       "--levels", "gaussian=0,0.02", "--levels", "dropout=0.3", "--episodes", "4",
                       "--out", out.string(), "--set", "env.episode_length_s=1.0", "--set",
                       "env.threads=1"}),
            0);
  ASSERT_TRUE(fs::exists(out / "robustness.png"));
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(out / "robustness.json"));
  ASSERT_EQ(j["kinds"]["gaussian"].size(), 2u);
  ASSERT_EQ(j["kinds"]["dropout"].size(), 1u);
  const auto& clean = j["kinds"]["gaussian"][0];
  const auto& noisy = j["kinds"]["gaussian"][1];
  EXPECT_EQ(clean["level"], 0.0);
  EXPECT_EQ(clean["heightmap_mae_cm"].get<double>(), 0.0);
  const double expected_cm = 100.0 * 0.02 * std::sqrt(2.0 / M_PI);  // 1.596 cm
  EXPECT_NEAR(noisy["heightmap_mae_cm"].get<double>(), expected_cm, 0.05 * expected_cm);
  EXPECT_EQ(noisy["all"]["episodes"], 4);
  EXPECT_EQ(noisy["by_terrain"]["flat"]["episodes"], 2);
  EXPECT_GT(j["kinds"]["dropout"][0]["heightmap_mae_cm"].get<double>(), 0.0);

  // Bad input is refused before anything is evaluated or written.
  const fs::path bad = dir / "bad";
  EXPECT_NE(RunHmloco({"robustness", "--checkpoint", checkpoint, "--kinds", "gaussian,fog",
                       "--out", bad.string()}),
            0);
  EXPECT_NE(RunHmloco({"robustness", "--checkpoint", checkpoint, "--levels", "gaussian=0,x",
                       "--out", bad.string()}),
            0);
  EXPECT_NE(RunHmloco({"robustness", "--checkpoint", checkpoint, "--levels", "offset=0.1",
                       "--kinds", "gaussian", "--out", bad.string()}),
            0);
  EXPECT_FALSE(fs::exists(bad));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::app
