#include "perception/sensor_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "envs/random.h"
#include "envs/scene.h"
#include "envs/sensors/depth_camera.h"
#include "envs/sensors/lidar.h"
#include "envs/sensors/ray_caster.h"
#include "envs/sensors/terrain_grid.h"
#include "envs/terrain/terrain_map.h"
#include "perception/lidar_projection.h"
#include "perception/sensor_noise.h"

namespace hmloco {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

SensorBenchmarkResult RunSensorBenchmark(const SensorBenchmarkOptions& options) {
  if (options.frames < 1) throw ConfigError("bench.frames", "must be >= 1");
  if (options.levels < 1) throw ConfigError("bench.levels", "must be >= 1");
  const TerrainMap terrain(options.terrain);
  const MjModelPtr m = BuildSceneModel(options.robot, SimConfig{}, terrain);
  MjDataPtr d(mj_makeData(m.get()));
  const std::string& terrain_name = options.sensors.depth.rays.terrain_geom;
  const int terrain_geom = mj_name2id(m.get(), mjOBJ_GEOM, terrain_name.c_str());
  if (terrain_geom < 0) {
    throw ConfigError("sensors.depth.rays.terrain_geom", "no geom named '" + terrain_name + "'");
  }
  auto grid = std::make_shared<const TerrainGrid>(m.get(), terrain_geom);
  DepthCamera camera(m.get(), grid, options.sensors.depth);
  Lidar lidar(m.get(), grid, options.sensors.lidar);
  RangeImageProjector projector(options.sensors.range_image);
  RangeImageProjector located_projector(options.sensors.range_image);
  const double located_range = LidarLocatedRange(options.sensors);
  DepthNoiseModel depth_noise(options.sensors.depth_noise, camera.height(), camera.width(),
                              options.sensors.depth.max_range);
  LidarNoiseModel lidar_noise(options.sensors.lidar_noise);
  Rng rng(options.seed);
  if (options.baseline_stride < 1) throw ConfigError("bench.baseline_stride", "must be >= 1");
  // Baseline casters with the sensors' own geom sets (BeginFrame needs a caster of our own).
  RayCaster depth_base_caster(m.get(), grid, options.sensors.depth.rays, camera.mount().body_id(),
                              camera.mount().origin_in_body(), "sensors.depth");
  RayCaster lidar_base_caster(m.get(), grid, options.sensors.lidar.rays, lidar.mount().body_id(),
                              lidar.mount().origin_in_body(), "sensors.lidar");
  // Agreement of the grid walk with mj_ray, on rays mj_ray ends on the terrain away from the
  // heightfield's outline (mj_ray also hits its vertical sides; the grid walk does not model them).
  const auto terrain_diff = [&](const mjtNum pos[3], const mjtNum w[3], double t_mj, int geom,
                                double max_dist) {
    if (geom != terrain_geom || terrain.is_plane()) return 0.0;
    const double x = pos[0] + t_mj * w[0], y = pos[1] + t_mj * w[1];
    if (std::abs(x) > terrain.half_x() - 1e-6 || std::abs(y) > terrain.half_y() - 1e-6) return 0.0;
    const double t = grid->Intersect(pos, w, max_dist);
    return t < 0 ? 1e9 : std::abs(t - t_mj);
  };
  Eigen::VectorXd depth_rays(camera.width() * camera.height());   // (pixels) strided mj_ray hits
  Eigen::VectorXi depth_geoms(camera.width() * camera.height());  // (pixels) their geoms
  Eigen::VectorXd lidar_rays(lidar.points_per_frame());           // (rays) strided mj_ray hits
  Eigen::VectorXi lidar_geoms(lidar.points_per_frame());          // (rays) their geoms
  Eigen::Matrix3Xd lidar_dirs(3, lidar.points_per_frame());       // (3 x rays) sensor frame

  SensorBenchmarkResult result;
  result.terrain_rows = terrain.is_plane() ? 0 : terrain.nrow();
  result.terrain_cols = terrain.is_plane() ? 0 : terrain.ncol();
  Eigen::MatrixXf depth, marched, noisy;
  double march_ms = 0;
  Eigen::Matrix3Xf points, cloud, located_points;
  double located_ms = 0;
  double depth_ms = 0, lidar_ms = 0, proj_ms = 0, dn_ms = 0, ln_ms = 0, depth_base_ms = 0,
         lidar_base_ms = 0, points_sum = 0;
  int fast_frames = 0, base_frames = 0;
  const int levels = terrain.is_plane() ? 1 : std::min(options.levels, terrain.num_levels());
  const int types = terrain.is_plane() ? 1 : terrain.num_types();
  int64_t frame_index = 0;
  for (int li = 0; li < levels; ++li) {
    const int level =
        levels == 1 ? terrain.num_levels() - 1 : li * (terrain.num_levels() - 1) / (levels - 1);
    for (int type = 0; type < types; ++type) {
      // At the platform's edge looking along +x into the tile's features.
      mj_resetData(m.get(), d.get());
      const Eigen::Vector2d c = terrain.TileCenter(level, type);
      const double x = c.x() + 0.5 * options.terrain.platform - 0.3, y = c.y();
      d->qpos[0] = x;
      d->qpos[1] = y;
      d->qpos[2] = terrain.Height(x, y) + options.robot.spawn_height;
      mj_forward(m.get(), d.get());
      ++result.placements;
      for (int f = 0; f < options.frames; ++f, ++frame_index) {
        const auto m0 = Clock::now();
        camera.RenderRayMarch(d.get(), &marched);
        auto t0 = Clock::now();
        march_ms += Ms(m0, t0);
        camera.Render(d.get(), &depth);
        auto t1 = Clock::now();
        const Eigen::ArrayXXf diff = (depth - marched).cwiseAbs().array();
        result.max_depth_raster_diff =
            std::max(result.max_depth_raster_diff, static_cast<double>(diff.maxCoeff()));
        result.depth_raster_pixels_off += (diff > 1e-4f).count();
        result.depth_pixels += diff.size();
        const int count = lidar.Scan(d.get(), frame_index, &points);
        auto t2 = Clock::now();
        const int located_count = lidar.Scan(d.get(), frame_index, &located_points, located_range);
        located_ms += Ms(t2, Clock::now());
        noisy = depth;
        cloud = points;
        auto t3 = Clock::now();
        depth_noise.Apply(rng, &noisy);
        Rng located_rng = rng;  // the same noise for the located frame
        auto t4 = Clock::now();
        const int kept = lidar_noise.Apply(rng, &cloud, count);
        auto t5 = Clock::now();
        projector.Project(cloud, kept, lidar.projection_from_sensor());
        auto t6 = Clock::now();
        const int located_kept = lidar_noise.Apply(located_rng, &located_points, located_count);
        located_projector.Project(located_points, located_kept, lidar.projection_from_sensor());
        result.lidar_located_pixels_off +=
            (projector.range().array() != located_projector.range().array() ||
             projector.mask().array() != located_projector.mask().array())
                .count();
        depth_ms += Ms(t0, t1);
        lidar_ms += Ms(t1, t2);
        dn_ms += Ms(t3, t4);
        ln_ms += Ms(t4, t5);
        proj_ms += Ms(t5, t6);
        points_sum += count;
        ++fast_frames;
      }
      if (options.baseline) {
        // Casters with the sensors' own geom sets, casting a strided subset of each sensor's
        // rays both ways: timing for mj_ray, agreement for the grid walk.
        const int stride = options.baseline_stride;
        mjtNum pos[3], mat[9];
        camera.mount().Pose(d.get(), pos, mat);
        const mjtNum all[3] = {0, 0, 1};  // no culling by view cone
        depth_base_caster.BeginFrame(d.get(), pos, all, 0.0, M_PI);
        int casts = 0;
        auto t0 = Clock::now();
        for (int k = 0; k < camera.width() * camera.height(); k += stride, ++casts) {
          const Eigen::Vector3d c = camera.PixelDirection(k % camera.height(), k / camera.height());
          const mjtNum w[3] = {mat[0] * c[0] + mat[1] * c[1] + mat[2] * c[2],
                               mat[3] * c[0] + mat[4] * c[1] + mat[5] * c[2],
                               mat[6] * c[0] + mat[7] * c[1] + mat[8] * c[2]};
          depth_rays(casts) = depth_base_caster.CastMjRay(w, 1e9, &depth_geoms(casts));
        }
        auto t1 = Clock::now();
        depth_base_ms += Ms(t0, t1) * camera.width() * camera.height() / casts;
        casts = 0;
        for (int k = 0; k < camera.width() * camera.height(); k += stride, ++casts) {
          const Eigen::Vector3d c = camera.PixelDirection(k % camera.height(), k / camera.height());
          const mjtNum w[3] = {mat[0] * c[0] + mat[1] * c[1] + mat[2] * c[2],
                               mat[3] * c[0] + mat[4] * c[1] + mat[5] * c[2],
                               mat[6] * c[0] + mat[7] * c[1] + mat[8] * c[2]};
          result.max_depth_diff =
              std::max(result.max_depth_diff,
                       terrain_diff(pos, w, depth_rays(casts), depth_geoms(casts), 1e9));
        }
        lidar.mount().Pose(d.get(), pos, mat);
        lidar.PatternDirections(frame_index, &lidar_dirs);
        lidar_base_caster.BeginFrame(d.get(), pos, all, 0.0, M_PI);
        const double max_range = options.sensors.lidar.max_range;
        casts = 0;
        t0 = Clock::now();
        for (int k = 0; k < lidar_dirs.cols(); k += stride, ++casts) {
          const double* c = lidar_dirs.col(k).data();
          const mjtNum w[3] = {mat[0] * c[0] + mat[1] * c[1] + mat[2] * c[2],
                               mat[3] * c[0] + mat[4] * c[1] + mat[5] * c[2],
                               mat[6] * c[0] + mat[7] * c[1] + mat[8] * c[2]};
          lidar_rays(casts) = lidar_base_caster.CastMjRay(w, max_range, &lidar_geoms(casts));
        }
        t1 = Clock::now();
        lidar_base_ms += Ms(t0, t1) * lidar_dirs.cols() / casts;
        casts = 0;
        for (int k = 0; k < lidar_dirs.cols(); k += stride, ++casts) {
          const double* c = lidar_dirs.col(k).data();
          const mjtNum w[3] = {mat[0] * c[0] + mat[1] * c[1] + mat[2] * c[2],
                               mat[3] * c[0] + mat[4] * c[1] + mat[5] * c[2],
                               mat[6] * c[0] + mat[7] * c[1] + mat[8] * c[2]};
          result.max_lidar_diff =
              std::max(result.max_lidar_diff,
                       terrain_diff(pos, w, lidar_rays(casts), lidar_geoms(casts), max_range));
        }
        ++base_frames;
      }
    }
  }
  result.depth_ms = depth_ms / fast_frames;
  result.depth_ms_ray_march = march_ms / fast_frames;
  result.lidar_ms = lidar_ms / fast_frames;
  result.lidar_ms_located = located_ms / fast_frames;
  result.projection_ms = proj_ms / fast_frames;
  result.depth_noise_ms = dn_ms / fast_frames;
  result.lidar_noise_ms = ln_ms / fast_frames;
  result.lidar_points = points_sum / fast_frames;
  if (base_frames > 0) {
    result.depth_ms_mj_ray = depth_base_ms / base_frames;
    result.lidar_ms_mj_ray = lidar_base_ms / base_frames;
  }
  return result;
}

}  // namespace hmloco
