#include "envs/vec_env.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <iterator>

#include "envs/model_checksum.h"
#include "envs/sphere_heightfield_collision.h"

namespace hmloco {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

int WarningCount(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

bool StateIsFinite(const mjModel* m, const mjData* d) {
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return false;
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return false;
  }
  return true;
}

bool GroupUses(const ObservationGroupConfig& group, const std::string& term) {
  for (const auto& t : group.terms) {
    if (t.name == term) return true;
  }
  return false;
}

}  // namespace

VecEnv::VecEnv(const EnvConfig& config, int first_env_index) : config_(config) {
  if (config.num_envs < 1) {
    throw ConfigError("env.num_envs", "must be >= 1, got " + std::to_string(config.num_envs));
  }
  if (config.sim.dt <= 0) throw ConfigError("sim.dt", "must be positive");
  if (config.sim.decimation < 1) throw ConfigError("sim.decimation", "must be >= 1");
  if (config.episode_length_s <= 0) throw ConfigError("env.episode_length_s", "must be positive");
  if (config.threads < 0) throw ConfigError("env.threads", "must be >= 0 (0 = all cores)");
  if (config.terminations.max_tilt <= 0) {
    throw ConfigError("terminations.max_tilt", "must be positive");
  }
  const int n = config.num_envs;
  threads_ = config.threads > 0 ? config.threads : omp_get_max_threads();

  // Construct: terrain, model, names -> ids.
  InstallSphereHeightfieldCollision(config.sim.analytic_sphere_hfield);
  terrain_ = std::make_unique<TerrainMap>(config.terrain);
  model_ = BuildSceneModel(config.robot, config.sim, *terrain_);
  pd_ = std::make_unique<PdController>(model_.get(), config.robot);
  updater_ =
      std::make_unique<RobotStateUpdater>(model_.get(), config.robot, config.terminations, *pd_);
  RewardSetup reward_setup{pd_->joint_names(), pd_->default_pos(), pd_->torque_limit(),
                           terrain_.get()};
  rewards_ = std::make_unique<RewardManager>(config.rewards, reward_setup);
  commands_ = std::make_unique<CommandSampler>(config.commands);
  curriculum_ = std::make_unique<TerrainCurriculum>(*terrain_, config.terrain, n, first_env_index);

  spec_.heightmap_grid = HeightmapGrid::FromConfig(config.heightmap);
  const int num_points = spec_.heightmap_grid.num_points();
  const bool policy_heightmap =
      config.heightmap.enabled && GroupUses(config.policy_obs, "heightmap");
  policy_group_ =
      std::make_unique<ObservationGroup>("observations.policy", config.policy_obs,
                                         pd_->num_joints(), num_points, !config.heightmap.enabled);
  critic_group_ =
      std::make_unique<ObservationGroup>("observations.critic", config.critic_obs,
                                         pd_->num_joints(), num_points, !config.heightmap.enabled);
  if (GroupUses(config.critic_obs, "heightmap") && !policy_heightmap) {
    throw ConfigError("observations.critic.terms",
                      "'heightmap' (the policy's source) needs heightmap.enabled and a policy "
                      "heightmap term; use 'heightmap_gt' for the critic");
  }
  need_ground_truth_ =
      GroupUses(config.policy_obs, "heightmap_gt") || GroupUses(config.critic_obs, "heightmap_gt");

  // Allocate.
  data_owned_.reserve(n);
  for (int i = 0; i < n; ++i) {
    data_owned_.emplace_back(mj_makeData(model_.get()));
    data_.push_back(data_owned_.back().get());
  }
  states_.resize(n);
  slots_.resize(n);
  for (int i = 0; i < n; ++i) {
    updater_->Allocate(&states_[i]);
    slots_[i].rng.Seed(static_cast<uint64_t>(config.seed) +
                       static_cast<uint64_t>(first_env_index + i));
    slots_[i].ended_term_sums.setZero(rewards_->num_terms());
  }
  rewards_->Allocate(n);
  policy_group_->Allocate(n);
  critic_group_->Allocate(n);
  targets_.setZero(pd_->num_joints(), n);
  heightmap_.setZero(num_points, n);
  heightmap_gt_ = &heightmap_;
  heightmap_context_ = {model_.get(),
                        &data_,
                        &states_,
                        terrain_.get(),
                        &spec_.heightmap_grid,
                        &config_.heightmap,
                        n,
                        static_cast<unsigned>(config.seed + first_env_index),
                        config.sim.dt * config.sim.decimation,
                        threads_};
  if (policy_heightmap) {
    heightmap_source_ = MakeHeightmapSource(config.heightmap.source, heightmap_context_);
    heightmap_source_->Allocate(heightmap_context_);
  }
  if (need_ground_truth_ && !(policy_heightmap && config.heightmap.source == "ground_truth")) {
    heightmap_gt_own_.setZero(num_points, n);
    heightmap_gt_ = &heightmap_gt_own_;
  }
  policy_obs_.setZero(policy_group_->dim(), n);
  critic_obs_.setZero(critic_group_->dim(), n);
  rewards_buf_.setZero(n);
  dones_.setZero(n);
  time_outs_.setZero(n);
  terminations_ = TerminationTerms(config.terminations);

  for (const std::string& name : rewards_->names())
    episode_stats_.names.push_back("reward/" + name);
  episode_stats_.names.push_back(kLinVelErrorStat);
  episode_stats_.names.push_back(kAngVelErrorStat);
  for (const TerminationTerm& t : terminations_) episode_stats_.names.push_back("end/" + t.name);
  episode_stats_.sums.assign(episode_stats_.names.size(), 0.0);
  stat_slots_ = {episode_stats_.Index(kLinVelErrorStat), episode_stats_.Index(kAngVelErrorStat),
                 episode_stats_.Index("end/" + terminations_.front().name)};

  // The spec.
  spec_.num_envs = n;
  spec_.action_dim = pd_->num_joints();
  spec_.joint_names = pd_->joint_names();
  spec_.policy_obs_dim = policy_group_->dim();
  spec_.critic_obs_dim = critic_group_->dim();
  spec_.policy_slices = policy_group_->slices();
  spec_.critic_slices = critic_group_->slices();
  spec_.policy_terms = policy_group_->term_specs();
  spec_.critic_terms = critic_group_->term_specs();
  spec_.torque_limits.assign(pd_->torque_limit().data(),
                             pd_->torque_limit().data() + pd_->torque_limit().size());
  spec_.model_checksum = RobotModelChecksum(model_.get());
  spec_.heightmap_enabled = policy_heightmap;
  spec_.heightmap_source = policy_heightmap ? config.heightmap.source : "";
  spec_.reward_names = rewards_->names();
  spec_.reward_weights = rewards_->weights();
  spec_.physics_dt = config.sim.dt;
  spec_.decimation = config.sim.decimation;
  spec_.step_dt = config.sim.dt * config.sim.decimation;
  spec_.max_episode_steps =
      std::max(1, static_cast<int>(std::lround(config.episode_length_s / spec_.step_dt)));
  spec_.terrain = {config.terrain.mode,
                   terrain_->num_levels(),
                   {},
                   terrain_->tile_size(),
                   terrain_->resolution(),
                   terrain_->is_plane() ? 0 : terrain_->nrow(),
                   terrain_->is_plane() ? 0 : terrain_->ncol()};
  for (int c = 0; c < terrain_->num_types(); ++c) {
    spec_.terrain.types.push_back(TerrainTypeName(terrain_->type_of_column(c)));
  }
  command_resample_steps_ = commands_->resample_steps(spec_.step_dt);
}

VecEnv::~VecEnv() = default;

long VecEnv::unstable_count() const {
  long total = 0;
  for (const Slot& s : slots_) total += s.unstable;
  return total;
}

EnvMirrors VecEnv::Mirrors() const {
  MirrorContext context{JointMirror(model_.get(), *pd_),
                        {spec_.heightmap_grid.nx, spec_.heightmap_grid.ny}};
  return {policy_group_->Mirror(context), critic_group_->Mirror(context), context.joints};
}

std::vector<std::string> VecEnv::gauge_names() const {
  std::vector<std::string> names;
  if (terrain_->is_plane()) return names;
  for (int c = 0; c < terrain_->num_types(); ++c) {
    names.push_back(std::string("level/") + TerrainTypeName(terrain_->type_of_column(c)));
  }
  return names;
}

void VecEnv::ReadGauges(std::vector<double>* values) const {
  values->clear();
  if (terrain_->is_plane()) return;
  for (int c = 0; c < terrain_->num_types(); ++c) values->push_back(curriculum_->MeanLevel(c));
}

void VecEnv::ResetEnv(int env) {
  Slot& slot = slots_[env];
  mjData* d = data_[env];
  RobotState& state = states_[env];
  mj_resetData(model_.get(), d);

  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  if (!terrain_->is_plane()) {
    center = terrain_->TileCenter(curriculum_->level(env), curriculum_->column(env));
  }
  const double spread = 0.25 * std::min(config_.terrain.platform, 2.0);
  const Eigen::Vector2d xy = center + Eigen::Vector2d(slot.rng.Uniform(-spread, spread),
                                                      slot.rng.Uniform(-spread, spread));
  const double yaw = slot.rng.Uniform(-M_PI, M_PI);
  mjtNum* q = d->qpos + updater_->root_qpos_adr();
  q[0] = xy.x();
  q[1] = xy.y();
  q[2] = terrain_->Height(xy.x(), xy.y()) + config_.robot.spawn_height;
  q[3] = std::cos(0.5 * yaw);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(0.5 * yaw);
  pd_->SetDefaultPose(d);
  mj_forward(model_.get(), d);

  slot.spawn_xy = xy;
  slot.warnings = WarningCount(d);
  slot.reset_observation = true;
  slot.episode_return = slot.lin_err_sum = slot.ang_err_sum = 0.0;
  slot.command_timer = command_resample_steps_;
  updater_->Reset(d, *terrain_, &state);
  commands_->Sample(&slot.rng, &state.command);
  commands_->UpdateHeading(state.base_yaw, &state.command);
  state.step_dt = spec_.step_dt;
  rewards_->ResetEpisode(env);
  if (heightmap_source_) heightmap_source_->Reset(env);
}

std::vector<int> VecEnv::CurriculumLevels() const {
  if (!curriculum_->enabled()) return {};
  std::vector<int> levels(spec_.num_envs);
  for (int i = 0; i < spec_.num_envs; ++i) levels[i] = curriculum_->level(i);
  return levels;
}

void VecEnv::SetCurriculumLevels(const std::vector<int>& levels) {
  if (!curriculum_->enabled() || levels.empty()) return;
  if (static_cast<int>(levels.size()) != spec_.num_envs) {
    throw std::runtime_error("curriculum levels for " + std::to_string(levels.size()) +
                             " envs, the env has " + std::to_string(spec_.num_envs));
  }
  restored_levels_ = levels;
}

void VecEnv::Reset() {
  episode_stats_.Clear();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int i = 0; i < spec_.num_envs; ++i) {
    curriculum_->Init(i, &slots_[i].rng);  // draws from the env's stream either way
    if (!restored_levels_.empty()) curriculum_->SetLevel(i, restored_levels_[i]);
    ResetEnv(i);
  }
  restored_levels_.clear();
  dones_.setZero();
  time_outs_.setZero();
  rewards_buf_.setZero();
  ComputeHeightmaps();
  ComputeObservations();
}

int VecEnv::CheckTermination(int env, bool unstable) const {
  const TerminationInput input{&states_[env], terrain_.get(), unstable, spec_.max_episode_steps};
  for (size_t i = 0; i < terminations_.size(); ++i) {
    if (terminations_[i].fires(input)) return static_cast<int>(i);
  }
  return kRunning;
}

void VecEnv::StepEnv(int env, const float* action) {
  Slot& slot = slots_[env];
  mjData* d = data_[env];
  RobotState& s = states_[env];
  const mjModel* m = model_.get();
  const auto t0 = Clock::now();

  s.last_action = s.action;
  for (int j = 0; j < spec_.action_dim; ++j) s.action[j] = action[j];
  double* targets = targets_.col(env).data();
  pd_->Targets(action, targets);
  for (int k = 0; k < spec_.decimation; ++k) {
    pd_->Apply(targets, d, s.torque.data());
    mj_step(m, d);
  }
  const auto t1 = Clock::now();

  const int warnings = WarningCount(d);
  const bool unstable = warnings != slot.warnings || !StateIsFinite(m, d);
  slot.warnings = warnings;
  updater_->Update(d, *terrain_, spec_.step_dt, &s);
  ++s.episode_step;
  s.gait_phase = std::fmod(s.episode_step * spec_.step_dt / config_.commands.gait_period_s, 1.0);
  const int end = CheckTermination(env, unstable);
  const bool truncated = end != kRunning && terminations_[end].truncation;
  s.terminated = end != kRunning && !truncated;
  const auto t2 = Clock::now();

  // An unstable step's state is meaningless (MuJoCo may have reset it): it earns nothing.
  const double reward = unstable ? 0.0 : rewards_->Compute(env, s, spec_.step_dt);
  rewards_buf_[env] = static_cast<float>(reward);
  slot.episode_return += reward;
  const VelocityCommand& c = s.command;
  slot.lin_err_sum += std::hypot(c.vx - s.base_lin_vel_b.x(), c.vy - s.base_lin_vel_b.y());
  slot.ang_err_sum += std::abs(c.wz - s.base_ang_vel_b.z());
  const auto t3 = Clock::now();

  dones_[env] = end != kRunning ? 1.0f : 0.0f;
  time_outs_[env] = truncated ? 1.0f : 0.0f;
  slot.ended = end;
  if (end != kRunning) {
    slot.unstable += unstable ? 1 : 0;
    slot.ended_return = slot.episode_return;
    slot.ended_length_s = s.episode_step * spec_.step_dt;
    slot.ended_lin_err = slot.lin_err_sum / s.episode_step;
    slot.ended_ang_err = slot.ang_err_sum / s.episode_step;
    slot.ended_term_sums = rewards_->episode_sums().col(env);
    const double distance = (s.base_pos_w.head<2>() - slot.spawn_xy).norm();
    curriculum_->Update(env, distance, std::hypot(c.vx, c.vy), config_.episode_length_s, &slot.rng);
    ResetEnv(env);
  } else {
    slot.reset_observation = false;
    if (--slot.command_timer <= 0) {
      commands_->Sample(&slot.rng, &s.command);
      slot.command_timer = command_resample_steps_;
    }
    commands_->UpdateHeading(s.base_yaw, &s.command);
  }
  const auto t4 = Clock::now();
  slot.part_seconds[0] += Seconds(t0, t1);
  slot.part_seconds[1] += Seconds(t1, t2);
  slot.part_seconds[2] += Seconds(t2, t3);
  slot.part_seconds[3] += Seconds(t3, t4);
}

void VecEnv::ReduceEpisodeStats() {
  const int num_terms = rewards_->num_terms();
  for (Slot& slot : slots_) {
    if (slot.ended == kRunning) continue;
    EpisodeStats& e = episode_stats_;
    ++e.episodes;
    e.terminations += !terminations_[slot.ended].truncation;
    e.return_sum += slot.ended_return;
    e.length_s_sum += slot.ended_length_s;
    for (int t = 0; t < num_terms; ++t) e.sums[t] += slot.ended_term_sums[t];  // reward/<term>
    e.sums[stat_slots_.lin_err] += slot.ended_lin_err;
    e.sums[stat_slots_.ang_err] += slot.ended_ang_err;
    e.sums[stat_slots_.first_end + slot.ended] += 1.0;  // end/<term>, terminations_ order
  }
}

void VecEnv::ComputeHeightmaps() {
  const auto t0 = Clock::now();
  if (heightmap_source_) heightmap_source_->Compute(heightmap_);
  if (heightmap_gt_ == &heightmap_gt_own_) {
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (int i = 0; i < spec_.num_envs; ++i) {
      SampleGroundTruthHeightmap(*terrain_, spec_.heightmap_grid, config_.heightmap,
                                 states_[i].base_pos_w, states_[i].base_yaw,
                                 heightmap_gt_own_.col(i).data());
    }
  }
  timings_.heightmap += Seconds(t0, Clock::now());
}

void VecEnv::ComputeObservations() {
  const auto t0 = Clock::now();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int i = 0; i < spec_.num_envs; ++i) {
    ObservationInput input{&states_[i], heightmap_.col(i).data(), heightmap_gt_->col(i).data()};
    Slot& slot = slots_[i];
    policy_group_->Compute(i, input, slot.reset_observation, &slot.rng, policy_obs_.col(i).data());
    critic_group_->Compute(i, input, slot.reset_observation, &slot.rng, critic_obs_.col(i).data());
  }
  timings_.observations += Seconds(t0, Clock::now());
}

void VecEnv::Step(const Eigen::MatrixXf& actions) {
  const auto t0 = Clock::now();
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int i = 0; i < spec_.num_envs; ++i) StepEnv(i, actions.col(i).data());
  ReduceEpisodeStats();
  ComputeHeightmaps();
  ComputeObservations();
  for (Slot& slot : slots_) {
    timings_.physics += slot.part_seconds[0];
    timings_.state += slot.part_seconds[1];
    timings_.rewards += slot.part_seconds[2];
    timings_.resets += slot.part_seconds[3];
    slot.part_seconds.fill(0.0);
  }
  timings_.total += Seconds(t0, Clock::now());
  ++timings_.steps;
}

void VecEnv::StepPhysicsOnly(const Eigen::MatrixXf& actions) {
#pragma omp parallel for schedule(static) num_threads(threads_)
  for (int i = 0; i < spec_.num_envs; ++i) {
    double* targets = targets_.col(i).data();
    pd_->Targets(actions.col(i).data(), targets);
    for (int k = 0; k < spec_.decimation; ++k) {
      pd_->Apply(targets, data_[i], nullptr);
      mj_step(model_.get(), data_[i]);
    }
  }
}

const std::string& VecEnv::EndedBy(int env) const {
  static const std::string kNone;
  const int end = slots_.at(env).ended;
  return end == kRunning ? kNone : terminations_[end].name;
}

}  // namespace hmloco
