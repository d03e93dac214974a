// RewardManager: weights and dt, zero weights, episode sums, config errors, every registry
// entry, thread safety across envs and no allocation on the per-step path.
#include "envs/rewards/reward_manager.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "envs/robot_state.h"
#include "envs/terrain/terrain_map.h"

// Counts every global operator new of this test executable (the allocation test reads it).
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC flags free() on memory from operator new even though this file replaces both.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace hmloco {
namespace {

constexpr int kNumJoints = 23;

RewardSetup MakeSetup() {
  RewardSetup setup;
  for (const char* side : {"left", "right"}) {
    for (const char* j :
         {"hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll"}) {
      setup.joint_names.push_back(std::string(side) + "_" + j + "_joint");
    }
  }
  setup.joint_names.push_back("waist_yaw_joint");
  for (const char* side : {"left", "right"}) {
    for (const char* j :
         {"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow", "wrist_roll"}) {
      setup.joint_names.push_back(std::string(side) + "_" + j + "_joint");
    }
  }
  setup.default_pos = Eigen::VectorXd::Zero(kNumJoints);
  setup.torque_limit = Eigen::VectorXd::Constant(kNumJoints, 88.0);
  // One 4 m tile of 15 cm stairs around the origin, for the terms that read the terrain.
  static const TerrainMap* const stairs = [] {
    TerrainConfig tc;
    tc.types = {"stairs_up"};
    tc.num_levels = 1;
    tc.tile_size = 4.0;
    tc.border = 0.5;
    tc.step_min = tc.step_max = 0.15;
    return new TerrainMap(tc);
  }();
  setup.terrain = stairs;
  return setup;
}

RewardTermConfig Term(const std::string& name, double weight,
                      std::map<std::string, double> params = {},
                      std::map<std::string, std::string> string_params = {}) {
  RewardTermConfig c;
  c.name = name;
  c.weight = weight;
  c.params = std::move(params);
  c.string_params = std::move(string_params);
  return c;
}

RobotState MakeState() {
  RobotState s;
  s.Allocate(kNumJoints);
  return s;
}

// The ConfigError thrown by constructing a manager from `configs` (path "" if none).
ConfigError ErrorOf(const std::vector<RewardTermConfig>& configs) {
  try {
    RewardManager manager(configs, MakeSetup());
  } catch (const ConfigError& e) {
    return e;
  }
  return ConfigError("", "no error");
}

// A random but physically shaped state: every field a term may read is set.
RobotState RandomState(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotState s = MakeState();
  auto fill = [&](Eigen::VectorXd& v, double scale) {
    for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = scale * u(rng);
  };
  s.base_quat_w = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  s.base_lin_vel_b = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.base_ang_vel_b = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  s.projected_gravity_b = s.base_quat_w.conjugate() * Eigen::Vector3d(0, 0, -1);
  s.base_height = 0.78 + 0.3 * u(rng);
  fill(s.joint_pos, 3.0);
  fill(s.joint_pos_rel, 1.0);
  fill(s.joint_vel, 10.0);
  fill(s.joint_acc, 500.0);
  fill(s.torque, 88.0);
  s.joint_lower.setConstant(-2.0);
  s.joint_upper.setConstant(2.0);
  fill(s.action, 2.0);
  fill(s.last_action, 2.0);
  for (FootState& f : s.feet) {
    f.in_contact = u(rng) > 0.0;
    (f.in_contact ? f.contact_time : f.air_time) = 1.0 + u(rng);
    f.last_air_time = 0.5 + 0.5 * u(rng);
    f.last_contact_time = 0.5 + 0.5 * u(rng);
    f.vel_w = Eigen::Vector3d(u(rng), u(rng), u(rng));
    f.sole_points_w = 2.0 * Eigen::Matrix3Xd::NullaryExpr(3, 4, [&] { return u(rng); });
  }
  s.command.vx = u(rng);
  s.command.vy = 0.5 * u(rng);
  s.command.wz = u(rng);
  s.command.standing = u(rng) > 0.6;
  s.terminated = u(rng) > 0.8;
  s.illegal_contact = u(rng) > 0.8;
  return s;
}

TEST(RewardManager, AppliesWeightsAndDt) {
  RewardManager manager(
      {Term("termination", -200.0), Term("lin_vel_z_l2", -2.0), Term("track_lin_vel_xy_exp", 1.5)},
      MakeSetup());
  manager.Allocate(1);
  RobotState s = MakeState();
  s.terminated = true;
  s.base_lin_vel_b = {0.0, 0.0, 0.5};  // tracking a zero command exactly: exp(0) = 1
  const double dt = 0.02;
  EXPECT_NEAR(manager.Compute(0, s, dt), (-200.0 * 1.0 - 2.0 * 0.25 + 1.5 * 1.0) * dt, 1e-12);
  EXPECT_NEAR(manager.episode_sums()(0, 0), -200.0 * dt, 1e-12);
  EXPECT_NEAR(manager.episode_sums()(1, 0), -0.5 * dt, 1e-12);
  EXPECT_NEAR(manager.episode_sums()(2, 0), 1.5 * dt, 1e-12);
  // dt scales linearly.
  manager.ResetEpisode(0);
  EXPECT_NEAR(manager.Compute(0, s, 0.01), (-200.0 - 0.5 + 1.5) * 0.01, 1e-12);
}

TEST(RewardManager, SkipsZeroWeightsWithoutConstructingThem) {
  // A zero-weight term is not built, so even parameters it would reject do not matter...
  RewardManager manager(
      {Term("feet_slide", -0.1), Term("joint_deviation", 0.0, {}, {{"joints", "no_such_joint"}}),
       Term("termination", -200.0)},
      MakeSetup());
  ASSERT_EQ(manager.num_terms(), 2);
  EXPECT_EQ(manager.names(), (std::vector<std::string>{"feet_slide", "termination"}));
  EXPECT_EQ(manager.weights(), (std::vector<double>{-0.1, -200.0}));
  manager.Allocate(2);
  EXPECT_EQ(manager.episode_sums().rows(), 2);
  EXPECT_EQ(manager.episode_sums().cols(), 2);
  RobotState s = MakeState();
  s.joint_pos_rel.setConstant(1.0);  // would give joint_deviation a large value
  EXPECT_EQ(manager.Compute(0, s, 0.02), 0.0);
  // ...but its name is still checked: a misspelt disabled term is an error.
  EXPECT_EQ(ErrorOf({Term("feet_slid", 0.0)}).path(), "rewards.feet_slid");
}

TEST(RewardManager, EpisodeSumsAccumulatePerEnvAndReset) {
  RewardManager manager({Term("lin_vel_z_l2", -1.0), Term("feet_slide", -0.5)}, MakeSetup());
  manager.Allocate(3);
  RobotState s = MakeState();
  s.feet[0].in_contact = true;
  s.feet[0].vel_w = {0.6, 0.8, 0.0};  // slide 1.0 m/s
  const double dt = 0.02;
  double total = 0.0;
  for (int k = 1; k <= 10; ++k) {
    s.base_lin_vel_b.z() = 0.1 * k;
    total += manager.Compute(1, s, dt);
  }
  double vz2 = 0.0;
  for (int k = 1; k <= 10; ++k) vz2 += 0.01 * k * k;
  EXPECT_NEAR(manager.episode_sums()(0, 1), -vz2 * dt, 1e-12);
  EXPECT_NEAR(manager.episode_sums()(1, 1), -0.5 * 10 * dt, 1e-12);
  EXPECT_NEAR(manager.episode_sums().col(1).sum(), total, 1e-12);  // what the env received
  manager.Compute(2, s, dt);
  EXPECT_EQ(manager.episode_sums().col(0).squaredNorm(), 0.0);
  manager.ResetEpisode(1);
  EXPECT_EQ(manager.episode_sums().col(1).squaredNorm(), 0.0);
  EXPECT_NEAR(manager.episode_sums()(1, 2), -0.5 * dt, 1e-12);  // other envs keep theirs
}

TEST(RewardManager, RejectsUnknownNamesListingTheKnownOnes) {
  const ConfigError e = ErrorOf({Term("feet_slide", -0.1), Term("feet_air_tim", 0.25)});
  EXPECT_EQ(e.path(), "rewards.feet_air_tim");
  const std::string what = e.what();
  EXPECT_NE(what.find("unknown reward term 'feet_air_tim'"), std::string::npos) << what;
  EXPECT_NE(what.find("known: "), std::string::npos) << what;
  for (const auto& [name, factory] : RewardRegistry()) {
    EXPECT_NE(what.find(name), std::string::npos) << name;
  }
}

TEST(RewardManager, OneTermTwiceUnderTwoNames) {
  RewardTermConfig hips = Term("joint_deviation_hip", -0.1, {}, {{"joints", "hip_yaw,hip_roll"}});
  hips.term = "joint_deviation";
  RewardTermConfig arms = Term("joint_deviation_arms", -0.2, {}, {{"joints", "shoulder,elbow"}});
  arms.term = "joint_deviation";
  RewardManager manager({hips, arms}, MakeSetup());
  EXPECT_EQ(manager.names(),
            (std::vector<std::string>{"joint_deviation_hip", "joint_deviation_arms"}));
  manager.Allocate(1);
  RobotState s = MakeState();
  s.joint_pos_rel.setConstant(0.5);
  // 4 hip joints and 8 arm joints at 0.5 rad each.
  EXPECT_NEAR(manager.Compute(0, s, 0.02), (-0.1 * 4 * 0.5 - 0.2 * 8 * 0.5) * 0.02, 1e-12);
  EXPECT_NEAR(manager.episode_sums()(0, 0), -0.1 * 2.0 * 0.02, 1e-12);

  // Errors name the instance: its parameters and its `term`.
  hips.string_params["joints"] = "tail";
  EXPECT_EQ(ErrorOf({hips}).path(), "rewards.joint_deviation_hip.joints");
  arms.term = "joint_deviaton";
  EXPECT_EQ(ErrorOf({arms}).path(), "rewards.joint_deviation_arms.term");
}

TEST(RewardManager, RejectsBadParametersAndWeights) {
  EXPECT_EQ(ErrorOf({Term("feet_air_time", 0.25, {{"treshold", 0.4}})}).path(),
            "rewards.feet_air_time.treshold");
  EXPECT_EQ(ErrorOf({Term("base_height_l2", -10.0, {{"target", -0.78}})}).path(),
            "rewards.base_height_l2.target");
  EXPECT_EQ(ErrorOf({Term("dof_pos_limits", -1.0, {}, {{"joints", "toe"}})}).path(),
            "rewards.dof_pos_limits.joints");
  EXPECT_EQ(ErrorOf({Term("termination", NAN)}).path(), "rewards.termination.weight");
  EXPECT_EQ(ErrorOf({Term("termination", -200.0), Term("termination", -100.0)}).path(),
            "rewards.termination");
}

TEST(RewardManager, EveryRegistryEntryBuildsWithDefaultsAndIsFiniteAndNonNegative) {
  std::vector<RewardTermConfig> all;
  for (const auto& [name, factory] : RewardRegistry()) all.push_back(Term(name, 1.0));
  ASSERT_GE(all.size(), 17u);
  RewardManager manager(all, MakeSetup());
  ASSERT_EQ(manager.num_terms(), static_cast<int>(all.size()));
  manager.Allocate(1);
  const RobotState zero = MakeState();
  manager.Compute(0, zero, 1.0);
  for (int i = 0; i < manager.num_terms(); ++i) {
    const double v = manager.episode_sums()(i, 0);
    EXPECT_TRUE(std::isfinite(v)) << manager.names()[i];
    EXPECT_GE(v, 0.0) << manager.names()[i];
  }
  // Non-negative magnitudes on many random states too (weight +1, dt 1: the sums are the terms).
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    manager.ResetEpisode(0);
    const double total = manager.Compute(0, RandomState(rng), 1.0);
    EXPECT_TRUE(std::isfinite(total));
    for (int i = 0; i < manager.num_terms(); ++i) {
      EXPECT_GE(manager.episode_sums()(i, 0), 0.0) << manager.names()[i] << " trial " << trial;
    }
  }
}

std::vector<RewardTermConfig> TypicalConfig() {
  return {Term("termination", -200.0),
          Term("track_lin_vel_xy_exp", 1.0, {{"std", 0.5}, {"yaw_frame", 1.0}}),
          Term("track_ang_vel_z_exp", 2.0, {{"world_frame", 1.0}}),
          Term("ang_vel_xy_l2", -0.05),
          Term("flat_orientation_l2", -1.0),
          Term("dof_torques_l2", -1.5e-7, {}, {{"joints", "hip,knee,ankle"}}),
          Term("dof_acc_l2", -1.25e-7, {}, {{"joints", "hip,knee"}}),
          Term("action_rate_l2", -0.005),
          Term("dof_pos_limits", -1.0, {}, {{"joints", "ankle"}}),
          Term("joint_deviation", -0.1),
          Term("feet_air_time", 0.25),
          Term("feet_air_time_symmetry", -1.0),
          Term("feet_slide", -0.1),
          Term("stand_still", -0.2)};
}

TEST(RewardManager, DistinctEnvsInParallelMatchSerial) {
  constexpr int kEnvs = 64, kSteps = 20;
  std::mt19937 rng(3);
  std::vector<RobotState> states;
  for (int e = 0; e < kEnvs; ++e) states.push_back(RandomState(rng));
  RewardManager serial(TypicalConfig(), MakeSetup()), parallel(TypicalConfig(), MakeSetup());
  serial.Allocate(kEnvs);
  parallel.Allocate(kEnvs);
  std::vector<double> serial_total(kEnvs, 0.0), parallel_total(kEnvs, 0.0);
  for (int k = 0; k < kSteps; ++k) {
    for (int e = 0; e < kEnvs; ++e) serial_total[e] += serial.Compute(e, states[e], 0.02);
#pragma omp parallel for num_threads(2)
    for (int e = 0; e < kEnvs; ++e) parallel_total[e] += parallel.Compute(e, states[e], 0.02);
  }
  EXPECT_EQ(serial_total, parallel_total);
  EXPECT_EQ(serial.episode_sums(), parallel.episode_sums());
}

TEST(RewardManager, ComputeDoesNotAllocate) {
  RewardManager manager(TypicalConfig(), MakeSetup());
  manager.Allocate(4);
  std::mt19937 rng(5);
  std::vector<RobotState> states;
  for (int e = 0; e < 4; ++e) states.push_back(RandomState(rng));
  {  // the counter sees allocations
    const long start = g_allocations.load();
    auto probe = std::make_unique<std::vector<double>>(16);
    EXPECT_GE(g_allocations.load() - start, 2) << probe->size();
  }
  const long before = g_allocations.load();
  double total = 0.0;
  for (int k = 0; k < 100; ++k) {
    for (int e = 0; e < 4; ++e) total += manager.Compute(e, states[e], 0.02);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(total));
}

}  // namespace
}  // namespace hmloco
