// Observation groups (policy, critic) assembled from named terms with per-term scale, uniform
// noise and clip, and an optional history. Slices are computed here from the terms, never kept
// by hand, and published in EnvSpec.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "envs/env_config.h"
#include "envs/observations/observation_mirror.h"
#include "envs/random.h"
#include "envs/robot_state.h"

namespace hmloco {

// What observation terms read for one env.
struct ObservationInput {
  const RobotState* state = nullptr;
  const double* heightmap = nullptr;     // (num_points) from the configured source
  const double* heightmap_gt = nullptr;  // (num_points) ground truth
};

struct ObservationSlice {
  std::string name;
  int offset = 0;
  int size = 0;
};

// A term's size, fill function and left-right mirror rule; sizes come from the robot and the
// grid. `definition` says what the raw value is (body, frame, formula, units) for the policy
// contract, so a deployer can compute the term without reading this code.
struct ObservationTermDef {
  int size = 0;
  std::function<void(const ObservationInput&, double* out)> fill;
  MirrorRule mirror = MirrorRule::kNone;
  std::string definition;
};

// A term as a group kept it (a blind group drops "heightmap"): its settings, size and definition.
struct ObservationTermSpec {
  ObservationTermConfig config;
  int size = 0;
  std::string definition;
};

// The explicit name -> term map for a robot with `num_joints` joints and a heightmap of
// `num_points` points (0 when disabled: the heightmap terms are then unavailable).
std::vector<std::pair<std::string, ObservationTermDef>> ObservationTermCatalog(int num_joints,
                                                                               int num_points);

class ObservationGroup {
 public:
  // `path` names the group in errors ("observations.policy"). Terms named "heightmap" are
  // dropped when drop_heightmap is true (a blind policy from the same config).
  ObservationGroup(const std::string& path, const ObservationGroupConfig& config, int num_joints,
                   int num_points, bool drop_heightmap);

  void Allocate(int num_envs);
  int frame_dim() const { return frame_dim_; }
  int dim() const { return frame_dim_ * history_; }
  int history() const { return history_; }
  // Slices of the full observation (history frames oldest first, each frame in term order).
  const std::vector<ObservationSlice>& slices() const { return slices_; }
  const std::vector<ObservationTermConfig>& terms() const { return term_configs_; }
  // The kept terms in order, with their sizes and definitions (EnvSpec, the policy contract).
  std::vector<ObservationTermSpec> term_specs() const;
  // The group's mirror (every history frame mirrored in place; scale, symmetric clip and noise
  // commute with it). Throws ConfigError("<path>.terms[i].name", ...) for a term without a rule.
  SignedPermutation Mirror(const MirrorContext& context) const;

  // Computes env's newest frame and writes the stacked observation into out (dim). On reset,
  // the history is filled with the current frame.
  void Compute(int env, const ObservationInput& input, bool reset, Rng* rng, float* out);

 private:
  std::vector<ObservationTermConfig> term_configs_;
  std::vector<ObservationTermDef> term_defs_;
  std::vector<ObservationSlice> slices_;
  std::string path_;
  bool noise_ = true;
  int frame_dim_ = 0;
  int history_ = 1;
  Eigen::MatrixXd frames_;  // (frame_dim * history x num_envs), oldest frame first
};

}  // namespace hmloco
