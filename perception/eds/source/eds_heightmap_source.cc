#include "perception/eds/source/eds_heightmap_source.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <utility>

#include "envs/heightmap/ground_truth_heightmap_source.h"
#include "envs/heightmap/heightmap_warp.h"
#include "envs/terrain/uniform_rng.h"
#include "perception/dataset/motion_driver.h"

namespace hmloco::eds {
namespace {

constexpr const char* kPath = "heightmap.eds_model";
// Stream index that keeps the sensors' seeds apart from other users of seed + env.
constexpr uint64_t kEdsSensorStream = 0x6564732d73656e73ULL;  // "eds-sens"

// heightmap.eds_model: random: the default architecture sized to the env's grid and sensors,
// with random weights. Its heightmaps mean nothing, but it costs what a trained model of that
// architecture costs (the cost does not depend on the weights), so anyone can time the closed
// loop (hmloco bench env --set heightmap.source=eds --set heightmap.eds_model=random).
std::unique_ptr<EdsModel> RandomModel(const HeightmapContext& context,
                                      const SensorsConfig& sensors) {
  EdsConfig c;
  c.grid.nx = context.grid->nx;
  c.grid.ny = context.grid->ny;
  c.depth.raw_height = sensors.depth.height;
  c.depth.raw_width = sensors.depth.width;
  c.lidar.raw_height = sensors.range_image.height;
  c.lidar.raw_width = sensors.range_image.width;
  c.Validate();
  return std::make_unique<EdsModel>(c, context.seed);
}

std::unique_ptr<EdsModel> LoadModel(const HeightmapContext& context,
                                    const SensorsConfig& sensors) {
  if (!context.config) throw ConfigError("heightmap.source", "the heightmap context lacks config");
  const std::string& file = context.config->eds_model;
  if (file.empty()) {
    throw ConfigError(kPath, "source 'eds' needs a model file (written by hmloco train-eds), or "
                             "'random' to time an untrained one");
  }
  if (file == kRandomEdsModel) return RandomModel(context, sensors);
  if (!std::filesystem::exists(file)) throw ConfigError(kPath, "'" + file + "' does not exist");
  try {
    return EdsModel::Load(file);
  } catch (const std::exception& e) {
    throw ConfigError(kPath, e.what());
  }
}

std::string ModelFile(const HeightmapContext& context) {
  return context.config ? context.config->eds_model : std::string();
}

std::string Size(int c, int h, int w) {
  return std::to_string(c) + " x " + std::to_string(h) + " x " + std::to_string(w);
}

// The model must read the frames these sensors produce and predict the env's grid.
void CheckModel(const EdsConfig& c, const HeightmapGrid& grid, const HeightmapConfig& heightmap,
                const SensorsConfig& sensors, const std::string& name) {
  if (c.grid.nx != grid.nx || c.grid.ny != grid.ny) {
    std::ostringstream s;
    s << name << " predicts a " << c.grid.nx << " x " << c.grid.ny
      << " grid (nx x ny), the env's heightmap grid is " << grid.nx << " x " << grid.ny
      << " (heightmap.length " << heightmap.length << ", width " << heightmap.width
      << ", resolution " << heightmap.resolution << ")";
    throw ConfigError(kPath, s.str());
  }
  if (c.use_depth && (c.depth.raw_channels != 1 || c.depth.raw_height != sensors.depth.height ||
                      c.depth.raw_width != sensors.depth.width)) {
    throw ConfigError(kPath, name + " reads depth images of " +
                                 Size(c.depth.raw_channels, c.depth.raw_height, c.depth.raw_width) +
                                 ", sensors.depth gives " +
                                 Size(1, sensors.depth.height, sensors.depth.width));
  }
  const RangeImageConfig& r = sensors.range_image;
  if (c.use_lidar && (c.lidar.raw_height != r.height || c.lidar.raw_width != r.width)) {
    throw ConfigError(kPath, name + " reads LiDAR range images of " +
                                 Size(c.lidar.raw_channels, c.lidar.raw_height, c.lidar.raw_width) +
                                 ", sensors.range_image gives " + Size(1, r.height, r.width) +
                                 " (+ mask)");
  }
  if (c.state_dim != kDatasetStateDim) {
    throw ConfigError(kPath, name + " reads a " + std::to_string(c.state_dim) +
                                 "-d state, the dataset's state has " +
                                 std::to_string(kDatasetStateDim));
  }
}

}  // namespace

EdsHeightmapSource::EdsHeightmapSource(const HeightmapContext& context,
                                       const EdsSourceSettings& settings)
    : EdsHeightmapSource(context, settings, LoadModel(context, settings.sensors),
                         ModelFile(context)) {}

EdsHeightmapSource::EdsHeightmapSource(const HeightmapContext& context,
                                       const EdsSourceSettings& settings,
                                       std::unique_ptr<EdsModel> model,
                                       const std::string& model_name)
    : context_(context), settings_(settings), model_name_(model_name) {
  ValidateGroundTruthContext(context_);
  if (!context_.model || !context_.data ||
      static_cast<int>(context_.data->size()) < context_.num_envs) {
    throw ConfigError("heightmap.source", "the heightmap context lacks the model or the mjData");
  }
  CheckModel(model->config(), *context_.grid, *context_.config, settings_.sensors,
             "model '" + model_name_ + "'");
  steps_per_frame_ = ControlStepsPerFrame(settings_.frame_rate, context_.step_dt);
  eds_envs_ = std::clamp(static_cast<int>(std::lround(context_.config->eds_env_share *
                                                      context_.num_envs)),
                         1, std::max(1, context_.num_envs));
  inference_ = std::make_unique<EdsInference>(std::move(model), eds_envs_);
  frames_ = std::make_unique<SensorFrameBatch>(
      context_.model, settings_.sensors, *context_.terrain, *context_.config, eds_envs_,
      MixSeed(context_.seed, kEdsSensorStream), inference_->config().lidar.raw_channels == 2,
      settings_.sensors.depth_noise.closed_loop);
}

void EdsHeightmapSource::Allocate(const HeightmapContext& context) {
  context_ = context;
  const int n = context_.num_envs;
  reset_.assign(n, 1);  // every env starts an episode at its first frame
  step_reset_.assign(eds_envs_, 0);  // the flags of the EDS envs only
  frame_z_.assign(n, 0.0);
  frame_pose_.assign(n, PlanarPose{});
  computes_ = frames_run_ = 0;
  // One step on the (zero) frame buffers sizes every layer's workspace, so no frame allocates.
  const EdsConfig& c = inference_->config();
  inference_->Step(c.use_depth ? &frames_->depth() : nullptr,
                   c.use_lidar ? &frames_->lidar() : nullptr, frames_->state());
  inference_->ResetAll();
}

void EdsHeightmapSource::RunFrame() {
  const std::vector<RobotState>& states = *context_.states;
  const std::vector<mjData*>& data = *context_.data;
  // Sensor cost varies with the terrain in view: dynamic scheduling. Each env draws from its own
  // streams, so the frames do not depend on the thread count.
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, context_.threads))
  for (int env = 0; env < eds_envs_; ++env) {
    if (reset_[env]) frames_->StartEpisode(env);
    const RobotState& s = states[env];
    frames_->Capture(env, data[env],
                     {s.base_pos_w, s.base_quat_w, s.base_lin_vel_b, s.base_ang_vel_b});
    frame_z_[env] = s.base_pos_w.z();
    frame_pose_[env] = {s.base_pos_w.head<2>(), s.base_yaw};
    step_reset_[env] = reset_[env];
    reset_[env] = 0;
  }
  const EdsConfig& c = inference_->config();
  inference_->Step(c.use_depth ? &frames_->depth() : nullptr,
                   c.use_lidar ? &frames_->lidar() : nullptr, frames_->state(), step_reset_);
  ++frames_run_;
}

void EdsHeightmapSource::Compute(Eigen::Ref<Eigen::MatrixXd> out) {
  if (computes_++ % steps_per_frame_ == 0) RunFrame();
  const std::vector<RobotState>& states = *context_.states;
  const Matrix& pred = inference_->heightmap();  // (num_points x E) metres
  const double clip = context_.config->clip;
  const int np = static_cast<int>(pred.rows());
  for (int env = 0; env < context_.num_envs; ++env) {
    double* o = out.col(env).data();
    if (env >= eds_envs_) {  // eds_env_share < 1: the exact heights
      SampleGroundTruthHeightmap(*context_.terrain, *context_.grid, *context_.config,
                                 states[env].base_pos_w, states[env].base_yaw, o);
      continue;
    }
    if (reset_[env]) {  // reset since the last frame: the EDS's start value
      std::fill(o, o + np, 0.0);
      continue;
    }
    // Held between frames: the frame's terrain, where the base is now (in the plane, then
    // referenced to the current base z).
    const RobotState& now = states[env];
    WarpHeightmap(*context_.grid, pred.col(env).data(), frame_pose_[env],
                  {now.base_pos_w.head<2>(), now.base_yaw}, o);
    const double dz = frame_z_[env] - now.base_pos_w.z();
    for (int i = 0; i < np; ++i) o[i] = std::clamp(o[i] + dz, -clip, clip);
  }
}

void RegisterEdsHeightmapSource(const EdsSourceSettings& settings) {
  RegisterHeightmapSource(
      "eds", [settings](const HeightmapContext& context) -> std::unique_ptr<HeightmapSource> {
        return std::make_unique<EdsHeightmapSource>(context, settings);
      });
}

}  // namespace hmloco::eds
