// The claim "the policy file is the one description of a policy", held to hmloco's own
// actions: tests/app/independent_controller.h plays the shipped flat_walk policy from the file and
// the MJCF alone (no hmloco header) and, started from the state hmloco's env resets to, gives the
// actions hmloco's env and policy give, step by step for 3 s of walking.
#include "tests/app/independent_controller.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/checkpoint_config.h"
#include "app/env_factory.h"
#include "rl/checkpoint.h"
#include "tests/test_support.h"

namespace hmloco::app {
namespace {

using independent_controller::IndependentController;
using independent_controller::PdUpdate;

constexpr int kControlSteps = 150;  // 3 s at 50 Hz
constexpr double kCommandVx = 0.5;  // m/s, straight ahead

std::string FlatWalk() { return testing::RepoPath("assets/policies/flat_walk.h5"); }

TEST(IndependentController, PlaysFlatWalkAsHmlocoDoes) {
  const auto start = std::chrono::steady_clock::now();
  // hmloco's side: the policy's own config, one env on the plane, a fixed forward command.
  const AppConfig config = LoadCheckpointConfig(
      FlatWalk(), "",
      {"env.num_envs=1", "env.threads=1", "terrain.mode=plane", "observations.policy.noise=false",
       "commands.vx_min=0.5", "commands.vx_max=0.5", "commands.vy_min=0", "commands.vy_max=0",
       "commands.wz_min=0", "commands.wz_max=0", "commands.standing_share=0",
       "commands.heading_mode=false"});
  std::unique_ptr<VecEnv> env = MakeVecEnv(config);
  std::unique_ptr<ActorCritic> policy = rl::LoadPolicy(FlatWalk());
  env->Reset();

  // The independent side, started from the state hmloco reset to (a random yaw).
  IndependentController controller(FlatWalk(), HMLOCO_SOURCE_DIR);
  const mjModel* hm_model = env->model();
  const mjData* hm_data = env->data(0);
  mjModel* m = controller.model();
  ASSERT_EQ(m->nq, hm_model->nq);
  ASSERT_EQ(m->nv, hm_model->nv);
  for (const std::string& joint : controller.joint_names()) {
    const int ours = mj_name2id(m, mjOBJ_JOINT, joint.c_str());
    const int theirs = mj_name2id(hm_model, mjOBJ_JOINT, joint.c_str());
    ASSERT_EQ(m->jnt_qposadr[ours], hm_model->jnt_qposadr[theirs]) << joint;
  }
  controller.ResetTo(Eigen::Map<const Eigen::VectorXd>(hm_data->qpos, hm_model->nq),
                     Eigen::Map<const Eigen::VectorXd>(hm_data->qvel, hm_model->nv));
  controller.SetCommand(kCommandVx, 0.0, 0.0);

  const Eigen::Vector2d start_xy(hm_data->qpos[0], hm_data->qpos[1]);
  const double yaw = 2.0 * std::atan2(hm_data->qpos[6], hm_data->qpos[3]);  // spawned yaw-only
  double max_action_diff = 0, max_obs_diff = 0;
  int worst_step = -1;
  Eigen::MatrixXf hm_action(controller.num_joints(), 1);  // (action_dim x num_envs)
  for (int step = 0; step < kControlSteps; ++step) {
    hm_action = policy->ActInference(env->policy_obs());
    const Eigen::VectorXd action = controller.Act();
    const double obs_diff =
        (controller.observation() - env->policy_obs().col(0).cast<double>()).cwiseAbs().maxCoeff();
    const double diff = (action - hm_action.col(0).cast<double>()).cwiseAbs().maxCoeff();
    if (diff > max_action_diff) max_action_diff = diff, worst_step = step;
    max_obs_diff = std::max(max_obs_diff, obs_diff);
    ASSERT_LT(diff, 1e-3) << "step " << step << " (observation difference " << obs_diff << ")";

    env->Step(hm_action);
    ASSERT_EQ(env->dones()[0], 0.0f) << "hmloco's episode ended at step " << step;
    controller.Step(action);
  }
  const mjData* d = controller.data();
  const double forward =
      (Eigen::Vector2d(d->qpos[0], d->qpos[1]) - start_xy).dot(Eigen::Vector2d(std::cos(yaw),
                                                                               std::sin(yaw)));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("max |action difference| %.3g (step %d), max |observation difference| %.3g; "
              "walked %.2f m forward, base height %.3f m; %.2f s\n",
              max_action_diff, worst_step, max_obs_diff, forward, d->qpos[2], seconds);
  RecordProperty("max_action_difference", std::to_string(max_action_diff));
  RecordProperty("max_observation_difference", std::to_string(max_obs_diff));
  // A match of a robot that stood still or fell would prove little.
  EXPECT_GT(forward, 0.5) << "m along the spawn heading in 3 s at 0.5 m/s";
  EXPECT_GT(d->qpos[2], 0.5) << "base height at the end";
}

TEST(IndependentController, IncludesNoHmlocoHeader) {
  std::ifstream in(testing::RepoPath("tests/app/independent_controller.h"));
  ASSERT_TRUE(in) << "cannot read tests/app/independent_controller.h";
  int includes = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("#include", 0) != 0) continue;
    ++includes;
    const size_t open = line.find('<'), close = line.find('>');
    ASSERT_TRUE(open != std::string::npos && close != std::string::npos) << line;
    const std::string header = line.substr(open + 1, close - open - 1);
    // MuJoCo, HDF5, Eigen, or a standard header (no directory, no extension).
    const bool allowed = header == "mujoco/mujoco.h" || header == "H5Cpp.h" ||
                         header == "Eigen/Dense" ||
                         header.find_first_of("/.") == std::string::npos;
    EXPECT_TRUE(allowed) << line;
  }
  EXPECT_GT(includes, 0);
}

// The contract's "recomputed every physics step" matters: a deployer who computes the PD torque
// once per control step and holds it gets visibly other actions within the same 3 s.
TEST(IndependentController, HeldTorqueDiverges) {
  IndependentController right(FlatWalk(), HMLOCO_SOURCE_DIR);
  IndependentController held(FlatWalk(), HMLOCO_SOURCE_DIR);
  double max_diff = 0;
  int step = 0;
  for (IndependentController* c : {&right, &held}) {
    c->ResetToContractPose(0.0);
    c->SetCommand(kCommandVx, 0.0, 0.0);
  }
  for (; step < kControlSteps && max_diff <= 1e-2; ++step) {
    const Eigen::VectorXd a = right.Act(), b = held.Act();
    max_diff = std::max(max_diff, (a - b).cwiseAbs().maxCoeff());
    right.Step(a);
    held.Step(b, PdUpdate::kOncePerControlStep);
  }
  std::printf("held torque: |action difference| %.3g after %d control steps\n", max_diff, step);
  EXPECT_GT(max_diff, 1e-2);
}

}  // namespace
}  // namespace hmloco::app
