#include "envs/sensors/sensor_config.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <sstream>

namespace hmloco {
namespace {

std::string Str(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

void RequirePositive(double value, const std::string& path) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw ConfigError(path, "must be positive and finite, got " + Str(value));
  }
}

void RequireNonNegative(double value, const std::string& path) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw ConfigError(path, "must be >= 0 and finite, got " + Str(value));
  }
}

void RequireProbability(double value, const std::string& path) {
  if (!(value >= 0.0 && value <= 1.0)) {
    throw ConfigError(path, "must be a probability in [0, 1], got " + Str(value));
  }
}

void RequireVector3(const std::vector<double>& v, const std::string& path) {
  if (v.size() != 3) {
    throw ConfigError(path, "needs 3 values, got " + std::to_string(v.size()));
  }
  for (double x : v) {
    if (!std::isfinite(x)) throw ConfigError(path, "values must be finite");
  }
}

}  // namespace

void ValidateMountConfig(const SensorMountConfig& config, const std::string& prefix) {
  if (config.kind != "site" && config.kind != "camera") {
    throw ConfigError(prefix + ".mount.kind", "must be site or camera, got '" + config.kind + "'");
  }
  if (config.name.empty()) throw ConfigError(prefix + ".mount.name", "must not be empty");
  RequireVector3(config.pos_offset, prefix + ".mount.pos_offset");
  RequireVector3(config.rpy_offset, prefix + ".mount.rpy_offset");
}

void ValidateRayConfig(const SensorRayConfig& config, const std::string& prefix) {
  for (int group : config.robot_geom_groups) {
    if (group < 0 || group >= mjNGROUP) {
      throw ConfigError(
          prefix + ".rays.robot_geom_groups",
          "groups are 0.." + std::to_string(mjNGROUP - 1) + ", got " + std::to_string(group));
    }
  }
  if (!(config.housing_clearance >= 0.0) || !std::isfinite(config.housing_clearance)) {
    throw ConfigError(prefix + ".rays.housing_clearance",
                      "must be >= 0, got " + Str(config.housing_clearance));
  }
  if (config.terrain_geom.empty()) {
    throw ConfigError(prefix + ".rays.terrain_geom", "must not be empty");
  }
}

void ValidateDepthCameraConfig(const DepthCameraConfig& config, const std::string& prefix) {
  ValidateMountConfig(config.mount, prefix);
  ValidateRayConfig(config.rays, prefix);
  if (config.width < 1) throw ConfigError(prefix + ".width", "must be >= 1");
  if (config.height < 1) throw ConfigError(prefix + ".height", "must be >= 1");
  // The same bounds as the YAML reader's (app/config/perception_config_loader.cc).
  if (!(config.hfov_deg >= 1.0 && config.hfov_deg <= 179.0)) {
    throw ConfigError(prefix + ".hfov_deg", "must be in [1, 179], got " + Str(config.hfov_deg));
  }
  if (!(config.vfov_deg >= 1.0 && config.vfov_deg <= 179.0)) {
    throw ConfigError(prefix + ".vfov_deg", "must be in [1, 179], got " + Str(config.vfov_deg));
  }
  RequireNonNegative(config.min_range, prefix + ".min_range");
  RequirePositive(config.max_range, prefix + ".max_range");
  if (config.max_range <= config.min_range) {
    throw ConfigError(prefix + ".max_range", "must exceed min_range (" + Str(config.min_range) +
                                                 "), got " + Str(config.max_range));
  }
}

void ValidateLidarConfig(const LidarConfig& config, const std::string& prefix) {
  ValidateMountConfig(config.mount, prefix);
  ValidateRayConfig(config.rays, prefix);
  if (config.points_per_frame < 1) {
    throw ConfigError(prefix + ".points_per_frame",
                      "must be >= 1, got " + std::to_string(config.points_per_frame));
  }
  RequirePositive(config.frame_rate, prefix + ".frame_rate");
  if (!(config.elevation_min_deg >= -90.0 && config.elevation_min_deg < config.elevation_max_deg &&
        config.elevation_max_deg <= 90.0)) {
    throw ConfigError(prefix + ".elevation_max_deg",
                      "need -90 <= elevation_min_deg < elevation_max_deg <= 90, got " +
                          Str(config.elevation_min_deg) + ".." + Str(config.elevation_max_deg));
  }
  RequireNonNegative(config.blind_zone, prefix + ".blind_zone");
  if (!(config.max_range > config.blind_zone) || !std::isfinite(config.max_range)) {
    throw ConfigError(prefix + ".max_range",
                      "must be finite and exceed blind_zone, got " + Str(config.max_range));
  }
}

void ValidateRangeImageConfig(const RangeImageConfig& config, const std::string& prefix) {
  if (config.width < 3) throw ConfigError(prefix + ".width", "must be >= 3");
  if (config.height < 1) throw ConfigError(prefix + ".height", "must be >= 1");
  if (!(config.elevation_min_deg >= -90.0 && config.elevation_min_deg < config.elevation_max_deg &&
        config.elevation_max_deg <= 90.0)) {
    throw ConfigError(prefix + ".elevation_max_deg",
                      "need -90 <= elevation_min_deg < elevation_max_deg <= 90, got " +
                          Str(config.elevation_min_deg) + ".." + Str(config.elevation_max_deg));
  }
  RequireNonNegative(config.min_range, prefix + ".min_range");
  if (!(config.max_range > config.min_range) || !std::isfinite(config.max_range)) {
    throw ConfigError(prefix + ".max_range",
                      "must be finite and exceed min_range, got " + Str(config.max_range));
  }
  if (config.max_row_gap < 0) throw ConfigError(prefix + ".max_row_gap", "must be >= 0");
  if (config.max_nearest_distance < 0) {
    throw ConfigError(prefix + ".max_nearest_distance", "must be >= 0");
  }
  if (!(config.empty_value >= 0.0) || !std::isfinite(config.empty_value)) {
    throw ConfigError(prefix + ".empty_value", "must be >= 0, got " + Str(config.empty_value));
  }
}

void ValidateDepthNoiseConfig(const DepthNoiseConfig& config, const std::string& prefix) {
  RequireNonNegative(config.gaussian_std, prefix + ".gaussian_std");
  RequirePositive(config.stereo_baseline, prefix + ".stereo_baseline");
  RequireNonNegative(config.stereo_subpixel, prefix + ".stereo_subpixel");
  if (config.native_width < 1) throw ConfigError(prefix + ".native_width", "must be >= 1");
  if (!(config.native_hfov_deg >= 1.0 && config.native_hfov_deg <= 179.0)) {
    throw ConfigError(prefix + ".native_hfov_deg", "must be in [1, 179]");
  }
  RequireProbability(config.occlusion_max_share, prefix + ".occlusion_max_share");
  if (config.occlusion_max_blobs < 1) {
    throw ConfigError(prefix + ".occlusion_max_blobs", "must be >= 1");
  }
  RequirePositive(config.edge_threshold, prefix + ".edge_threshold");
  RequireProbability(config.edge_dropout_prob, prefix + ".edge_dropout_prob");
}

void ValidateLidarNoiseConfig(const LidarNoiseConfig& config, const std::string& prefix) {
  RequireNonNegative(config.range_std, prefix + ".range_std");
  RequireProbability(config.dropout_prob, prefix + ".dropout_prob");
  RequireNonNegative(config.blind_zone, prefix + ".blind_zone");
}

}  // namespace hmloco
