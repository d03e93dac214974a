// Configuration of the perception dataset (`hmloco dataset`, section `dataset:` of
// configs/perception/dataset.yaml): how many frames, how they are grouped into episodes, the split,
// the HDF5 storage options and the scripted kinematic walk that drives the robot when no policy
// checkpoint is given. Validated by ValidateDatasetConfig (ConfigError "dataset.<field>").
#pragma once

#include <string>

namespace hmloco {

// The scripted walk: the base follows a smooth random path of velocity / yaw-rate commands at a
// fixed height above the (smoothed) ground, with gait-like bobbing and roll/pitch sway; the legs
// and arms swing in a periodic pattern. Poses are set kinematically (no physics).
struct ScriptedWalkConfig {
  double height = 0.75;                 // m: base above the ground estimate
  // Per-episode offsets drawn uniformly in +-jitter (0: none, the same walk as before them): a
  // sensor height and pitch that vary, so a model trained on the data cannot learn them as a
  // prior (a closed-loop policy walks lower and leans more than the scripted walk).
  double height_jitter = 0.0;           // m
  double pitch_jitter = 0.0;            // rad
  double vx_min = 0.2, vx_max = 1.0;    // m/s, forward speed commands
  double vy_max = 0.3;                  // m/s, lateral commands in [-vy_max, vy_max]
  double wz_max = 0.8;                  // rad/s, yaw-rate commands in [-wz_max, wz_max]
  double resample_min_s = 1.0;          // s: a new command target every U(min, max) seconds
  double resample_max_s = 3.0;
  double command_tau = 0.5;             // s: the command follows its target with this lag
  double gait_frequency = 0.9;          // Hz: strides (left + right step) per second
  double bob_amplitude = 0.02;          // m: vertical bobbing (twice per stride)
  double roll_amplitude = 0.03;         // rad: lateral sway (once per stride)
  double pitch_amplitude = 0.02;        // rad: fore-aft sway (twice per stride)
  double lean_per_speed = 0.05;         // rad of forward pitch per m/s
  double hip_amplitude = 0.35;          // rad: hip pitch swing
  double knee_amplitude = 0.6;          // rad: extra knee bend of the swing leg
  double arm_amplitude = 0.25;          // rad: shoulder pitch swing
  double ground_radius = 0.2;           // m: ground = mean height at the base and 4 points this far
  double ground_tau = 0.15;             // s: low-pass of the ground estimate (stairs ramp smoothly)
  double tile_margin = 1.2;             // m: the walk turns back before this distance to the
                                        //   tile's edge, and spawns at least this far inside
};

struct DatasetConfig {
  int samples = 6000;          // frames to record, rounded up to whole episodes
  int sequence_length = 64;    // frames per episode (6.4 s at 10 Hz); then respawn elsewhere
  double frame_rate = 10.0;    // Hz; must be a whole number of control steps per frame
  double train_share = 0.70;   // split by episode; test gets the rest
  double val_share = 0.15;
  unsigned split_seed = 0;
  unsigned seed = 0;           // walk, tiles and LiDAR noise; env e uses seed + e
  int compression = 2;         // deflate level 0..9 (0: none)
  int chunk_frames = 8;        // frames per HDF5 chunk of the image datasets
  int preview_frames = 4;      // frames written by --preview
  ScriptedWalkConfig walk;
};

// Throws ConfigError("dataset.<field>", ...) naming the bad value.
void ValidateDatasetConfig(const DatasetConfig& config);

}  // namespace hmloco
