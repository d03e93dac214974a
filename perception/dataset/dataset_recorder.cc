#include "perception/dataset/dataset_recorder.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "envs/heightmap/heightmap_grid.h"
#include "envs/sensors/terrain_grid.h"
#include "perception/dataset/frame_capture.h"
#include "perception/dataset/sensors_json.h"

namespace hmloco {

DatasetMetadata MakeDatasetMetadata(const SensorsConfig& sensors, const EnvConfig& env,
                                    const DatasetConfig& config, const TerrainMap& terrain) {
  const HeightmapGrid grid = HeightmapGrid::FromConfig(env.heightmap);
  DatasetMetadata m;
  m.layout = MakeDatasetLayout(sensors, env.heightmap);
  m.sequence_length = config.sequence_length;
  m.frame_rate = config.frame_rate;
  m.grid_resolution = grid.resolution;
  m.grid_length = grid.length;
  m.grid_width = grid.width;
  m.grid_offset_x = grid.offset_x;
  m.grid_base_offset = env.heightmap.base_offset;
  m.grid_clip = env.heightmap.clip;
  m.sensors_config = SensorsConfigToJson(sensors);
  for (int c = 0; c < terrain.num_types(); ++c) {
    m.terrain_types.push_back(TerrainTypeName(terrain.type_of_column(c)));
  }
  m.terrain_levels = terrain.num_levels();
  return m;
}

RecordResult RecordDataset(MotionDriver& driver, const SensorsConfig& sensors,
                           const HeightmapConfig& heightmap, const DatasetConfig& config,
                           int threads, DatasetWriter* writer,
                           const std::function<void(const RecordProgress&)>& progress,
                           const std::atomic<bool>* stop) {
  using Clock = std::chrono::steady_clock;
  ValidateDatasetConfig(config);
  const auto start = Clock::now();
  const mjModel* m = driver.model();
  const std::string& terrain_name = sensors.depth.rays.terrain_geom;
  const int terrain_geom = mj_name2id(m, mjOBJ_GEOM, terrain_name.c_str());
  if (terrain_geom < 0) {
    throw ConfigError("sensors.depth.rays.terrain_geom", "no geom named '" + terrain_name + "'");
  }
  auto grid = std::make_shared<const TerrainGrid>(m, terrain_geom);
  const int n = driver.num_envs();
  std::vector<std::unique_ptr<FrameCapture>> captures;  // (num_envs)
  std::vector<EpisodeBuffer> buffers(n);                // (num_envs)
  for (int e = 0; e < n; ++e) {
    captures.push_back(std::make_unique<FrameCapture>(m, grid, sensors, driver.terrain(), heightmap,
                                                      static_cast<uint64_t>(config.seed) + e));
    buffers[e].Allocate(captures[e]->layout(), config.sequence_length);
  }
  RecordProgress p;
  p.target_episodes = (config.samples + config.sequence_length - 1) / config.sequence_length;
  p.target_frames = static_cast<int64_t>(p.target_episodes) * config.sequence_length;
  const int num_threads = threads > 0 ? threads : omp_get_max_threads();
  // A driver whose episodes all end before sequence_length frames (a policy that falls at once)
  // would otherwise be retried forever.
  std::vector<int> broken_in_a_row(n, 0);  // (num_envs) sequences cut short since the last whole
  bool stopped = false;
  while (p.episodes < p.target_episodes) {
    if (stop != nullptr && stop->load()) {
      stopped = true;
      break;
    }
    // Near the end only as many envs as episodes are still needed keep recording.
    const int active = std::min(n, p.target_episodes - p.episodes);
#pragma omp parallel for schedule(dynamic, 1) num_threads(num_threads)
    for (int e = 0; e < active; ++e) {
      captures[e]->Capture(driver.data(e), driver.Base(e), &buffers[e]);
    }
    for (int e = 0; e < active; ++e) {
      if (!buffers[e].full()) continue;
      writer->AppendEpisode(buffers[e]);
      buffers[e].Clear();
      broken_in_a_row[e] = 0;
      driver.NextSequence(e);
      ++p.episodes;
      p.frames += config.sequence_length;
    }
    if (progress) {
      p.captured = p.frames;
      const int still = std::min(n, p.target_episodes - p.episodes);
      for (int e = 0; e < still; ++e) p.captured += buffers[e].frames;
      p.captured = std::min(p.captured, p.target_frames);
      p.seconds = std::chrono::duration<double>(Clock::now() - start).count();
      progress(p);
    }
    if (p.episodes >= p.target_episodes) break;
    driver.Advance();
    for (int e = 0; e < n; ++e) {
      if (!driver.Broken(e)) continue;
      buffers[e].Clear();
      if (++broken_in_a_row[e] >= kMaxBrokenSequencesInARow) {
        throw std::runtime_error(
            "dataset: env " + std::to_string(e) + " had " +
            std::to_string(kMaxBrokenSequencesInARow) + " sequences in a row end before " +
            std::to_string(config.sequence_length) + " frames (its episode ended: the policy " +
            "falls sooner than a sequence lasts); lower dataset.sequence_length or record with a "
            "policy that walks on this terrain");
      }
    }
  }
  RecordResult r;
  r.episodes = p.episodes;
  r.frames = p.frames;
  r.interrupted = stopped;
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

}  // namespace hmloco
