#include "perception/dataset/sensors_json.h"

#include <nlohmann/json.hpp>

namespace hmloco {
namespace {

nlohmann::json Mount(const SensorMountConfig& c) {
  return {{"kind", c.kind}, {"name", c.name}, {"pos_offset", c.pos_offset},
          {"rpy_offset", c.rpy_offset}};
}

nlohmann::json Rays(const SensorRayConfig& c) {
  return {{"robot_geom_groups", c.robot_geom_groups},
          {"terrain_geom", c.terrain_geom},
          {"housing_clearance", c.housing_clearance}};
}

}  // namespace

std::string SensorsConfigToJson(const SensorsConfig& s) {
  const DepthCameraConfig& d = s.depth;
  const LidarConfig& l = s.lidar;
  const RangeImageConfig& r = s.range_image;
  const DepthNoiseConfig& dn = s.depth_noise;
  const LidarNoiseConfig& ln = s.lidar_noise;
  nlohmann::json j = {
      {"depth",
       {{"mount", Mount(d.mount)}, {"rays", Rays(d.rays)}, {"width", d.width},
        {"height", d.height}, {"hfov_deg", d.hfov_deg}, {"vfov_deg", d.vfov_deg},
        {"min_range", d.min_range}, {"max_range", d.max_range}}},
      {"lidar",
       {{"mount", Mount(l.mount)}, {"rays", Rays(l.rays)},
        {"points_per_frame", l.points_per_frame}, {"frame_rate", l.frame_rate},
        {"elevation_min_deg", l.elevation_min_deg}, {"elevation_max_deg", l.elevation_max_deg},
        {"blind_zone", l.blind_zone}, {"max_range", l.max_range}, {"seed", l.seed}}},
      {"range_image",
       {{"width", r.width}, {"height", r.height}, {"elevation_min_deg", r.elevation_min_deg},
        {"elevation_max_deg", r.elevation_max_deg}, {"min_range", r.min_range},
        {"max_range", r.max_range}, {"row_gap_fill", r.row_gap_fill},
        {"max_row_gap", r.max_row_gap}, {"nearest_fill", r.nearest_fill},
        {"max_nearest_distance", r.max_nearest_distance},
        {"median_keeps_measured", r.median_keeps_measured}, {"empty_value", r.empty_value}}},
      {"depth_noise",
       {{"gaussian_std", dn.gaussian_std}, {"stereo", dn.stereo},
        {"stereo_baseline", dn.stereo_baseline}, {"stereo_subpixel", dn.stereo_subpixel},
        {"native_width", dn.native_width}, {"native_hfov_deg", dn.native_hfov_deg},
        {"occlusion_max_share", dn.occlusion_max_share},
        {"occlusion_max_blobs", dn.occlusion_max_blobs}, {"edge_threshold", dn.edge_threshold},
        {"edge_dropout_prob", dn.edge_dropout_prob}, {"closed_loop", dn.closed_loop}}},
      {"lidar_noise",
       {{"range_std", ln.range_std}, {"dropout_prob", ln.dropout_prob},
        {"blind_zone", ln.blind_zone}}},
  };
  return j.dump(2);
}

}  // namespace hmloco
