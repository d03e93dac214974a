// hmloco bench iteration: a config against a baseline in the same run, each optionally driven by
// a trained policy (--init-from, --baseline-init-from), with the solver's load per env.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_cli.h"
#include "tests/test_support.h"

namespace hmloco::app {
namespace {

using hmloco::testing::RepoPath;

TEST(BenchIteration, TrainedWalkersDriveBothConfigsAndTheSolverLoadIsReported) {
  const std::string terrain_walker = RepoPath("assets/policies/terrain_walk.h5");
  const std::string flat_walker = RepoPath("assets/policies/flat_walk.h5");
  ::testing::internal::CaptureStdout();
  const int rc = RunHmloco({"bench",
                            "iteration",
                            "--config",
                            RepoPath("configs/train/terrain_stage4.yaml"),
                            "--init-from",
                            terrain_walker,
                            "--baseline",
                            RepoPath("configs/train/flat.yaml"),
                            "--baseline-init-from",
                            flat_walker,
                            "--iterations",
                            "1",
                            "--json",
                            "--set",
                            "env.num_envs=4",
                            "--set",
                            "env.threads=1",
                            "--set",
                            "terrain.num_levels=2",
                            "--set",
                            "ppo.num_steps_per_env=8",
                            "--set",
                            "ppo.num_mini_batches=1"});
  const std::string out = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out.substr(out.find('{')));
  EXPECT_EQ(j.at("init_from").at(0), terrain_walker);
  EXPECT_EQ(j.at("init_from").at(1), flat_walker);
  for (const char* split : {"split", "baseline_split"}) {
    const nlohmann::json& s = j.at(split);
    // Walkers stand on their feet: contacts, each at least one constraint row.
    EXPECT_GT(s.at("contacts_per_env").get<double>(), 0.0) << split;
    EXPECT_GE(s.at("constraint_rows_per_env").get<double>(), s.at("contacts_per_env").get<double>())
        << split;
    EXPECT_GT(s.at("physics_s").get<double>(), 0.0) << split;
  }
  EXPECT_NEAR(j.at("iteration_ratio").get<double>(),
              j.at("split").at("iteration_s").get<double>() /
                  j.at("baseline_split").at("iteration_s").get<double>(),
              1e-9);
}

TEST(BenchIteration, AMissingInitFromFileIsNamed) {
  const Outcome o = RunCapturing({"bench", "iteration", "--init-from", "/nonexistent/walker.h5",
                                  "--iterations", "1", "--set", "env.num_envs=4", "--set",
                                  "env.threads=1", "--set", "terrain.num_levels=2"});
  EXPECT_NE(o.rc, 0);
  EXPECT_NE(o.err.find("/nonexistent/walker.h5"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace hmloco::app
