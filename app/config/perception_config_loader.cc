#include "app/config/perception_config_loader.h"

#include <string>

namespace hmloco::app {
namespace {

void ReadVector(ConfigReader& r, const std::string& key, std::vector<double>* out) {
  if (!r.Has(key)) return;
  YAML::Node node = r.Raw(key);
  if (!node.IsSequence() || node.size() != out->size()) {
    r.Fail(key, "expected a list of " + std::to_string(out->size()) + " numbers");
  }
  try {
    for (size_t i = 0; i < out->size(); ++i) (*out)[i] = node[i].as<double>();
  } catch (const YAML::Exception&) {
    r.Fail(key, "expected a list of " + std::to_string(out->size()) + " numbers");
  }
}

void ReadMount(ConfigReader r, SensorMountConfig* c) {
  r.GetChoice("kind", &c->kind, {"site", "camera"});
  r.Get("name", &c->name);
  ReadVector(r, "pos_offset", &c->pos_offset);
  ReadVector(r, "rpy_offset", &c->rpy_offset);
  r.Finish();
}

void ReadRays(ConfigReader r, SensorRayConfig* c) {
  r.Get("robot_geom_groups", &c->robot_geom_groups);
  r.Get("terrain_geom", &c->terrain_geom);
  r.Get("housing_clearance", &c->housing_clearance, 0.0, 10.0);
  r.Finish();
}

void ReadDepth(ConfigReader r, DepthCameraConfig* c) {
  ReadMount(r.Child("mount"), &c->mount);
  ReadRays(r.Child("rays"), &c->rays);
  r.Get("width", &c->width, 1, 4096);
  r.Get("height", &c->height, 1, 4096);
  r.Get("hfov_deg", &c->hfov_deg, 1.0, 179.0);
  r.Get("vfov_deg", &c->vfov_deg, 1.0, 179.0);
  r.Get("min_range", &c->min_range, 0.0, 1e3);
  r.Get("max_range", &c->max_range, 0.0, 1e3);
  r.Finish();
}

void ReadLidar(ConfigReader r, LidarConfig* c) {
  ReadMount(r.Child("mount"), &c->mount);
  ReadRays(r.Child("rays"), &c->rays);
  r.Get("points_per_frame", &c->points_per_frame, 1, 10000000);
  r.Get("frame_rate", &c->frame_rate, 1e-3, 1e3);
  r.Get("elevation_min_deg", &c->elevation_min_deg, -90.0, 90.0);
  r.Get("elevation_max_deg", &c->elevation_max_deg, -90.0, 90.0);
  r.Get("blind_zone", &c->blind_zone, 0.0, 1e3);
  r.Get("max_range", &c->max_range, 0.0, 1e4);
  r.Get("seed", &c->seed);
  r.Finish();
}

void ReadRangeImage(ConfigReader r, RangeImageConfig* c) {
  r.Get("width", &c->width, 1, 100000);
  r.Get("height", &c->height, 1, 100000);
  r.Get("elevation_min_deg", &c->elevation_min_deg, -90.0, 90.0);
  r.Get("elevation_max_deg", &c->elevation_max_deg, -90.0, 90.0);
  r.Get("min_range", &c->min_range, 0.0, 1e4);
  r.Get("max_range", &c->max_range, 0.0, 1e4);
  r.Get("row_gap_fill", &c->row_gap_fill);
  r.Get("max_row_gap", &c->max_row_gap, 0, 100000);
  r.Get("nearest_fill", &c->nearest_fill);
  r.Get("max_nearest_distance", &c->max_nearest_distance, 0, 100000);
  r.Get("median_keeps_measured", &c->median_keeps_measured);
  r.Get("empty_value", &c->empty_value);
  r.Finish();
}

void ReadDepthNoise(ConfigReader r, DepthNoiseConfig* c) {
  r.Get("gaussian_std", &c->gaussian_std, 0.0, 10.0);
  r.Get("stereo", &c->stereo);
  r.Get("stereo_baseline", &c->stereo_baseline, 1e-6, 10.0);
  r.Get("stereo_subpixel", &c->stereo_subpixel, 0.0, 100.0);
  r.Get("native_width", &c->native_width, 1, 100000);
  r.Get("native_hfov_deg", &c->native_hfov_deg, 1.0, 179.0);
  r.Get("occlusion_max_share", &c->occlusion_max_share, 0.0, 1.0);
  r.Get("occlusion_max_blobs", &c->occlusion_max_blobs, 0, 10000);
  r.Get("edge_threshold", &c->edge_threshold, 0.0, 100.0);
  r.Get("edge_dropout_prob", &c->edge_dropout_prob, 0.0, 1.0);
  r.Finish();
}

void ReadLidarNoise(ConfigReader r, LidarNoiseConfig* c) {
  r.Get("range_std", &c->range_std, 0.0, 10.0);
  r.Get("dropout_prob", &c->dropout_prob, 0.0, 1.0);
  r.Get("blind_zone", &c->blind_zone, 0.0, 100.0);
  r.Finish();
}

void ReadWalk(ConfigReader r, ScriptedWalkConfig* c) {
  r.Get("height", &c->height, 0.0, 10.0);
  r.Get("height_jitter", &c->height_jitter, 0.0, 10.0);
  r.Get("pitch_jitter", &c->pitch_jitter, 0.0, 1.0);
  r.Get("vx_min", &c->vx_min, -10.0, 10.0);
  r.Get("vx_max", &c->vx_max, -10.0, 10.0);
  r.Get("vy_max", &c->vy_max, 0.0, 10.0);
  r.Get("wz_max", &c->wz_max, 0.0, 10.0);
  r.Get("resample_min_s", &c->resample_min_s, 1e-3, 1e4);
  r.Get("resample_max_s", &c->resample_max_s, 1e-3, 1e4);
  r.Get("command_tau", &c->command_tau, 0.0, 100.0);
  r.Get("gait_frequency", &c->gait_frequency, 0.0, 10.0);
  r.Get("bob_amplitude", &c->bob_amplitude, 0.0, 1.0);
  r.Get("roll_amplitude", &c->roll_amplitude, 0.0, 1.0);
  r.Get("pitch_amplitude", &c->pitch_amplitude, 0.0, 1.0);
  r.Get("lean_per_speed", &c->lean_per_speed, -1.0, 1.0);
  r.Get("hip_amplitude", &c->hip_amplitude, 0.0, 2.0);
  r.Get("knee_amplitude", &c->knee_amplitude, 0.0, 3.0);
  r.Get("arm_amplitude", &c->arm_amplitude, 0.0, 2.0);
  r.Get("ground_radius", &c->ground_radius, 0.0, 5.0);
  r.Get("ground_tau", &c->ground_tau, 0.0, 10.0);
  r.Get("tile_margin", &c->tile_margin, 0.0, 100.0);
  r.Finish();
}

}  // namespace

void ReadSensorsConfig(ConfigReader s, SensorsConfig* config) {
  ReadDepth(s.Child("depth"), &config->depth);
  ReadLidar(s.Child("lidar"), &config->lidar);
  ReadRangeImage(s.Child("range_image"), &config->range_image);
  ReadDepthNoise(s.Child("depth_noise"), &config->depth_noise);
  ReadLidarNoise(s.Child("lidar_noise"), &config->lidar_noise);
  s.Finish();
  Validated(s, [&] {
    ValidateDepthCameraConfig(config->depth);
    ValidateLidarConfig(config->lidar);
    ValidateRangeImageConfig(config->range_image);
    ValidateDepthNoiseConfig(config->depth_noise);
    ValidateLidarNoiseConfig(config->lidar_noise);
  });
}

void ReadDatasetConfig(ConfigReader r, DatasetConfig* config) {
  r.Get("samples", &config->samples, 1);
  r.Get("sequence_length", &config->sequence_length, 1, 100000);
  r.Get("frame_rate", &config->frame_rate, 1e-3, 1e3);
  r.Get("train_share", &config->train_share, 0.0, 1.0);
  r.Get("val_share", &config->val_share, 0.0, 1.0);
  r.Get("split_seed", &config->split_seed);
  r.Get("seed", &config->seed);
  r.Get("compression", &config->compression, 0, 9);
  r.Get("chunk_frames", &config->chunk_frames, 1, 100000);
  r.Get("preview_frames", &config->preview_frames, 0, 1000);
  ReadWalk(r.Child("walk"), &config->walk);
  r.Finish();
  Validated(r, [&] { ValidateDatasetConfig(*config); });
}

}  // namespace hmloco::app
