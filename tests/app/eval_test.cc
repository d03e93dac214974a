// hmloco eval end to end on a freshly trained tiny heightmap policy: the JSON has the documented
// keys, and the closed-loop heightmap error it reports matches the noise put into the heightmap
// (per-cell Gaussian noise of std s has a mean absolute value of s * sqrt(2 / pi)).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/policy_evaluation.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTiny = TinyTrainSets();

nlohmann::json EvalJson(const std::string& checkpoint, std::vector<std::string> extra) {
  std::vector<std::string> args = {"eval", "--checkpoint", checkpoint, "--episodes", "4", "--json",
                                   "--set", "env.episode_length_s=1.0", "--set", "env.threads=1"};
  args.insert(args.end(), extra.begin(), extra.end());
  std::ostringstream out;
  std::streambuf* old = std::cout.rdbuf(out.rdbuf());
  const int rc = RunHmloco(args);
  std::cout.rdbuf(old);
  EXPECT_EQ(rc, 0);
  const std::string text = out.str();
  return nlohmann::json::parse(text.substr(text.find('{')));
}

TEST(Eval, ReportsTheClosedLoopHeightmapError) {
  const fs::path dir = fs::temp_directory_path() / "hmloco_eval_test";
  fs::remove_all(dir);
  std::vector<std::string> train = {"train", "--config",
                                    std::string(HMLOCO_SOURCE_DIR) + "/configs/train/terrain.yaml",
                                    "--run-dir", dir.string()};
  train.insert(train.end(), kTiny.begin(), kTiny.end());
  ASSERT_EQ(RunHmloco(train), 0);
  const std::string checkpoint = (dir / "checkpoint.h5").string();

  const nlohmann::json exact = EvalJson(checkpoint, {});
  for (const char* key : {"episodes", "fall_rate", "lin_vel_error", "ang_vel_error",
                          "mean_episode_length_s", "heightmap_mae_cm", "heightmap_source"}) {
    EXPECT_TRUE(exact.contains(key)) << key;
  }
  EXPECT_EQ(exact["episodes"], 4);
  EXPECT_EQ(exact["heightmap_source"], "ground_truth");
  EXPECT_EQ(exact["heightmap_mae_cm"].get<double>(), 0.0);

  const double std_m = 0.02;
  const fs::path out = dir / "eval-noisy";
  const nlohmann::json noisy =
      EvalJson(checkpoint, {"--out", out.string(), "--set", "heightmap.source=noisy", "--set",
                            "heightmap.noise.std=" + std::to_string(std_m)});
  EXPECT_EQ(noisy["heightmap_source"], "noisy");
  const double expected_cm = 100.0 * std_m * std::sqrt(2.0 / M_PI);  // 1.596 cm
  // ~4 envs x ~50 steps x 165 cells: the sample mean is within a few per cent.
  EXPECT_NEAR(noisy["heightmap_mae_cm"].get<double>(), expected_cm, 0.05 * expected_cm);
  EXPECT_NEAR(noisy["heightmap_bias_cm"].get<double>(), 0.0, 0.05);

  // Per cell: every cell saw the same steps, so the cells' mean MAE is the overall MAE, and the
  // noise is independent of the cell, so each cell's MAE is near the same expectation and its
  // bias near zero, within 5 standard errors of a mean over `steps` samples (|N(0, s)| has a
  // standard deviation of s * sqrt(1 - 2 / pi)).
  const nlohmann::json& cells = noisy["heightmap_error_cells"];
  const int nx = cells["nx"], ny = cells["ny"];
  ASSERT_EQ(cells["all"]["mae_cm"].size(), static_cast<size_t>(nx * ny));
  const double steps = cells["all"]["steps"].get<double>();
  ASSERT_GT(steps, 50);
  const double std_cm = 100.0 * std_m;
  const double mae_tolerance = 5.0 * std_cm * std::sqrt(1.0 - 2.0 / M_PI) / std::sqrt(steps);
  const double bias_tolerance = 5.0 * std_cm / std::sqrt(steps);
  double mean_mae = 0.0;
  for (int k = 0; k < nx * ny; ++k) {
    const double mae = cells["all"]["mae_cm"][k], bias = cells["all"]["bias_cm"][k];
    EXPECT_NEAR(mae, expected_cm, mae_tolerance) << "cell " << k << ", " << steps << " steps";
    EXPECT_NEAR(bias, 0.0, bias_tolerance) << "cell " << k << ", " << steps << " steps";
    mean_mae += mae / (nx * ny);
  }
  EXPECT_NEAR(mean_mae, noisy["heightmap_mae_cm"].get<double>(), 0.01);
  // |N(0, 2 cm)| > 5 cm in 2 (1 - Phi(2.5)) = 1.24 % of the cell-steps (5 standard errors of a
  // share over steps x cells samples).
  const double p_large = std::erfc(2.5 / std::sqrt(2.0));
  const double large_tolerance = 5.0 * std::sqrt(p_large * (1 - p_large) / (steps * nx * ny));
  EXPECT_EQ(cells["large_error_m"].get<double>(), 0.05);
  EXPECT_NEAR(cells["all"]["large_error_percent_mean"].get<double>(), 100.0 * p_large,
              100.0 * large_tolerance + 0.001);
  int64_t steps_by_terrain = 0;
  for (const auto& [terrain, c] : cells["by_terrain"].items()) {
    EXPECT_TRUE(noisy["by_terrain"].contains(terrain)) << terrain;
    steps_by_terrain += c["steps"].get<int64_t>();
  }
  EXPECT_EQ(steps_by_terrain, cells["all"]["steps"].get<int64_t>());
  EXPECT_TRUE(fs::exists(out / "heightmap_error_cells.png"));
  fs::remove_all(dir);
}

// The ring behind rise_last_s_m / rise_second_before_m: the entry `back` before the last,
// the spawn's while fewer were written, and its oldest entry once it has wrapped.
TEST(GroundHistory, ReturnsTheEntryBackFromTheLastAndTheSpawnBeforeThat) {
  hmloco::app::GroundHistory h(4, Eigen::Vector2d(10.0, 20.0));
  EXPECT_EQ(h.Back(0, 0), 10.0);
  EXPECT_EQ(h.Back(0, 3), 10.0);
  for (int k = 1; k <= 6; ++k) h.Push(0, k);  // env 0: 10, 1, 2, ..., 6
  EXPECT_EQ(h.Back(0, 0), 6.0);
  EXPECT_EQ(h.Back(0, 1), 5.0);
  EXPECT_EQ(h.Back(0, 3), 3.0);  // the oldest of the last four
  h.Push(1, 21.0);
  EXPECT_EQ(h.Back(1, 0), 21.0);
  EXPECT_EQ(h.Back(1, 1), 20.0);
  EXPECT_EQ(h.Back(1, 3), 20.0);  // fewer entries than that: the spawn's
  EXPECT_THROW(h.Back(0, 4), std::out_of_range);
  EXPECT_THROW(h.Back(0, -1), std::out_of_range);
}

// --out, the per-terrain and per-episode rows, the intervals and the echoed terrain.
TEST(Eval, WritesRowsPerTerrainAndEpisodeIntoOut) {
  const fs::path dir = fs::temp_directory_path() / "hmloco_eval_rows_test";
  fs::remove_all(dir);
  std::vector<std::string> train = {"train", "--config",
                                    std::string(HMLOCO_SOURCE_DIR) + "/configs/train/terrain.yaml",
                                    "--run-dir", (dir / "run").string()};
  train.insert(train.end(), kTiny.begin(), kTiny.end());
  ASSERT_EQ(RunHmloco(train), 0);
  const fs::path out = dir / "eval";
  const nlohmann::json j =
      EvalJson((dir / "run" / "checkpoint.h5").string(),
               {"--out", out.string(), "--set", "terrain.step_min=0.12", "--set",
                "terrain.step_max=0.12", "--set", "terrain.curriculum=false"});
  ASSERT_TRUE(fs::exists(out / "eval.json"));
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(out / "eval.json")), j);
  ASSERT_EQ(j["per_episode"].size(), 4u);
  int falls = 0;
  for (const auto& e : j["per_episode"]) {
    falls += e["fell"].get<bool>();
    // A fall names its termination, an episode that ran out of time says so, and the commanded
    // speed lies in the command ranges (vx in [0, 1], |vy| <= 0.3).
    const std::string ended_by = e["ended_by"].get<std::string>();
    if (e["fell"].get<bool>()) {
      EXPECT_TRUE(ended_by == "illegal_contact" || ended_by == "base_height" ||
                  ended_by == "tilt")
          << ended_by;
    } else {
      EXPECT_TRUE(ended_by == "time_out" || ended_by == "off_terrain") << ended_by;
    }
    EXPECT_GE(e["command_speed"].get<double>(), 0.0);
    EXPECT_LE(e["command_speed"].get<double>(), std::hypot(1.0, 0.3) + 1e-9);
  }
  EXPECT_DOUBLE_EQ(j["fall_rate"].get<double>(), falls / 4.0);
  for (const auto& e : j["per_episode"]) {
    // A few seconds of a tiny policy: it ends near its spawn point, on its own tile; a flat
    // tile has no rise.
    const double distance = e["distance_m"].get<double>();
    EXPECT_GE(distance, 0.0);
    EXPECT_LT(distance, 4.0);
    for (const char* rise : {"rise_last_s_m", "rise_second_before_m"}) {
      if (e["terrain"] == "flat") {
        EXPECT_EQ(e[rise].get<double>(), 0.0) << rise;
      }
      EXPECT_LT(std::abs(e[rise].get<double>()), 0.2) << rise;
    }
  }
  // Envs alternate over the two types.
  EXPECT_EQ(j["by_terrain"]["flat"]["episodes"], 2);
  EXPECT_EQ(j["by_terrain"]["rough"]["episodes"], 2);
  const auto ci = j["fall_rate_ci95"];
  EXPECT_LE(ci[0].get<double>(), j["fall_rate"].get<double>());
  EXPECT_GE(ci[1].get<double>(), j["fall_rate"].get<double>());
  EXPECT_GT(ci[1].get<double>() - ci[0].get<double>(), 0.2);  // 4 episodes say little
  EXPECT_EQ(j["terrain_params"]["step"][0], 0.12);
  EXPECT_EQ(j["terrain_params"]["curriculum"], false);
  EXPECT_TRUE(j.contains("off_terrain"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::app
