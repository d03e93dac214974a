// hmloco bench sensors: per-frame cost per env of the depth camera, the LiDAR, the range-image
// projection with filtering and the noise models (RunSensorBenchmark, which also times the plain
// mj_ray baseline in the same run on a strided subset of the rays), and the dataset's samples per
// second (a short scripted-walk recording into a temporary file, compression included).
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/run_directory.h"
#include "perception/dataset/dataset_recorder.h"
#include "perception/dataset/dataset_writer.h"
#include "perception/dataset/motion_driver.h"
#include "perception/sensor_benchmark.h"

namespace hmloco::app {
namespace {

struct BenchSensorsOptions {
  ConfigOptions config;
  int frames = 10;
  int levels = 3;
  int baseline_stride = 16;
  bool baseline = true;
  int dataset_samples = 256;
  bool json = false;
};

void RunBenchSensors(const BenchSensorsOptions& o) {
  AppConfig config = o.config.Load();
  SensorBenchmarkOptions options;
  options.terrain = config.env.terrain;
  options.robot = config.env.robot;
  options.sensors = config.sensors;
  options.frames = o.frames;
  options.levels = o.levels;
  options.baseline = o.baseline;
  options.baseline_stride = o.baseline_stride;
  options.seed = config.dataset.seed;
  const RunDirectory run = RunDirectory::Create("bench-sensors", config.doc);
  SensorBenchmarkResult s;
  RecordResult d;
  try {
    s = RunSensorBenchmark(options);
    // The dataset loop as `hmloco dataset` runs it (scripted walk), into a temporary file.
    DatasetConfig dataset = config.dataset;
    dataset.samples = o.dataset_samples;
    ScriptedDriver driver(config.env, dataset);
    const std::string tmp = (std::filesystem::temp_directory_path() /
                             ("hmloco-bench-sensors-" + std::to_string(getpid()) + ".h5"))
                                .string();
    {
      DatasetWriter writer(tmp,
                           MakeDatasetMetadata(config.sensors, config.env, dataset,
                                               driver.terrain()),
                           {dataset.compression, dataset.chunk_frames});
      d = RecordDataset(driver, config.sensors, config.env.heightmap, dataset, config.env.threads,
                        &writer);
      writer.Finish(dataset.train_share, dataset.val_share, dataset.split_seed);
    }
    std::filesystem::remove(tmp);
  } catch (const ConfigError& e) {
    RethrowWithFile(config.doc, e);
  }
  const double samples_per_s = d.frames / std::max(d.seconds, 1e-9);
  nlohmann::json result = {
      {"depth_ms", s.depth_ms},
      {"depth_ms_ray_march", s.depth_ms_ray_march},
      {"depth_raster_speedup", s.depth_ms > 0 ? s.depth_ms_ray_march / s.depth_ms : 0.0},
      {"max_depth_raster_diff_m", s.max_depth_raster_diff},
      {"depth_raster_pixels_off", s.depth_raster_pixels_off},
      {"depth_pixels", s.depth_pixels},
      {"lidar_ms", s.lidar_ms},
      {"lidar_ms_located", s.lidar_ms_located},
      {"lidar_located_speedup", s.lidar_ms_located > 0 ? s.lidar_ms / s.lidar_ms_located : 0.0},
      {"lidar_located_pixels_off", s.lidar_located_pixels_off},
      {"projection_ms", s.projection_ms},
      {"depth_noise_ms", s.depth_noise_ms},
      {"lidar_noise_ms", s.lidar_noise_ms},
      {"depth_ms_mj_ray", s.depth_ms_mj_ray},
      {"lidar_ms_mj_ray", s.lidar_ms_mj_ray},
      {"depth_speedup", s.depth_ms > 0 ? s.depth_ms_mj_ray / s.depth_ms : 0.0},
      {"lidar_speedup", s.lidar_ms > 0 ? s.lidar_ms_mj_ray / s.lidar_ms : 0.0},
      {"max_depth_diff_m", s.max_depth_diff},
      {"max_lidar_diff_m", s.max_lidar_diff},
      {"lidar_points", s.lidar_points},
      {"placements", s.placements},
      {"terrain_rows", s.terrain_rows},
      {"terrain_cols", s.terrain_cols},
      {"baseline_stride", o.baseline_stride},
      {"dataset_samples_per_s", samples_per_s},
      {"dataset_frames", d.frames},
      {"dataset_seconds", d.seconds},
      {"dataset_envs", config.env.num_envs},
      {"dataset_threads", config.env.threads},
  };
  std::ofstream(run.File("bench_sensors.json")) << result.dump(2) << "\n";
  if (o.json) {
    std::cout << result.dump(2) << std::endl;
  } else {
    spdlog::info("depth {:.3f} ms rasterized vs {:.3f} ms ray-marched ({:.1f}x; {} of {} pixels "
                 "differ by > 0.1 mm, max {:.2g} m)",
                 s.depth_ms, s.depth_ms_ray_march, s.depth_ms_ray_march / s.depth_ms,
                 s.depth_raster_pixels_off, s.depth_pixels, s.max_depth_raster_diff);
    spdlog::info("depth {:.3f} ms (mj_ray {:.2f} ms, {:.0f}x), LiDAR {:.3f} ms (mj_ray {:.2f} ms, "
                 "{:.0f}x), projection {:.3f} ms per frame per env",
                 s.depth_ms, s.depth_ms_mj_ray, s.depth_ms_mj_ray / s.depth_ms, s.lidar_ms,
                 s.lidar_ms_mj_ray, s.lidar_ms_mj_ray / s.lidar_ms, s.projection_ms);
    spdlog::info("LiDAR located to the range image's clip {:.3f} ms ({:.2f}x the full walk; {} "
                 "range-image pixels differ)",
                 s.lidar_ms_located, s.lidar_ms / s.lidar_ms_located, s.lidar_located_pixels_off);
    spdlog::info("dataset: {:.1f} samples/s ({} frames, {} envs)", samples_per_s, d.frames,
                 config.env.num_envs);
  }
}

}  // namespace

void AddBenchSensorsCommand(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("sensors", "sensor cost per frame (grid walk vs mj_ray) and "
                                              "dataset samples per second");
  auto o = std::make_shared<BenchSensorsOptions>();
  AddConfigOptions(cmd, &o->config, DefaultDatasetConfigPath());
  cmd->add_option("--frames", o->frames, "frames per placement")
      ->capture_default_str()
      ->check(InRange(1, 1e6));
  cmd->add_option("--levels", o->levels, "terrain levels placed on (x every type)")
      ->capture_default_str()
      ->check(InRange(1, 1000));
  cmd->add_option("--baseline-stride", o->baseline_stride,
                  "mj_ray baseline casts every N-th ray (scaled to the full frame)")
      ->capture_default_str()
      ->check(InRange(1, 1e6));
  cmd->add_option("--dataset-samples", o->dataset_samples, "frames of the dataset run")
      ->capture_default_str()
      ->check(InRange(1, 1e7));
  cmd->add_flag("--no-baseline{false}", o->baseline, "skip the mj_ray baseline");
  cmd->add_flag("--json", o->json, "print one JSON object");
  cmd->callback([o]() { RunBenchSensors(*o); });
}

}  // namespace hmloco::app
