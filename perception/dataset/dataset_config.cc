#include "perception/dataset/dataset_config.h"

#include <string>

#include "envs/config_error.h"

namespace hmloco {
namespace {

void Require(bool ok, const std::string& field, double value, const std::string& what) {
  if (!ok) throw ConfigError("dataset." + field, std::to_string(value) + " " + what);
}

}  // namespace

void ValidateDatasetConfig(const DatasetConfig& c) {
  Require(c.samples >= 1, "samples", c.samples, "must be >= 1");
  Require(c.sequence_length >= 1, "sequence_length", c.sequence_length, "must be >= 1");
  Require(c.frame_rate > 0, "frame_rate", c.frame_rate, "must be > 0");
  Require(c.train_share >= 0 && c.train_share <= 1, "train_share", c.train_share,
          "must be in [0, 1]");
  Require(c.val_share >= 0 && c.train_share + c.val_share <= 1, "val_share", c.val_share,
          "must be >= 0 with train_share + val_share <= 1");
  Require(c.compression >= 0 && c.compression <= 9, "compression", c.compression,
          "must be a deflate level in 0..9");
  Require(c.chunk_frames >= 1, "chunk_frames", c.chunk_frames, "must be >= 1");
  Require(c.preview_frames >= 0, "preview_frames", c.preview_frames, "must be >= 0");
  const ScriptedWalkConfig& w = c.walk;
  Require(w.height > 0, "walk.height", w.height, "must be > 0");
  Require(w.height_jitter >= 0 && w.height_jitter < w.height, "walk.height_jitter",
          w.height_jitter, "must be in [0, walk.height)");
  Require(w.pitch_jitter >= 0 && w.pitch_jitter <= 0.5, "walk.pitch_jitter", w.pitch_jitter,
          "must be in [0, 0.5] rad");
  Require(w.vx_min <= w.vx_max, "walk.vx_min", w.vx_min, "must be <= walk.vx_max");
  Require(w.vy_max >= 0, "walk.vy_max", w.vy_max, "must be >= 0");
  Require(w.wz_max >= 0, "walk.wz_max", w.wz_max, "must be >= 0");
  Require(w.resample_min_s > 0, "walk.resample_min_s", w.resample_min_s, "must be > 0");
  Require(w.resample_max_s >= w.resample_min_s, "walk.resample_max_s", w.resample_max_s,
          "must be >= walk.resample_min_s");
  Require(w.command_tau >= 0, "walk.command_tau", w.command_tau, "must be >= 0");
  Require(w.gait_frequency >= 0, "walk.gait_frequency", w.gait_frequency, "must be >= 0");
  Require(w.ground_radius >= 0, "walk.ground_radius", w.ground_radius, "must be >= 0");
  Require(w.ground_tau >= 0, "walk.ground_tau", w.ground_tau, "must be >= 0");
  Require(w.tile_margin >= 0, "walk.tile_margin", w.tile_margin, "must be >= 0");
}

}  // namespace hmloco
