// docs/policy-format.md's claim that the file alone rebuilds the actor: scripts/policy_act.py
// (h5py + numpy, no hmloco code) gives the shipped policies' actions for observations around
// their normalizer's statistics, equal to hmloco's own actor to float round-off.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rl/checkpoint.h"
#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

// Debian's python3, where python3-h5py and python3-numpy install (scripts/setup.sh).
constexpr const char* kPython = "/usr/bin/python3";

bool PythonHasH5py() {
  const std::string probe = std::string(kPython) + " -c 'import h5py, numpy' > /dev/null 2>&1";
  return std::system(probe.c_str()) == 0;
}

Eigen::MatrixXf ReadCsv(const fs::path& path, int rows_per_column) {
  std::ifstream in(path);
  std::vector<std::vector<float>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<float> row;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) row.push_back(std::stof(cell));
    rows.push_back(row);
  }
  Eigen::MatrixXf m(rows_per_column, rows.size());  // one column per observation
  for (size_t j = 0; j < rows.size(); ++j) {
    EXPECT_EQ(static_cast<int>(rows[j].size()), rows_per_column) << path << " row " << j;
    for (int i = 0; i < rows_per_column && i < static_cast<int>(rows[j].size()); ++i) {
      m(i, j) = rows[j][i];
    }
  }
  return m;
}

TEST(PolicyFormat, TheFileAloneRebuildsTheActor) {
  if (!PythonHasH5py()) GTEST_SKIP() << kPython << " lacks h5py / numpy (scripts/setup.sh)";
  const fs::path dir = fs::temp_directory_path() / ("hmloco_policy_format_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const char* name : {"flat_walk", "terrain_walk"}) {
    const std::string policy = std::string(HMLOCO_SOURCE_DIR) + "/assets/policies/" + name + ".h5";
    std::unique_ptr<ActorCritic> actor_critic = rl::LoadPolicy(policy);
    const ObservationNormalizer* norm = actor_critic->actor_normalizer();  // null: none
    // 16 observations around the statistics the policy was trained on, some clipped.
    const int dim = actor_critic->actor_obs_dim(), count = 16;
    std::mt19937 gen(3);
    std::normal_distribution<double> z(0.0, 2.0);
    Eigen::MatrixXf obs(dim, count);
    for (int j = 0; j < count; ++j) {
      for (int i = 0; i < dim; ++i) {
        const double mean = norm ? norm->mean()[i] : 0.0, var = norm ? norm->var()[i] : 0.25;
        obs(i, j) = static_cast<float>(mean + std::sqrt(var) * z(gen));
      }
    }
    std::ofstream csv(dir / "obs.csv");
    csv.precision(9);
    for (int j = 0; j < count; ++j) {
      for (int i = 0; i < dim; ++i) csv << (i ? "," : "") << obs(i, j);
      csv << "\n";
    }
    csv.close();
    const fs::path actions_csv = dir / "actions.csv";
    const std::string command = std::string(kPython) + " " + HMLOCO_SOURCE_DIR +
                                "/scripts/policy_act.py " + policy + " " +
                                (dir / "obs.csv").string() + " > " + actions_csv.string();
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const Eigen::MatrixXf expected = actor_critic->ActInference(obs);
    const Eigen::MatrixXf got = ReadCsv(actions_csv, actor_critic->action_dim());
    ASSERT_EQ(got.cols(), count) << name;
    // float32 layers in hmloco, float64 in numpy: round-off only.
    const float tolerance = 1e-4f * (1.0f + expected.cwiseAbs().maxCoeff());
    EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), tolerance) << name;
    EXPECT_GT(expected.cwiseAbs().maxCoeff(), 0.1f) << name << ": a trivial actor proves nothing";
  }
  fs::remove_all(dir);
}

TEST(PolicyFormat, OnnxExportComputesTheSameActions) {
  const std::string probe = std::string(kPython) + " -c 'import onnx, h5py, numpy' > /dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) {
    GTEST_SKIP() << kPython << " lacks onnx / h5py / numpy (scripts/setup.sh)";
  }
  const fs::path dir = fs::temp_directory_path() / ("hmloco_onnx_" + std::to_string(getpid()));
  fs::create_directories(dir);
  // The shipped policies have no normalizer: a small policy with one covers that part of the graph.
  ActorCriticConfig config;
  config.actor_hidden_dims = {16, 8};
  config.critic_hidden_dims = {8};
  config.actor_obs_normalization = true;
  ActorCritic normalized(6, 6, 3, config, /*seed=*/4);
  std::mt19937 gen(5);
  std::normal_distribution<float> z(1.0f, 3.0f);
  Eigen::MatrixXf batch(6, 50);
  for (Eigen::Index i = 0; i < batch.size(); ++i) batch.data()[i] = z(gen);
  normalized.actor_normalizer()->Update(batch);
  const std::string normalized_file = (dir / "normalized.h5").string();
  rl::SaveCheckpoint(normalized_file, normalized, nullptr, rl::CheckpointInfo{});
  for (const std::string& policy :
       {std::string(HMLOCO_SOURCE_DIR) + "/assets/policies/flat_walk.h5",
        std::string(HMLOCO_SOURCE_DIR) + "/assets/policies/terrain_walk.h5", normalized_file}) {
    const std::string model = (dir / (fs::path(policy).stem().string() + ".onnx")).string();
    std::vector<std::string> args = {"export-policy", "--checkpoint", policy, "--out", model,
                                     "--format", "onnx"};
    // The synthetic checkpoint has no config to write its contract anew from.
    if (policy == normalized_file) args.push_back("--keep-contract");
    ASSERT_EQ(RunHmloco(args), 0);
    // onnx.checker, shape inference, and the graph's actions against the file's actor.
    const std::string command = std::string(kPython) + " " + HMLOCO_SOURCE_DIR +
                                "/scripts/onnx_check.py " + model + " " + policy +
                                " --tolerance 1e-4";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
  }
  EXPECT_NE(RunHmloco({"export-policy", "--checkpoint", std::string(HMLOCO_SOURCE_DIR) +
                       "/assets/policies/flat_walk.h5", "--out", (dir / "x.onnx").string(),
                       "--format", "tflite"}),
            0);  // not one of h5, onnx
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hmloco::app
