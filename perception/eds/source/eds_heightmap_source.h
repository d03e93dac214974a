// `heightmap.source: eds`: the policy's heightmap predicted by the EDS (perception/eds) from the
// env's simulated sensors instead of read from the terrain.
//
// Timing: control runs at 1 / step_dt (50 Hz), frames at dataset.frame_rate (10 Hz, the rate the
// EDS was trained at): every steps_per_frame-th Compute (the first Compute after Allocate is a
// frame) captures every env's sensors (SensorFrameBatch: the dataset's frames, clean depth and
// noisy LiDAR as stored there; OpenMP over envs with HeightmapContext::threads) and runs one
// batched EdsInference::Step over all envs on the calling thread; the other Computes hold the last
// prediction. Reset(env), called from the env's worker thread, only sets env's flag: at the next
// frame env's GRU state and previous prediction are zeroed (the flags go to EdsInference::Step)
// and its state features restart from that frame's pose; until that frame env reads 0 everywhere
// (flat ground at the standing height: the EDS's own start value prev0). The sensors read the
// poses of mjData as the step left them, as the dataset's policy driver does.
//
// The GRU runs through whole env episodes (20 s by default), while the dataset's episodes are
// dataset.sequence_length frames (6.4 s): relative positions beyond that were not seen in
// training.
//
// Convention: the dataset's target (dataset_format.h) is SampleGroundTruthHeightmap's, terrain
// height - base z + base_offset, so the EDS predicts the ground-truth source's quantity and only
// the clip to +-heightmap.clip is added here. The model file does not record the dataset's
// base_offset: the env's heightmap.base_offset must equal the one the dataset was recorded with
// (both default to 0.78). While a prediction is held the base moves (up to 8 cm at 1 m/s over
// the 4 held steps): the held grid is resampled where the base is now (heightmap_warp.h:
// bilinear in x, y and yaw, the frame's edge values beyond its grid) and kept as terrain heights
// in the world z, out = clip(warp(pred) + z_frame - z_now), so the held map stays on the ground
// it described and its vertical reference is the current base height, as for the ground truth.
//
// heightmap.eds_env_share < 1 puts only the first round(share * num_envs) envs (at least one) on
// the EDS; the others read SampleGroundTruthHeightmap, so a closed-loop training keeps exact
// heights in view (and pays the sensors for the EDS envs only). Env e's frames do not depend on
// the share: an EDS env reads what it reads with share 1.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/heightmap/heightmap_source.h"
#include "envs/heightmap/heightmap_warp.h"
#include "envs/sensors/sensor_config.h"
#include "perception/eds/eds_inference.h"
#include "perception/eds/source/sensor_frame_batch.h"

namespace hmloco::eds {

// heightmap.eds_model value for an untrained model of the default architecture, sized to the
// env: meaningless heightmaps at a trained model's cost, for timing (hmloco bench env).
inline constexpr const char* kRandomEdsModel = "random";

// What the eds source needs beyond the env's HeightmapContext (sections outside `env:`).
struct EdsSourceSettings {
  // sensors.depth_noise.closed_loop: the depth frames carry the camera's noise (else the clean
  // depth that datasets store).
  SensorsConfig sensors;
  double frame_rate = 10.0;  // Hz: dataset.frame_rate, a whole number of control steps
};

class EdsHeightmapSource : public HeightmapSource {
 public:
  // Loads context.config->eds_model. Throws ConfigError("heightmap.eds_model", ...) for an empty
  // or missing file, a file that is not an EDS model, or a model whose grid, image sizes or state
  // size differ from the env's heightmap grid and the sensors; "dataset.frame_rate" for a rate
  // that is not a whole number of control steps; "sensors.*" for invalid sensors.
  EdsHeightmapSource(const HeightmapContext& context, const EdsSourceSettings& settings);
  // The same with an already built model (tests); `model_name` names it in errors.
  EdsHeightmapSource(const HeightmapContext& context, const EdsSourceSettings& settings,
                     std::unique_ptr<EdsModel> model, const std::string& model_name);

  void Allocate(const HeightmapContext& context) override;
  void Reset(int env) override { reset_[env] = 1; }
  void Compute(Eigen::Ref<Eigen::MatrixXd> out) override;

  int steps_per_frame() const { return steps_per_frame_; }
  // Envs [0, eds_envs()) read the EDS, the others the ground truth (heightmap.eds_env_share:
  // round(share * num_envs), at least one).
  int eds_envs() const { return eds_envs_; }
  // The inputs and outputs of the last frame (tests, render): frames(), the EDS's raw prediction
  // (num_points x E, metres) and each env's base z at that frame.
  const SensorFrameBatch& frames() const { return *frames_; }
  const EdsInference& inference() const { return *inference_; }
  const std::vector<double>& frame_base_z() const { return frame_z_; }
  long frames_run() const { return frames_run_; }

 private:
  void RunFrame();

  HeightmapContext context_;
  EdsSourceSettings settings_;
  std::string model_name_;
  std::unique_ptr<EdsInference> inference_;
  std::unique_ptr<SensorFrameBatch> frames_;
  int steps_per_frame_ = 1;
  int eds_envs_ = 0;  // envs [0, eds_envs_) on the EDS; frames() and inference() hold only these
  long computes_ = 0, frames_run_ = 0;
  std::vector<uint8_t> reset_;       // (num_envs) set by Reset, consumed by the next frame
  std::vector<uint8_t> step_reset_;  // (eds_envs_) the flags given to this frame's Step
  std::vector<double> frame_z_;      // (num_envs) base z (m) at the last frame
  std::vector<PlanarPose> frame_pose_;  // (num_envs) base x, y and yaw at the last frame
};

// Registers "eds" in the heightmap source registry with these settings (replacing an earlier
// registration); app/env_factory.cc calls it before every env it builds.
void RegisterEdsHeightmapSource(const EdsSourceSettings& settings);

}  // namespace hmloco::eds
