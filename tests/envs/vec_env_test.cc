// VecEnv: determinism (seeds, thread counts), a sweep over every terrain type, reward term and
// heightmap source, auto-reset and time-outs apart from terminations, episode statistics, the
// blind policy, zero-action stability, and the PD controller.
#include "envs/vec_env.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "envs/heightmap/heightmap_source.h"
#include "envs/pd_controller.h"
#include "envs/random.h"
#include "envs/rewards/reward_term.h"
#include "envs/scene.h"
#include "envs/terrain/terrain_map.h"
#include "tests/envs/env_test_config.h"
#include "tests/test_support.h"

namespace hmloco {
namespace {

using testing::Obs;
using testing::Reward;
using testing::SmallEnvConfig;

// Actions of an untrained policy: N(0, 0.5) from a fixed stream.
Eigen::MatrixXf RandomActions(Rng* rng, int action_dim, int num_envs) {
  Eigen::MatrixXf a(action_dim, num_envs);
  for (int k = 0; k < a.size(); ++k) a.data()[k] = static_cast<float>(rng->Normal(0.0, 0.5));
  return a;
}

struct Rollout {
  std::vector<Eigen::MatrixXf> policy, critic;
  std::vector<Eigen::VectorXf> rewards, dones, time_outs;
};

Rollout RunRollout(const EnvConfig& config, int steps, uint64_t action_seed) {
  VecEnv env(config);
  Rng rng(action_seed);
  Rollout r;
  env.Reset();
  r.policy.push_back(env.policy_obs());
  r.critic.push_back(env.critic_obs());
  for (int s = 0; s < steps; ++s) {
    env.Step(RandomActions(&rng, env.action_dim(), env.num_envs()));
    r.policy.push_back(env.policy_obs());
    r.critic.push_back(env.critic_obs());
    r.rewards.push_back(env.rewards());
    r.dones.push_back(env.dones());
    r.time_outs.push_back(env.time_outs());
  }
  return r;
}

// Bit-identical (Eigen's == compares exactly).
void ExpectIdentical(const Rollout& a, const Rollout& b) {
  ASSERT_EQ(a.policy.size(), b.policy.size());
  for (size_t s = 0; s < a.policy.size(); ++s) {
    ASSERT_TRUE(a.policy[s] == b.policy[s]) << "policy obs differ at step " << s;
    ASSERT_TRUE(a.critic[s] == b.critic[s]) << "critic obs differ at step " << s;
  }
  for (size_t s = 0; s < a.rewards.size(); ++s) {
    ASSERT_TRUE(a.rewards[s] == b.rewards[s]) << "rewards differ at step " << s;
    ASSERT_TRUE(a.dones[s] == b.dones[s]) << "dones differ at step " << s;
    ASSERT_TRUE(a.time_outs[s] == b.time_outs[s]) << "time-outs differ at step " << s;
  }
}

bool AllFinite(const Eigen::MatrixXf& m) { return m.allFinite(); }

TEST(VecEnvDeterminism, SameSeedSameRolloutOtherSeedDiffersThreadsDoNotMatter) {
  EnvConfig config = SmallEnvConfig();
  config.num_envs = 4;
  config.episode_length_s = 1.0;  // several time-outs and resets within the 200 steps
  config.threads = 2;
  const Rollout a = RunRollout(config, 200, 7);
  const Rollout b = RunRollout(config, 200, 7);
  ExpectIdentical(a, b);

  EnvConfig one_thread = config;
  one_thread.threads = 1;
  ExpectIdentical(a, RunRollout(one_thread, 200, 7));

  // Resets happened (the time-outs alone end an episode every 50 steps), so the check covers
  // the auto-reset path too.
  float dones = 0;
  for (const auto& d : a.dones) dones += d.sum();
  EXPECT_GE(dones, 4 * 4);

  EnvConfig other = config;
  other.seed = 1;
  const Rollout c = RunRollout(other, 200, 7);
  bool differs = false;
  for (size_t s = 0; s < a.policy.size() && !differs; ++s) differs = !(a.policy[s] == c.policy[s]);
  EXPECT_TRUE(differs) << "seed 1 gave the same observations as seed 0";
  // Same seed, other actions: the observations differ after the first step.
  const Rollout d = RunRollout(config, 5, 8);
  EXPECT_TRUE(a.policy[0] == d.policy[0]);
  EXPECT_FALSE(a.policy[2] == d.policy[2]);
}

// Checks dims against the buffers, contiguous slices, finite values and the value bounds of
// every slice (|value| <= clip * |scale| per term, heightmaps within +-clip).
void CheckSpecAndValues(VecEnv& env, const std::string& what) {
  SCOPED_TRACE(what);
  const EnvSpec& spec = env.spec();
  const EnvConfig& config = env.config();
  const int n = config.num_envs;
  EXPECT_EQ(spec.num_envs, n);
  EXPECT_EQ(spec.action_dim, 23);
  EXPECT_EQ(static_cast<int>(spec.joint_names.size()), spec.action_dim);
  EXPECT_EQ(env.policy_obs().rows(), spec.policy_obs_dim);
  EXPECT_EQ(env.policy_obs().cols(), n);
  EXPECT_EQ(env.critic_obs().rows(), spec.critic_obs_dim);
  EXPECT_EQ(env.critic_obs().cols(), n);
  EXPECT_EQ(env.rewards().size(), n);
  EXPECT_EQ(env.dones().size(), n);
  EXPECT_EQ(env.time_outs().size(), n);
  const int num_points = spec.heightmap_grid.num_points();
  EXPECT_EQ(env.heightmap().rows(), num_points);
  EXPECT_EQ(env.heightmap_ground_truth().rows(), num_points);
  EXPECT_EQ(spec.reward_names.size(), spec.reward_weights.size());
  EXPECT_EQ(env.episode_stats().names.size(), env.episode_stats().sums.size());

  struct Group {
    const std::vector<ObservationSlice>* slices;
    int dim;
    const ObservationGroupConfig* config;
    const Eigen::MatrixXf* obs;
  };
  for (const Group& g : {Group{&spec.policy_slices, spec.policy_obs_dim, &config.policy_obs,
                               &env.policy_obs()},
                         Group{&spec.critic_slices, spec.critic_obs_dim, &config.critic_obs,
                               &env.critic_obs()}}) {
    int offset = 0;
    for (const ObservationSlice& s : *g.slices) {
      EXPECT_EQ(s.offset, offset) << s.name;
      offset += s.size;
      // The term's configured clip and scale bound its values.
      const ObservationTermConfig* term = nullptr;
      for (const auto& t : g.config->terms) {
        if (t.name == s.name) term = &t;
      }
      ASSERT_NE(term, nullptr) << s.name;
      double bound = term->clip * std::abs(term->scale);
      if (s.name == "heightmap" || s.name == "heightmap_gt") {
        EXPECT_EQ(s.size, num_points);
        bound = std::min(bound, config.heightmap.clip * std::abs(term->scale));
      }
      const float max_abs = g.obs->middleRows(s.offset, s.size).cwiseAbs().maxCoeff();
      EXPECT_LE(max_abs, bound + 1e-6) << s.name;
    }
    EXPECT_EQ(offset, g.dim);
    EXPECT_TRUE(AllFinite(*g.obs));
  }
  EXPECT_TRUE(env.rewards().allFinite());
  EXPECT_LE(env.heightmap().cwiseAbs().maxCoeff(), config.heightmap.clip);
  EXPECT_LE(env.heightmap_ground_truth().cwiseAbs().maxCoeff(), config.heightmap.clip);
  EXPECT_TRUE(env.heightmap().allFinite());
}

int SliceOffset(const std::vector<ObservationSlice>& slices, const std::string& name) {
  for (const auto& s : slices) {
    if (s.name == name) return s.offset;
  }
  return -1;
}

void StepRandom(VecEnv* env, int steps, uint64_t seed,
                const std::function<void(VecEnv&)>& after_step = nullptr) {
  Rng rng(seed);
  for (int s = 0; s < steps; ++s) {
    env->Step(RandomActions(&rng, env->action_dim(), env->num_envs()));
    if (after_step) after_step(*env);
  }
}

TEST(VecEnvRegistrySweep, EveryTerrainTypeAsTheOnlyColumn) {
  for (const std::string& type : AllTerrainTypeNames()) {
    EnvConfig config = SmallEnvConfig();
    config.num_envs = 2;
    config.terrain.types = {type};
    VecEnv env(config);
    ASSERT_EQ(env.spec().terrain.types, std::vector<std::string>{type});
    EXPECT_EQ(env.spec().terrain.mode, "curriculum");
    EXPECT_GT(env.spec().terrain.hfield_rows, 0);
    env.Reset();
    CheckSpecAndValues(env, type + " after reset");
    // Spawned on the terrain surface: pelvis at spawn_height above the terrain under it.
    for (int i = 0; i < env.num_envs(); ++i) {
      EXPECT_NEAR(env.state(i).base_height, config.robot.spawn_height, 1e-9) << type;
      int level = -1, column = -1;
      const Eigen::Vector3d p = env.state(i).base_pos_w;
      ASSERT_TRUE(env.terrain().TileAt(p.x(), p.y(), &level, &column)) << type;
      EXPECT_EQ(level, env.curriculum().level(i));
      EXPECT_EQ(column, 0);
    }
    StepRandom(&env, 20, 3, [&](VecEnv& e) { CheckSpecAndValues(e, type + " step"); });
    EXPECT_EQ(env.unstable_count(), 0) << type;
  }
}

// The curriculum levels a checkpoint carries: read back as set, applied from the next Reset()
// (robots spawn on the tiles of those levels), clamped to the map; wrong sizes are errors.
TEST(VecEnvCurriculum, LevelsSetBeforeResetAreWhereTheRobotsSpawn) {
  EnvConfig config = SmallEnvConfig();
  config.num_envs = 3;
  config.terrain.types = {"flat", "rough"};
  config.terrain.num_levels = 4;
  config.terrain.max_init_level = 0;  // every fresh start at level 0
  VecEnv env(config);
  env.Reset();
  EXPECT_EQ(env.CurriculumLevels(), (std::vector<int>{0, 0, 0}));
  env.SetCurriculumLevels({3, 1, 9});
  EXPECT_EQ(env.CurriculumLevels(), (std::vector<int>{0, 0, 0}));  // until the next Reset
  env.Reset();
  EXPECT_EQ(env.CurriculumLevels(), (std::vector<int>{3, 1, 3}));  // 9 clamped to the top
  for (int i = 0; i < env.num_envs(); ++i) {
    int level = -1, column = -1;
    const Eigen::Vector3d p = env.state(i).base_pos_w;
    ASSERT_TRUE(env.terrain().TileAt(p.x(), p.y(), &level, &column));
    EXPECT_EQ(level, env.curriculum().level(i));
  }
  env.Reset();  // applied once: a later Reset draws fresh start levels again
  EXPECT_EQ(env.CurriculumLevels(), (std::vector<int>{0, 0, 0}));
  EXPECT_THROW(env.SetCurriculumLevels({1, 2}), std::runtime_error);
  // Without a curriculum there is nothing to carry.
  config.terrain.curriculum = false;
  VecEnv fixed(config);
  EXPECT_TRUE(fixed.CurriculumLevels().empty());
}

TEST(VecEnvRegistrySweep, EveryRewardTermAtOnceAndAlone) {
  const auto& registry = RewardRegistry();
  ASSERT_GE(registry.size(), 17u);
  {
    EnvConfig config = SmallEnvConfig();
    config.rewards.clear();
    for (const auto& [name, factory] : registry) config.rewards.push_back(Reward(name, 1.0));
    VecEnv env(config);
    EXPECT_EQ(env.spec().reward_names.size(), registry.size());
    for (double w : env.spec().reward_weights) EXPECT_EQ(w, 1.0);
    env.Reset();
    StepRandom(&env, 20, 4, [](VecEnv& e) { CheckSpecAndValues(e, "all rewards"); });
  }
  for (const auto& [name, factory] : registry) {
    EnvConfig config = SmallEnvConfig();
    config.num_envs = 2;
    config.rewards = {Reward(name, 1.0)};
    VecEnv env(config);
    ASSERT_EQ(env.spec().reward_names, std::vector<std::string>{name});
    env.Reset();
    // Terms are non-negative magnitudes: with weight +1 every reward is >= 0.
    StepRandom(&env, 15, 5, [&](VecEnv& e) {
      CheckSpecAndValues(e, name);
      EXPECT_GE(e.rewards().minCoeff(), 0.0f) << name;
    });
  }
}

TEST(VecEnvRegistrySweep, EveryHeightmapSource) {
  for (const auto& [source, factory] : HeightmapSourceRegistry()) {
    EnvConfig config = SmallEnvConfig();
    config.heightmap.source = source;
    if (source == "noisy") {
      config.heightmap.noise = {0.05, 0.05, 0.05, 0.3, 0.05, 0.01};
    }
    VecEnv env(config);
    EXPECT_EQ(env.spec().heightmap_source, source);
    EXPECT_TRUE(env.spec().heightmap_enabled);
    env.Reset();
    const int policy_hm = SliceOffset(env.spec().policy_slices, "heightmap");
    const int critic_hm = SliceOffset(env.spec().critic_slices, "heightmap_gt");
    ASSERT_GE(policy_hm, 0);
    ASSERT_GE(critic_hm, 0);
    const int np = env.spec().heightmap_grid.num_points();
    double max_diff = 0;
    StepRandom(&env, 20, 6, [&](VecEnv& e) {
      CheckSpecAndValues(e, source);
      // The observations carry the source's and the ground-truth maps.
      EXPECT_TRUE(e.policy_obs().middleRows(policy_hm, np) == e.heightmap().cast<float>());
      EXPECT_TRUE(e.critic_obs().middleRows(critic_hm, np) ==
                  e.heightmap_ground_truth().cast<float>());
      max_diff = std::max(max_diff, (e.heightmap() - e.heightmap_ground_truth()).cwiseAbs().maxCoeff());
    });
    if (source == "ground_truth") {
      EXPECT_EQ(max_diff, 0.0);
    } else {
      EXPECT_GT(max_diff, 0.01) << source << " adds no noise";
    }
  }
}

TEST(VecEnvEpisodes, TimeOutsExactlyAtMaxEpisodeSteps) {
  EnvConfig config = SmallEnvConfig();
  config.terrain.mode = "plane";
  config.episode_length_s = 0.2;
  config.terminations.min_base_height = -1.0;  // nothing but the time limit ends an episode
  config.terminations.max_tilt = 3.2;
  config.terminations.illegal_contact_bodies.clear();
  VecEnv env(config);
  ASSERT_EQ(env.max_episode_steps(), 10);
  env.Reset();
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(env.action_dim(), env.num_envs());
  for (int s = 1; s <= 35; ++s) {
    env.Step(zero);
    const float expected = s % 10 == 0 ? 1.0f : 0.0f;
    for (int i = 0; i < env.num_envs(); ++i) {
      ASSERT_EQ(env.time_outs()[i], expected) << "step " << s;
      ASSERT_EQ(env.dones()[i], expected) << "step " << s;
      ASSERT_EQ(env.state(i).episode_step, s % 10);
    }
    if (expected == 1.0f) {
      // Auto-reset: the observation is the first of the new episode.
      for (int i = 0; i < env.num_envs(); ++i) {
        EXPECT_EQ(env.data(i)->time, 0.0);
        EXPECT_NEAR(env.state(i).base_height, config.robot.spawn_height, 1e-9);
        EXPECT_EQ(env.state(i).action.squaredNorm(), 0.0);
      }
    }
  }
  const EpisodeStats& e = env.episode_stats();
  EXPECT_EQ(e.episodes, 3 * env.num_envs());
  EXPECT_EQ(e.terminations, 0);
  EXPECT_NEAR(e.length_s_sum, e.episodes * 0.2, 1e-9);
  for (size_t k = 0; k < e.names.size(); ++k) {
    if (e.names[k] == "end/time_out") {
      EXPECT_EQ(e.sums[k], e.episodes);
    } else if (e.names[k].rfind("end/", 0) == 0) {
      EXPECT_EQ(e.sums[k], 0.0) << e.names[k];
    }
  }
}

double StatSum(const EpisodeStats& e, const std::string& name) {
  for (size_t k = 0; k < e.names.size(); ++k) {
    if (e.names[k] == name) return e.sums[k];
  }
  ADD_FAILURE() << "no episode stat " << name;
  return 0;
}

TEST(VecEnvEpisodes, TerminationsAreNotTimeOuts) {
  // min_base_height above the spawn height: every step ends by a termination.
  EnvConfig config = SmallEnvConfig();
  config.episode_length_s = 0.04;  // 2 steps: a time-out would be possible, a termination wins
  config.terminations.min_base_height = 5.0;
  config.rewards = {Reward("termination", -200.0), Reward("track_lin_vel_xy_exp", 1.0)};
  VecEnv env(config);
  env.Reset();
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(env.action_dim(), env.num_envs());
  const int steps = 6;
  for (int s = 0; s < steps; ++s) {
    env.Step(zero);
    for (int i = 0; i < env.num_envs(); ++i) {
      EXPECT_EQ(env.dones()[i], 1.0f);
      EXPECT_EQ(env.time_outs()[i], 0.0f);
      EXPECT_EQ(env.state(i).episode_step, 0);  // reset
      // The penalty is weight * dt on the terminating step (plus the tracking term's share).
      EXPECT_LE(env.rewards()[i], -200.0f * 0.02f + 1.0f * 0.02f + 1e-5f);
      EXPECT_GE(env.rewards()[i], -200.0f * 0.02f - 1e-5f);
    }
  }
  const EpisodeStats& e = env.episode_stats();
  const int episodes = steps * env.num_envs();
  EXPECT_EQ(e.episodes, episodes);
  EXPECT_EQ(e.terminations, episodes);
  EXPECT_NEAR(e.length_s_sum, episodes * 0.02, 1e-9);
  EXPECT_EQ(StatSum(e, "end/base_height"), episodes);
  EXPECT_EQ(StatSum(e, "end/time_out"), 0.0);
  EXPECT_NEAR(StatSum(e, "reward/termination"), -200.0 * 0.02 * episodes, 1e-9);
  double end_sum = 0;
  for (size_t k = 0; k < e.names.size(); ++k) {
    if (e.names[k].rfind("end/", 0) == 0) end_sum += e.sums[k];
  }
  EXPECT_EQ(end_sum, e.episodes);
  // The return is the sum of the reward terms' episode sums.
  EXPECT_NEAR(e.return_sum,
              StatSum(e, "reward/termination") + StatSum(e, "reward/track_lin_vel_xy_exp"), 1e-9);

  EpisodeStats& stats = env.episode_stats();
  stats.Clear();
  EXPECT_EQ(stats.episodes, 0);
  EXPECT_EQ(StatSum(stats, "end/base_height"), 0.0);
}

TEST(VecEnvEpisodes, TiltAndDroppedRobotTerminate) {
  // A tiny tilt limit: the unheld robot leans past it within a few steps.
  EnvConfig config = SmallEnvConfig();
  config.terrain.mode = "plane";
  config.terminations.max_tilt = 1e-3;
  config.terminations.illegal_contact_bodies.clear();
  config.terminations.min_base_height = -1.0;
  {
    VecEnv env(config);
    env.Reset();
    const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(env.action_dim(), env.num_envs());
    for (int s = 0; s < 50; ++s) {
      env.Step(zero);
      EXPECT_EQ(env.time_outs().sum(), 0.0f);
      for (int i = 0; i < env.num_envs(); ++i) {
        if (env.dones()[i] == 0.0f) {
          // Still running: within the tilt limit.
          EXPECT_GE(-env.state(i).projected_gravity_b.z(), std::cos(1e-3));
        }
      }
    }
    const EpisodeStats& e = env.episode_stats();
    EXPECT_GT(e.episodes, 0);
    EXPECT_EQ(e.terminations, e.episodes);
    EXPECT_EQ(StatSum(e, "end/tilt"), e.episodes);
  }
  // Dropped from 1.5 m above the default spawn height onto a plane: it lands badly, and every
  // episode that ends is a termination (the 20 s limit is far away).
  config.terminations = TerminationConfig();
  config.robot.spawn_height = 2.3;
  VecEnv env(config);
  env.Reset();
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(env.action_dim(), env.num_envs());
  for (int s = 0; s < 100; ++s) {
    env.Step(zero);
    EXPECT_EQ(env.time_outs().sum(), 0.0f);
  }
  const EpisodeStats& e = env.episode_stats();
  EXPECT_GE(e.episodes, env.num_envs());
  EXPECT_EQ(e.terminations, e.episodes);
  EXPECT_EQ(StatSum(e, "end/time_out"), 0.0);
  EXPECT_EQ(env.unstable_count(), 0);
}

TEST(VecEnvBlind, DisabledHeightmapDropsThePolicySliceOnly) {
  EnvConfig sighted = SmallEnvConfig();
  EnvConfig blind = sighted;
  blind.heightmap.enabled = false;
  VecEnv a(sighted), b(blind);
  EXPECT_TRUE(a.spec().heightmap_enabled);
  EXPECT_FALSE(b.spec().heightmap_enabled);
  EXPECT_EQ(b.spec().heightmap_source, "");
  EXPECT_EQ(a.spec().policy_obs_dim - b.spec().policy_obs_dim, 165);
  EXPECT_EQ(SliceOffset(b.spec().policy_slices, "heightmap"), -1);
  EXPECT_EQ(b.spec().critic_obs_dim, a.spec().critic_obs_dim);
  EXPECT_GE(SliceOffset(b.spec().critic_slices, "heightmap_gt"), 0);
  // The heightmap does not act on the physics and draws no noise, so the blind env's
  // observations are the sighted env's without the heightmap rows.
  const int hm = SliceOffset(a.spec().policy_slices, "heightmap");
  ASSERT_EQ(hm, a.spec().policy_obs_dim - 165);  // last term of the default policy group
  a.Reset();
  b.Reset();
  Rng rng(11);
  for (int s = 0; s < 30; ++s) {
    ASSERT_TRUE(a.critic_obs() == b.critic_obs()) << "step " << s;
    ASSERT_TRUE(a.policy_obs().topRows(hm) == b.policy_obs()) << "step " << s;
    const Eigen::MatrixXf actions = RandomActions(&rng, a.action_dim(), a.num_envs());
    a.Step(actions);
    b.Step(actions);
  }
  // A critic that asks for the policy's heightmap needs one.
  blind.critic_obs.terms.push_back(Obs("heightmap"));
  EXPECT_THROW(VecEnv{blind}, ConfigError);
}

// The small test env on the plane with num_envs envs.
EnvConfig PlaneEnvConfig(int num_envs) {
  EnvConfig config = SmallEnvConfig();
  config.terrain.mode = "plane";
  config.num_envs = num_envs;
  return config;
}

TEST(VecEnvStability, ZeroActionsOnAPlaneRaiseNoMujocoWarnings) {
  VecEnv env(PlaneEnvConfig(3));
  env.Reset();
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(env.action_dim(), env.num_envs());
  int dones = 0;
  for (int s = 0; s < 50; ++s) {  // 1 s
    env.Step(zero);
    dones += static_cast<int>(env.dones().sum());
    for (int i = 0; i < env.num_envs(); ++i) {
      ASSERT_EQ(testing::CountWarnings(env.data(i)), 0) << "step " << s;
      ASSERT_TRUE(env.policy_obs().col(i).allFinite());
    }
  }
  EXPECT_EQ(env.unstable_count(), 0);
  // Without a policy the robot may fall (the gains cannot hold the pose), but not before it
  // has stood for a few control steps.
  EXPECT_LE(dones, 3 * env.num_envs());
}

// Each foot's contact_force_w is the terrain's force on that foot: MuJoCo's own sum of the
// contact forces on the foot body (cfrc_ext, linear part, from mj_rnePostConstraint), and it
// holds the robot up (positive z) while the foot stands on the plane.
TEST(VecEnvContacts, FootContactForceIsTheTerrainForceOnTheFootBody) {
  const EnvConfig config = PlaneEnvConfig(2);
  VecEnv env(config);
  env.Reset();
  const mjModel* m = env.model();
  int foot_body[2];
  for (int f = 0; f < 2; ++f) {
    foot_body[f] = mj_name2id(m, mjOBJ_BODY, config.robot.foot_bodies[f].c_str());
    ASSERT_GE(foot_body[f], 0) << config.robot.foot_bodies[f];
  }
  mjData* copy = mj_makeData(m);
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(env.action_dim(), env.num_envs());
  int checked = 0;
  for (int s = 0; s < 15; ++s) {
    env.Step(zero);
    for (int i = 0; i < env.num_envs(); ++i) {
      if (env.dones()[i] > 0.0f) continue;  // the state after a reset has no contacts yet
      mj_copyData(copy, m, env.data(i));
      mj_rnePostConstraint(m, copy);
      for (int f = 0; f < 2; ++f) {
        const FootState& foot = env.state(i).feet[f];
        const Eigen::Map<const Eigen::Vector3d> expected(copy->cfrc_ext + 6 * foot_body[f] + 3);
        EXPECT_LT((foot.contact_force_w - expected).norm(), 1e-6 * (1.0 + expected.norm()))
            << "env " << i << " foot " << f << " step " << s;
        if (foot.in_contact) {
          EXPECT_GT(foot.contact_force_w.z(), 0.0);
          ++checked;
        }
      }
    }
  }
  mj_deleteData(copy);
  EXPECT_GT(checked, 10);  // the feet stood for most of the steps
}

TEST(VecEnvContacts, SolePointsAreTheFootCollisionGeomsInTheWorld) {
  const EnvConfig config = PlaneEnvConfig(2);
  VecEnv env(config);
  env.Reset();
  const Eigen::MatrixXf zero = Eigen::MatrixXf::Zero(env.action_dim(), env.num_envs());
  for (int s = 0; s < 3; ++s) env.Step(zero);
  const mjModel* m = env.model();
  for (int f = 0; f < 2; ++f) {
    // The G1's four sole spheres, in the order of the model's geoms.
    const std::string side = f == 0 ? "left" : "right";
    const std::vector<std::string> names = {side + "_foot_heel_l", side + "_foot_heel_r",
                                            side + "_foot_toe_l", side + "_foot_toe_r"};
    const FootState& foot = env.state(0).feet[f];
    ASSERT_EQ(foot.sole_points_w.cols(), 4) << side;
    for (int k = 0; k < 4; ++k) {
      const int g = mj_name2id(m, mjOBJ_GEOM, names[k].c_str());
      ASSERT_GE(g, 0) << names[k];
      const Eigen::Map<const Eigen::Vector3d> expected(env.data(0)->geom_xpos + 3 * g);
      EXPECT_LT((foot.sole_points_w.col(k) - expected).norm(), 1e-12) << names[k];
    }
    // Standing on the plane: the spheres (radius 1.5 cm) rest on it.
    EXPECT_NEAR(foot.sole_points_w.row(2).mean(), 0.015, 0.01) << side;
  }
}

TEST(VecEnvBenchmarkBaseline, PhysicsOnlyStepsTheSamePhysicsAndNothingElse) {
  EnvConfig config = SmallEnvConfig();
  VecEnv full(config), physics(config);
  full.Reset();
  physics.Reset();
  const Eigen::MatrixXf obs = physics.policy_obs();
  const EnvSpec& spec = physics.spec();
  Rng rng(9);
  for (int s = 1; s <= 5; ++s) {
    const Eigen::MatrixXf actions = RandomActions(&rng, full.action_dim(), full.num_envs());
    full.Step(actions);
    physics.StepPhysicsOnly(actions);
    ASSERT_EQ(full.dones().sum(), 0.0f);  // no reset yet: both ran the same substeps
    for (int i = 0; i < config.num_envs; ++i) {
      EXPECT_NEAR(physics.data(i)->time, s * spec.decimation * spec.physics_dt, 1e-12);
      const mjModel* m = physics.model();
      for (int k = 0; k < m->nq; ++k) ASSERT_EQ(physics.data(i)->qpos[k], full.data(i)->qpos[k]);
      for (int k = 0; k < m->nu; ++k) ASSERT_EQ(physics.data(i)->ctrl[k], full.data(i)->ctrl[k]);
    }
  }
  // Nothing but the physics: observations, state and timings stay as they were.
  EXPECT_TRUE(physics.policy_obs() == obs);
  EXPECT_EQ(physics.state(0).episode_step, 0);
  EXPECT_EQ(physics.timings().steps, 0);
  EXPECT_EQ(full.timings().steps, 5);
  const StepTimings& t = full.timings();
  for (double part : {t.physics, t.state, t.rewards, t.resets, t.heightmap, t.observations}) {
    EXPECT_GE(part, 0.0);
  }
  full.ClearTimings();
  EXPECT_EQ(full.timings().steps, 0);
}

TEST(VecEnvObservations, HistoryMultipliesTheGroupDimension) {
  EnvConfig config = SmallEnvConfig();
  config.num_envs = 2;
  VecEnv one(config);
  config.policy_obs.history = 3;
  VecEnv three(config);
  EXPECT_EQ(three.spec().policy_obs_dim, 3 * one.spec().policy_obs_dim);
  EXPECT_EQ(three.spec().policy_slices.size(), 3 * one.spec().policy_slices.size());
  EXPECT_EQ(three.spec().critic_obs_dim, one.spec().critic_obs_dim);
  EXPECT_EQ(three.policy_obs().rows(), three.spec().policy_obs_dim);
  three.Reset();
  // After a reset all frames hold the first observation.
  const int frame = one.spec().policy_obs_dim;
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(three.policy_obs().block(0, i, frame, 1) == three.policy_obs().block(frame, i, frame, 1));
    EXPECT_TRUE(three.policy_obs().block(0, i, frame, 1) ==
                three.policy_obs().block(2 * frame, i, frame, 1));
  }
  const Eigen::MatrixXf first = three.policy_obs();
  three.Step(Eigen::MatrixXf::Zero(three.action_dim(), 2));
  // The newest frame moved to the end; the previous newest is now the middle frame.
  EXPECT_TRUE(three.policy_obs().middleRows(frame, frame) == first.bottomRows(frame));
  EXPECT_FALSE(three.policy_obs().bottomRows(frame) == first.bottomRows(frame));
}

TEST(VecEnvConfig, InvalidSettingsNameTheirPath) {
  auto expect_path = [](EnvConfig c, const std::string& path) {
    try {
      VecEnv env(c);
      ADD_FAILURE() << "no error for " << path;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.path(), path) << e.what();
    }
  };
  EnvConfig c = SmallEnvConfig();
  c.num_envs = 0;
  expect_path(c, "env.num_envs");
  c = SmallEnvConfig();
  c.terrain.types = {"flat", "lava"};
  expect_path(c, "terrain.types");
  c = SmallEnvConfig();
  c.heightmap.source = "sonar";
  expect_path(c, "heightmap.source");
  c = SmallEnvConfig();
  c.rewards.push_back(Reward("feet_slid", -1.0));
  expect_path(c, "rewards.feet_slid");
  c = SmallEnvConfig();
  c.policy_obs.terms[2].name = "velocity_command";
  expect_path(c, "observations.policy.terms[2].name");
  c = SmallEnvConfig();
  c.robot.joints[4].name = "left_ankle";
  expect_path(c, "robot.joints[4].name");
  c = SmallEnvConfig();
  c.commands.vx_min = 2.0;
  expect_path(c, "commands.vx_min");
}

// PD controller on the G1 model.
class PdControllerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_.joints = testing::G1Joints();
    terrain_config_.mode = "plane";
    terrain_ = std::make_unique<TerrainMap>(terrain_config_);
    model_ = BuildSceneModel(robot_, SimConfig(), *terrain_);
    ASSERT_NE(model_, nullptr);
    data_.reset(mj_makeData(model_.get()));
  }
  RobotConfig robot_;
  TerrainConfig terrain_config_;
  std::unique_ptr<TerrainMap> terrain_;
  MjModelPtr model_;
  MjDataPtr data_;
};

TEST_F(PdControllerTest, TargetIsDefaultPlusScaledAction) {
  robot_.action_scale = 0.4;
  const PdController pd(model_.get(), robot_);
  ASSERT_EQ(pd.num_joints(), 23);
  std::vector<float> action(23);
  for (int i = 0; i < 23; ++i) action[i] = 0.1f * (i - 11);
  std::vector<double> targets(23);
  pd.Targets(action.data(), targets.data());
  for (int i = 0; i < 23; ++i) {
    EXPECT_NEAR(targets[i], robot_.joints[i].default_pos + 0.4 * action[i], 1e-12) << i;
  }
}

TEST_F(PdControllerTest, TorquesArePdClippedToTheMotorLimits) {
  const PdController pd(model_.get(), robot_);
  mj_resetData(model_.get(), data_.get());
  pd.SetDefaultPose(data_.get());
  // Small offsets stay linear; large ones saturate at the actuator's ctrlrange.
  for (double offset : {0.01, -0.02, 3.0, -3.0}) {
    std::vector<double> targets(23);
    for (int i = 0; i < 23; ++i) {
      data_->qvel[pd.dof_adr()[i]] = 0.5;
      targets[i] = robot_.joints[i].default_pos + offset;
    }
    std::vector<double> torque(23);
    pd.Apply(targets.data(), data_.get(), torque.data());
    for (int i = 0; i < 23; ++i) {
      const int act = pd.actuator_id()[i];
      const double limit = model_->actuator_ctrlrange[2 * act + 1];
      EXPECT_EQ(pd.torque_limit()[i], limit);
      const double raw = robot_.joints[i].kp * offset - robot_.joints[i].kd * 0.5;
      const double expected = std::clamp(raw, -limit, limit);
      EXPECT_NEAR(torque[i], expected, 1e-9) << robot_.joints[i].name << " offset " << offset;
      EXPECT_EQ(data_->ctrl[act], torque[i]);
      EXPECT_LE(std::abs(torque[i]), limit);
    }
  }
  // The documented limits: hips and waist 88, knees 139, ankles 50, arms 25 N m.
  EXPECT_EQ(pd.torque_limit()[0], 88.0);
  EXPECT_EQ(pd.torque_limit()[3], 139.0);
  EXPECT_EQ(pd.torque_limit()[4], 50.0);
  EXPECT_EQ(pd.torque_limit()[12], 88.0);
  EXPECT_EQ(pd.torque_limit()[16], 25.0);
}

TEST(PdController, GearedMotorLimitsAreJointTorques) {
  // A motor with gear 2 and ctrlrange +-10 exerts up to 20 N m on its joint; the controller
  // reports joint torques and writes ctrl = torque / gear.
  const std::string path = ::testing::TempDir() + "/pd_gear_test.xml";
  std::ofstream(path) << R"(<mujoco>
  <worldbody><body><joint name="j" type="hinge"/><geom size="0.1" mass="1"/></body></worldbody>
  <actuator><motor name="j" joint="j" gear="2" ctrllimited="true" ctrlrange="-10 10"/></actuator>
</mujoco>)";
  char error[1000] = "";
  MjModelPtr model(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  ASSERT_NE(model, nullptr) << error;
  std::remove(path.c_str());
  MjDataPtr data(mj_makeData(model.get()));
  RobotConfig robot;
  robot.joints = {{"j", 0.0, 100.0, 0.0}};
  const PdController pd(model.get(), robot);
  EXPECT_EQ(pd.torque_limit()[0], 20.0);
  for (double target : {0.05, 1.0}) {
    double torque = 0;
    pd.Apply(&target, data.get(), &torque);
    EXPECT_NEAR(torque, std::min(100.0 * target, 20.0), 1e-12);
    EXPECT_NEAR(data->ctrl[0] * model->actuator_gear[0], torque, 1e-12);
    mj_forward(model.get(), data.get());
    EXPECT_NEAR(data->qfrc_actuator[0], torque, 1e-12);
  }
}

}  // namespace
}  // namespace hmloco
