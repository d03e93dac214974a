#include "envs/observations/observation_manager.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace hmloco {
namespace {

void CopyVector(const Eigen::VectorXd& v, double* out) {
  std::memcpy(out, v.data(), sizeof(double) * v.size());
}
void Copy3(const Eigen::Vector3d& v, double* out) { out[0] = v[0], out[1] = v[1], out[2] = v[2]; }

}  // namespace

std::vector<std::pair<std::string, ObservationTermDef>> ObservationTermCatalog(int num_joints,
                                                                               int num_points) {
  std::vector<std::pair<std::string, ObservationTermDef>> catalog = {
      {"base_lin_vel", {3, [](const ObservationInput& in, double* o) {
                          Copy3(in.state->base_lin_vel_b, o);
                        }, MirrorRule::kVector,
                        "linear velocity of the base body's free joint (qvel[0:3], world frame) "
                        "rotated into the base frame: R_base^T v (m/s)"}},
      {"base_ang_vel", {3, [](const ObservationInput& in, double* o) {
                          Copy3(in.state->base_ang_vel_b, o);
                        }, MirrorRule::kAxial,
                        "angular velocity of the base body's free joint (qvel[3:6], already in "
                        "the base frame) (rad/s)"}},
      {"projected_gravity", {3, [](const ObservationInput& in, double* o) {
                               Copy3(in.state->projected_gravity_b, o);
                             }, MirrorRule::kVector,
                             "R_base^T (0, 0, -1): the unit gravity direction in the base frame, "
                             "R_base from the free joint's quaternion (qpos[3:7])"}},
      {"velocity_commands", {3, [](const ObservationInput& in, double* o) {
                               const VelocityCommand& c = in.state->command;
                               o[0] = c.vx, o[1] = c.vy, o[2] = c.wz;
                             }, MirrorRule::kCommand,
                             "the commanded (vx, vy, wz): vx, vy in the base's yaw frame (m/s), "
                             "wz the yaw rate (rad/s)"}},
      {"joint_pos_rel", {num_joints, [](const ObservationInput& in, double* o) {
                           CopyVector(in.state->joint_pos_rel, o);
                         }, MirrorRule::kJoints,
                         "q - default_joint_pos per joint, in joint_names order (rad)"}},
      {"joint_vel", {num_joints, [](const ObservationInput& in, double* o) {
                       CopyVector(in.state->joint_vel, o);
                     }, MirrorRule::kJoints,
                     "qdot per joint, in joint_names order (rad/s)"}},
      {"last_action", {num_joints, [](const ObservationInput& in, double* o) {
                         CopyVector(in.state->action, o);
                       }, MirrorRule::kJoints,
                       "the previous control step's raw network output (unclipped, before "
                       "action_scale); zero after a reset"}},
      // The gait clock as a point on the unit circle, continuous across the period boundary.
      {"gait_phase", {2, [](const ObservationInput& in, double* o) {
                        const double angle = 2.0 * M_PI * in.state->gait_phase;
                        o[0] = std::sin(angle), o[1] = std::cos(angle);
                      }, MirrorRule::kHalfPeriod,
                      "[sin, cos](2 pi phase), phase = (time since the reset) / gait_period_s "
                      "mod 1"}},
      // Privileged terms, for the critic (the actor of a deployed robot cannot measure them):
      // contacts and heights above the terrain tell the value function which foot carries the
      // robot and how close a swing is to a riser, which the joints and heightmap only imply.
      {"feet_contact", {2, [](const ObservationInput& in, double* o) {
                          for (int f = 0; f < 2; ++f) o[f] = in.state->feet[f].in_contact;
                        }, MirrorRule::kFeet,
                        "1 if the foot touches the terrain, else 0 (left, right)"}},
      {"feet_height", {2, [](const ObservationInput& in, double* o) {
                         for (int f = 0; f < 2; ++f) o[f] = in.state->feet[f].height;
                       }, MirrorRule::kFeet,
                       "foot body origin above the terrain directly under it (left, right) (m)"}},
      {"base_height", {1, [](const ObservationInput& in, double* o) {
                         o[0] = in.state->base_height;
                       }, MirrorRule::kInvariant,
                       "base (pelvis) origin above the terrain directly under it (m)"}},
  };
  if (num_points > 0) {
    catalog.push_back({"heightmap", {num_points, [num_points](const ObservationInput& in,
                                                              double* o) {
                                       std::memcpy(o, in.heightmap, sizeof(double) * num_points);
                                     }, MirrorRule::kGridRows,
                                     "the heightmap source's grid (heightmap.source, "
                                     "heightmap.convention) (m)"}});
    catalog.push_back({"heightmap_gt", {num_points, [num_points](const ObservationInput& in,
                                                                 double* o) {
                                          std::memcpy(o, in.heightmap_gt,
                                                      sizeof(double) * num_points);
                                        }, MirrorRule::kGridRows,
                                        "the ground-truth heightmap on the same grid "
                                        "(heightmap.convention) (m)"}});
  }
  return catalog;
}

ObservationGroup::ObservationGroup(const std::string& path, const ObservationGroupConfig& config,
                                   int num_joints, int num_points, bool drop_heightmap)
    : path_(path), noise_(config.noise), history_(config.history) {
  if (config.history < 1) {
    throw ConfigError(path + ".history", "must be >= 1, got " + std::to_string(config.history));
  }
  if (config.terms.empty()) throw ConfigError(path + ".terms", "no observation terms");
  const auto catalog = ObservationTermCatalog(num_joints, num_points);
  for (size_t i = 0; i < config.terms.size(); ++i) {
    const ObservationTermConfig& term = config.terms[i];
    if (drop_heightmap && term.name == "heightmap") continue;
    auto it = std::find_if(catalog.begin(), catalog.end(),
                           [&](const auto& entry) { return entry.first == term.name; });
    if (it == catalog.end()) {
      std::string known;
      for (const auto& entry : catalog) known += (known.empty() ? "" : ", ") + entry.first;
      const bool is_heightmap = term.name == "heightmap" || term.name == "heightmap_gt";
      throw ConfigError(path + ".terms[" + std::to_string(i) + "].name",
                        "unknown observation term '" + term.name + "'" +
                            (is_heightmap ? " (heightmap.enabled is false)" : "") +
                            "; known: " + known);
    }
    if (term.clip <= 0) {
      throw ConfigError(path + ".terms[" + std::to_string(i) + "].clip", "must be positive");
    }
    term_configs_.push_back(term);
    term_defs_.push_back(it->second);
  }
  for (size_t i = 0; i < term_defs_.size(); ++i) frame_dim_ += term_defs_[i].size;
  for (int h = 0; h < history_; ++h) {
    int offset = h * frame_dim_;
    for (size_t i = 0; i < term_defs_.size(); ++i) {
      std::string name = term_configs_[i].name;
      if (history_ > 1) name += "@t-" + std::to_string(history_ - 1 - h);
      slices_.push_back({name, offset, term_defs_[i].size});
      offset += term_defs_[i].size;
    }
  }
}

std::vector<ObservationTermSpec> ObservationGroup::term_specs() const {
  std::vector<ObservationTermSpec> specs;
  for (size_t i = 0; i < term_defs_.size(); ++i) {
    specs.push_back({term_configs_[i], term_defs_[i].size, term_defs_[i].definition});
  }
  return specs;
}

SignedPermutation ObservationGroup::Mirror(const MirrorContext& context) const {
  SignedPermutation frame;
  for (size_t i = 0; i < term_defs_.size(); ++i) {
    if (term_defs_[i].mirror == MirrorRule::kNone) {
      throw ConfigError(path_ + ".terms[" + std::to_string(i) + "].name",
                        "observation term '" + term_configs_[i].name +
                            "' has no left-right mirror rule (needed by the symmetry "
                            "augmentation)");
    }
    frame.Append(TermMirror(term_defs_[i].mirror, term_defs_[i].size, context));
  }
  SignedPermutation all;
  for (int h = 0; h < history_; ++h) all.Append(frame);
  return all;
}

void ObservationGroup::Allocate(int num_envs) { frames_.setZero(dim(), num_envs); }

void ObservationGroup::Compute(int env, const ObservationInput& input, bool reset, Rng* rng,
                               float* out) {
  double* column = frames_.col(env).data();
  double* newest = column + (history_ - 1) * frame_dim_;
  if (history_ > 1) {
    std::memmove(column, column + frame_dim_, sizeof(double) * (history_ - 1) * frame_dim_);
  }
  double* cursor = newest;
  for (size_t i = 0; i < term_defs_.size(); ++i) {
    const ObservationTermConfig& cfg = term_configs_[i];
    term_defs_[i].fill(input, cursor);
    for (int k = 0; k < term_defs_[i].size; ++k) {
      double v = cursor[k];
      if (noise_ && cfg.noise > 0) v += rng->Uniform(-cfg.noise, cfg.noise);
      cursor[k] = std::clamp(v, -cfg.clip, cfg.clip) * cfg.scale;
    }
    cursor += term_defs_[i].size;
  }
  if (reset) {
    for (int h = 0; h + 1 < history_; ++h) {
      std::memcpy(column + h * frame_dim_, newest, sizeof(double) * frame_dim_);
    }
  }
  for (int k = 0; k < dim(); ++k) out[k] = static_cast<float>(column[k]);
}

}  // namespace hmloco
