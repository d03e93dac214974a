// N humanoid envs on one shared mjModel, one mjData each, stepped in parallel with OpenMP.
// Each env owns its RNG (seeded seed + env_id) and touches only its own state on the worker
// threads, so results do not depend on the thread count. Lifecycle (mujoco_mpc): construct
// (build terrain and model, resolve names, validate) -> allocate -> Reset -> Step.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "envs/env_config.h"
#include "envs/env_spec.h"
#include "envs/heightmap/heightmap_source.h"
#include "envs/mdp/command_sampler.h"
#include "envs/mdp/robot_state_updater.h"
#include "envs/mdp/terrain_curriculum.h"
#include "envs/observations/observation_manager.h"
#include "envs/pd_controller.h"
#include "envs/random.h"
#include "envs/mdp/termination_terms.h"
#include "envs/rewards/reward_manager.h"
#include "envs/scene.h"
#include "envs/terrain/terrain_map.h"
#include "envs/vec_env_interface.h"

namespace hmloco {

// Wall-clock seconds spent in each part of Step, summed over calls (worker time, summed over
// threads, for the parts inside the per-env loop).
struct StepTimings {
  double physics = 0, state = 0, rewards = 0, resets = 0, heightmap = 0, observations = 0;
  double total = 0;  // wall time of Step
  int steps = 0;
};

// The left-right mirror of the env's observation groups and actions (envs/observations/
// observation_mirror.h), for symmetry augmentation.
struct EnvMirrors {
  SignedPermutation policy_obs;  // (policy_obs_dim)
  SignedPermutation critic_obs;  // (critic_obs_dim)
  SignedPermutation actions;     // (action_dim)
};

class VecEnv : public VecEnvInterface {
 public:
  // Throws ConfigError naming the config path of any invalid setting. The envs are envs
  // [first_env_index, + num_envs) of a larger job (one rank of a data-parallel training): seeds
  // and terrain columns follow the job index, so two ranks of N envs run what one process of 2N
  // envs would.
  explicit VecEnv(const EnvConfig& config, int first_env_index = 0);
  ~VecEnv() override;

  const EnvSpec& spec() const { return spec_; }
  const EnvConfig& config() const { return config_; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data(int env) const { return data_[env]; }
  const RobotState& state(int env) const { return states_[env]; }
  const TerrainMap& terrain() const { return *terrain_; }
  const TerrainCurriculum& curriculum() const { return *curriculum_; }
  const RewardManager& rewards_manager() const { return *rewards_; }
  // (num_points x num_envs): the policy's heightmap source and the ground truth.
  const Eigen::MatrixXd& heightmap() const { return heightmap_; }
  const Eigen::MatrixXd& heightmap_ground_truth() const { return *heightmap_gt_; }
  int threads() const { return threads_; }
  // Throws ConfigError naming the observation term without a mirror rule, or the joint that is
  // not the mirror of its partner.
  EnvMirrors Mirrors() const;
  // MuJoCo warnings / non-finite states seen (each ended that env's episode).
  long unstable_count() const;

  // VecEnvInterface.
  int num_envs() const override { return spec_.num_envs; }
  int action_dim() const override { return spec_.action_dim; }
  int policy_obs_dim() const override { return spec_.policy_obs_dim; }
  int critic_obs_dim() const override { return spec_.critic_obs_dim; }
  double step_dt() const override { return spec_.step_dt; }
  int max_episode_steps() const override { return spec_.max_episode_steps; }
  void Reset() override;
  void Step(const Eigen::MatrixXf& actions) override;
  const Eigen::MatrixXf& policy_obs() const override { return policy_obs_; }
  const Eigen::MatrixXf& critic_obs() const override { return critic_obs_; }
  const Eigen::VectorXf& rewards() const override { return rewards_buf_; }
  const Eigen::VectorXf& dones() const override { return dones_; }
  const Eigen::VectorXf& time_outs() const override { return time_outs_; }
  // The termination term that ended env's episode in the last Step() ("tilt", "time_out", ...;
  // envs/mdp/termination_terms.h), "" when the episode goes on.
  const std::string& EndedBy(int env) const;
  EpisodeStats& episode_stats() override { return episode_stats_; }
  double mean_terrain_level() const override { return curriculum_->MeanLevel(); }
  std::vector<int> CurriculumLevels() const override;
  // Throws std::runtime_error when `levels` is not one level per env.
  void SetCurriculumLevels(const std::vector<int>& levels) override;
  // "level/<type>": mean curriculum level of the envs on each terrain type (curriculum maps).
  std::vector<std::string> gauge_names() const override;
  void ReadGauges(std::vector<double>* values) const override;

  // The benchmark's baseline: the same envs stepping `decimation` substeps with PD torques for
  // `actions`, and nothing else (no state, rewards, resets or observations).
  void StepPhysicsOnly(const Eigen::MatrixXf& actions);
  const StepTimings& timings() const { return timings_; }
  void ClearTimings() { timings_ = StepTimings(); }

 private:
  // Per env: touched only by the thread stepping that env.
  struct Slot {
    Rng rng;
    int command_timer = 0;
    Eigen::Vector2d spawn_xy = Eigen::Vector2d::Zero();
    int warnings = 0;  // MuJoCo warning count at the last check
    bool reset_observation = true;
    double episode_return = 0, lin_err_sum = 0, ang_err_sum = 0;
    long unstable = 0;
    // The episode that ended in this step (its terminations_ index, kRunning if none), reduced
    // into episode_stats_ after the loop.
    int ended = kRunning;
    double ended_return = 0, ended_length_s = 0, ended_lin_err = 0, ended_ang_err = 0;
    Eigen::VectorXd ended_term_sums;  // (num_reward_terms)
    std::array<double, 4> part_seconds{};  // physics, state, rewards, resets
  };

  void ResetEnv(int env);
  void StepEnv(int env, const float* action);
  static constexpr int kRunning = -1;
  // The index in terminations_ of the first term that fires after env's step, or kRunning.
  int CheckTermination(int env, bool unstable) const;
  void ReduceEpisodeStats();
  void ComputeHeightmaps();
  void ComputeObservations();

  EnvConfig config_;
  EnvSpec spec_;
  int threads_ = 1;
  std::unique_ptr<TerrainMap> terrain_;
  MjModelPtr model_;
  std::vector<MjDataPtr> data_owned_;
  std::vector<mjData*> data_;  // (num_envs)
  std::unique_ptr<PdController> pd_;
  std::unique_ptr<RobotStateUpdater> updater_;
  std::unique_ptr<RewardManager> rewards_;
  std::unique_ptr<CommandSampler> commands_;
  std::unique_ptr<TerrainCurriculum> curriculum_;
  std::vector<int> restored_levels_;  // (num_envs) from a checkpoint, used by the next Reset()
  std::unique_ptr<ObservationGroup> policy_group_, critic_group_;
  HeightmapContext heightmap_context_;
  std::unique_ptr<HeightmapSource> heightmap_source_;  // null when no policy heightmap
  bool need_ground_truth_ = false;
  std::vector<RobotState> states_;  // (num_envs)
  std::vector<Slot> slots_;         // (num_envs)
  std::vector<TerminationTerm> terminations_;  // in check order (envs/mdp/termination_terms.h)
  int command_resample_steps_ = 1;

  Eigen::MatrixXd targets_;            // (action_dim x num_envs) PD targets of this step
  Eigen::MatrixXd heightmap_;          // (num_points x num_envs) policy source
  Eigen::MatrixXd heightmap_gt_own_;   // (num_points x num_envs) when the source is not GT
  const Eigen::MatrixXd* heightmap_gt_ = nullptr;
  Eigen::MatrixXf policy_obs_;         // (policy_obs_dim x num_envs)
  Eigen::MatrixXf critic_obs_;         // (critic_obs_dim x num_envs)
  Eigen::VectorXf rewards_buf_, dones_, time_outs_;  // (num_envs)
  EpisodeStats episode_stats_;
  // Where the tracking errors and the first end reason sit in episode_stats_ (the reward terms
  // come first, in RewardManager order).
  struct StatSlots {
    int lin_err = -1, ang_err = -1, first_end = -1;
  } stat_slots_;
  StepTimings timings_;
};

}  // namespace hmloco
