// The recording loop of the perception dataset: captures every env's sensors and ground truth at
// the frame rate (OpenMP over envs, one FrameCapture each), assembles fixed-length episodes in
// per-env buffers and streams each finished episode to the writer. Stops after
// ceil(samples / sequence_length) episodes, or when *stop becomes true (partial episodes are
// dropped; the caller then finishes the file with the episodes written so far).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "envs/env_config.h"
#include "envs/sensors/sensor_config.h"
#include "perception/dataset/dataset_config.h"
#include "perception/dataset/dataset_writer.h"
#include "perception/dataset/motion_driver.h"

namespace hmloco {

struct RecordProgress {
  int episodes = 0, target_episodes = 0;  // written
  int64_t frames = 0, target_frames = 0;  // written
  int64_t captured = 0;                   // written + in the envs' unfinished episodes
  double seconds = 0.0;
};

struct RecordResult {
  int episodes = 0;
  int64_t frames = 0;
  bool interrupted = false;
  double seconds = 0.0;  // wall time of the loop
};

// The metadata of a file recorded with these configs (grid, layout, sensors JSON, terrain).
DatasetMetadata MakeDatasetMetadata(const SensorsConfig& sensors, const EnvConfig& env,
                                    const DatasetConfig& config, const TerrainMap& terrain);

// Sequences in a row that one env may lose to a driver break (an episode that ended) before
// RecordDataset gives up.
inline constexpr int kMaxBrokenSequencesInARow = 50;

// `threads` 0 = OpenMP default. `progress` (optional) is called after every frame step. Throws
// std::runtime_error when an env loses kMaxBrokenSequencesInARow sequences in a row.
RecordResult RecordDataset(MotionDriver& driver, const SensorsConfig& sensors,
                           const HeightmapConfig& heightmap, const DatasetConfig& config,
                           int threads, DatasetWriter* writer,
                           const std::function<void(const RecordProgress&)>& progress = {},
                           const std::atomic<bool>* stop = nullptr);

}  // namespace hmloco
