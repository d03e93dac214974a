// hmloco bench env --baseline-source: the eds source's step timed against the ground truth's in
// the same run, without a trained model file (heightmap.eds_model: random).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/app/run_cli.h"

namespace hmloco::app {
namespace {

TEST(BenchEnv, EdsSourceStepIsTimedAgainstTheGroundTruthInTheSameRun) {
  ::testing::internal::CaptureStdout();
  const int rc = RunHmloco({"bench", "env", "--envs", "2", "--seconds", "0.2", "--round-steps",
                            "5", "--json", "--baseline-source", "ground_truth", "--set",
                            "env.threads=1", "--set", "terrain.num_levels=2", "--set",
                            "terrain.types=[flat,rough]", "--set", "heightmap.source=eds",
                            "--set", "heightmap.eds_model=random"});
  const std::string out = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(rc, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out.substr(out.find('{')));
  EXPECT_EQ(j.at("heightmap_source"), "eds");
  EXPECT_EQ(j.at("baseline_source"), "ground_truth");
  EXPECT_GT(j.at("baseline_env_steps_per_s").get<double>(), 0.0);
  // Two ray-cast sensors and a CNN + GRU every 5 control steps cost more than a grid lookup.
  EXPECT_GT(j.at("step_cost_over_baseline").get<double>(), 1.0);
  EXPECT_NEAR(j.at("step_cost_over_baseline").get<double>(),
              j.at("baseline_env_steps_per_s").get<double>() / j.at("env_steps_per_s").get<double>(),
              1e-9);
  // The solver's load: a robot standing on its feet has contacts, each at least one row.
  EXPECT_GT(j.at("contacts_per_env").get<double>(), 0.0);
  EXPECT_GE(j.at("constraint_rows_per_env").get<double>(), j.at("contacts_per_env").get<double>());
  EXPECT_GE(j.at("solver_iterations_per_mj_step").get<double>(), 1.0);
}

}  // namespace
}  // namespace hmloco::app
