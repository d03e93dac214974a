#include "envs/heightmap/noisy_heightmap_source.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "envs/heightmap/ground_truth_heightmap_source.h"

namespace hmloco {
namespace {

// Stream index that keeps this source's draws apart from other users of seed + env.
constexpr uint64_t kNoisyStream = 0x6e6f697379ULL;

void RequireNonNegative(double v, const char* field) {
  if (!(v >= 0.0)) {
    std::ostringstream s;
    s << "must be >= 0, got " << v;
    throw ConfigError(std::string("heightmap.noise.") + field, s.str());
  }
}

void RequireProbability(double v, const char* field) {
  if (!(v >= 0.0 && v <= 1.0)) {
    std::ostringstream s;
    s << "must be in [0, 1], got " << v;
    throw ConfigError(std::string("heightmap.noise.") + field, s.str());
  }
}

}  // namespace

NoisyHeightmapSource::NoisyHeightmapSource(const HeightmapContext& context) : context_(context) {
  ValidateGroundTruthContext(context_);
  noise_ = context_.config->noise;
  RequireNonNegative(noise_.std, "std");
  RequireNonNegative(noise_.offset_std, "offset_std");
  RequireProbability(noise_.outlier_prob, "outlier_prob");
  RequireNonNegative(noise_.outlier_scale, "outlier_scale");
  RequireProbability(noise_.dropout_prob, "dropout_prob");
  RequireNonNegative(noise_.drift_std, "drift_std");
  RequireNonNegative(noise_.shift_std, "shift_std");
  RequireNonNegative(noise_.shift_jitter_std, "shift_jitter_std");
}

void NoisyHeightmapSource::Allocate(const HeightmapContext& context) {
  context_ = context;
  rng_.clear();
  offset_.assign(context_.num_envs, 0.0);
  shift_.assign(context_.num_envs, Eigen::Vector2d::Zero());
  for (int env = 0; env < context_.num_envs; ++env) {
    rng_.emplace_back(MixSeed(static_cast<uint64_t>(context_.seed) + env, kNoisyStream));
    Reset(env);  // every env starts with an offset, even before its first Reset
  }
}

void NoisyHeightmapSource::Reset(int env) {
  UniformRng& rng = rng_[env];
  offset_[env] = noise_.offset_std * rng.Normal();
  if (noise_.shift_std > 0.0) {
    shift_[env].x() = noise_.shift_std * rng.Normal();
    shift_[env].y() = noise_.shift_std * rng.Normal();
  }
}

void NoisyHeightmapSource::Compute(Eigen::Ref<Eigen::MatrixXd> out) {
  const std::vector<RobotState>& states = *context_.states;
  const HeightmapConfig& config = *context_.config;
  const int n = context_.grid->num_points();
  const Eigen::Index stride = out.outerStride();
  double* base = out.data();
#pragma omp parallel for schedule(static) num_threads(std::max(1, context_.threads))
  for (int env = 0; env < context_.num_envs; ++env) {
    double* v = base + env * stride;
    UniformRng& rng = rng_[env];
    Eigen::Vector2d shift = shift_[env];
    if (noise_.shift_jitter_std > 0.0) {
      shift.x() += noise_.shift_jitter_std * rng.Normal();
      shift.y() += noise_.shift_jitter_std * rng.Normal();
    }
    // Displacing the base in its own plane displaces every grid point; the base height stays.
    const double yaw = states[env].base_yaw, c = std::cos(yaw), s = std::sin(yaw);
    Eigen::Vector3d sample_at = states[env].base_pos_w;
    sample_at.x() += c * shift.x() - s * shift.y();
    sample_at.y() += s * shift.x() + c * shift.y();
    SampleGroundTruthHeightmap(*context_.terrain, *context_.grid, config, sample_at, yaw, v);
    if (noise_.drift_std > 0.0) offset_[env] += noise_.drift_std * rng.Normal();
    const double offset = offset_[env];
    for (int i = 0; i < n; ++i) {
      double x = v[i] + offset;
      if (noise_.std > 0.0) x += noise_.std * rng.Normal();
      if (noise_.outlier_prob > 0.0 && rng.Uniform() < noise_.outlier_prob) {
        x += rng.Uniform(-noise_.outlier_scale, noise_.outlier_scale);
      }
      if (noise_.dropout_prob > 0.0 && rng.Uniform() < noise_.dropout_prob) {
        x = config.missing_value;
      }
      v[i] = std::clamp(x, -config.clip, config.clip);
    }
  }
}

}  // namespace hmloco
