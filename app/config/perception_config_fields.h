// The perception sections' field tables (app/config/field_table.h): `sensors:` and `dataset:`
// (app config) and the EDS training settings (configs/perception/eds_train.yaml). Defaults are the
// member initializers (envs/sensors/sensor_config.h, perception/dataset/dataset_config.h,
// perception/eds/training/training_config.h); each struct's own Validate* adds the rules between
// fields and runs after reading.
#pragma once

#include "app/config/field_table.h"
#include "envs/sensors/sensor_config.h"
#include "perception/dataset/dataset_config.h"
#include "perception/eds/training/training_config.h"

namespace hmloco::app {

template <typename V>
void Fields(V& v, SensorMountConfig& c) {
  v.Field("kind", &c.kind, OneOf{{"site", "camera"}}, "what the sensor is mounted on");
  v.Field("name", &c.name, Any{}, "MJCF site or camera name");
  v.Field("pos_offset", &c.pos_offset, Length{3}, "offset in the mount frame (m)");
  v.Field("rpy_offset", &c.rpy_offset, Length{3}, "roll-pitch-yaw offset, extrinsic x y z (rad)");
}

template <typename V>
void Fields(V& v, SensorRayConfig& c) {
  v.Field("robot_geom_groups", &c.robot_geom_groups, Any{}, "robot geom groups the rays hit");
  v.Field("terrain_geom", &c.terrain_geom, Any{}, "plane or heightfield geom of the scene");
  v.Field("housing_clearance", &c.housing_clearance, Range{0.0, 10.0},
          "mount-body geoms this close to the origin are the housing, never hit (m)");
}

template <typename V>
void Fields(V& v, DepthCameraConfig& c) {
  v.Section("mount", [&c](auto& m) { Fields(m, c.mount); });
  v.Section("rays", [&c](auto& r) { Fields(r, c.rays); });
  v.Field("width", &c.width, Range{1, 4096}, "image width (px)");
  v.Field("height", &c.height, Range{1, 4096}, "image height (px)");
  v.Field("hfov_deg", &c.hfov_deg, Range{1.0, 179.0}, "horizontal field of view (deg)");
  v.Field("vfov_deg", &c.vfov_deg, Range{1.0, 179.0}, "vertical field of view (deg)");
  v.Field("min_range", &c.min_range, Range{0.0, 1e3}, "nearer hits read 0, invalid (m)");
  v.Field("max_range", &c.max_range, Range{0.0, 1e3}, "farther hits and misses read this (m)");
}

template <typename V>
void Fields(V& v, LidarConfig& c) {
  v.Section("mount", [&c](auto& m) { Fields(m, c.mount); });
  v.Section("rays", [&c](auto& r) { Fields(r, c.rays); });
  v.Field("points_per_frame", &c.points_per_frame, Range{1, 10000000}, "returns per frame");
  v.Field("frame_rate", &c.frame_rate, Range{1e-3, 1e3}, "frames per second (Hz)");
  v.Field("elevation_min_deg", &c.elevation_min_deg, Range{-90.0, 90.0}, "vertical FOV, sensor frame (deg)");
  v.Field("elevation_max_deg", &c.elevation_max_deg, Range{-90.0, 90.0}, "");
  v.Field("blind_zone", &c.blind_zone, Range{0.0, 1e3}, "nearer returns are dropped (m)");
  v.Field("max_range", &c.max_range, Range{0.0, 1e4}, "farther returns are dropped (m)");
  v.Field("seed", &c.seed, Any{}, "phase of the scan pattern");
}

template <typename V>
void Fields(V& v, RangeImageConfig& c) {
  v.Field("width", &c.width, Range{1, 100000}, "columns: azimuth");
  v.Field("height", &c.height, Range{1, 100000}, "rows: elevation, row 0 the highest");
  v.Field("elevation_min_deg", &c.elevation_min_deg, Range{-90.0, 90.0}, "elevation band, projection frame (deg)");
  v.Field("elevation_max_deg", &c.elevation_max_deg, Range{-90.0, 90.0}, "");
  v.Field("min_range", &c.min_range, Range{0.0, 1e4}, "ranges clipped to [min_range, max_range] (m)");
  v.Field("max_range", &c.max_range, Range{0.0, 1e4}, "");
  v.Field("row_gap_fill", &c.row_gap_fill, Any{}, "row-wise linear gap filling + 3x3 median");
  v.Field("max_row_gap", &c.max_row_gap, Range{0, 100000}, "longest gap bridged (px)");
  v.Field("nearest_fill", &c.nearest_fill, Any{}, "nearest-neighbour filling + 3x3 median");
  v.Field("max_nearest_distance", &c.max_nearest_distance, Range{0, 100000}, "farthest fill (px)");
  v.Field("median_keeps_measured", &c.median_keeps_measured, Any{},
          "the medians smooth filled pixels only");
  v.Field("empty_value", &c.empty_value, Any{}, "pixels with no return and nothing filled (m)");
}

template <typename V>
void Fields(V& v, DepthNoiseConfig& c) {
  v.Field("gaussian_std", &c.gaussian_std, Range{0.0, 10.0}, "per-pixel Gaussian noise (m)");
  v.Field("stereo", &c.stereo, Any{}, "stereo noise RMS_z = z^2 * subpixel / (f * baseline)");
  v.Field("stereo_baseline", &c.stereo_baseline, Range{1e-6, 10.0}, "stereo baseline (m)");
  v.Field("stereo_subpixel", &c.stereo_subpixel, Range{0.0, 100.0}, "disparity noise (px)");
  v.Field("native_width", &c.native_width, Range{1, 100000}, "native width the subpixel figure refers to (px)");
  v.Field("native_hfov_deg", &c.native_hfov_deg, Range{1.0, 179.0}, "native horizontal FOV (deg)");
  v.Field("occlusion_max_share", &c.occlusion_max_share, Range{0.0, 1.0}, "share of pixels masked, U(0, max)");
  v.Field("occlusion_max_blobs", &c.occlusion_max_blobs, Range{0, 10000}, "ellipses of the mask");
  v.Field("edge_threshold", &c.edge_threshold, Range{0.0, 100.0}, "depth jump that makes an edge pixel (m)");
  v.Field("edge_dropout_prob", &c.edge_dropout_prob, Range{0.0, 1.0}, "probability an edge pixel reads 0");
  v.Field("closed_loop", &c.closed_loop, Any{}, "the eds heightmap source feeds noisy depth to the EDS (datasets stay clean)");
}

template <typename V>
void Fields(V& v, LidarNoiseConfig& c) {
  v.Field("range_std", &c.range_std, Range{0.0, 10.0}, "range noise along the ray (m)");
  v.Field("dropout_prob", &c.dropout_prob, Range{0.0, 1.0}, "probability a return is lost");
  v.Field("blind_zone", &c.blind_zone, Range{0.0, 100.0}, "returns pushed nearer are dropped (m)");
}

template <typename V>
void Fields(V& v, SensorsConfig& c) {
  v.Section("depth", [&c](auto& s) { Fields(s, c.depth); });
  v.Section("lidar", [&c](auto& s) { Fields(s, c.lidar); });
  v.Section("range_image", [&c](auto& s) { Fields(s, c.range_image); });
  v.Section("depth_noise", [&c](auto& s) { Fields(s, c.depth_noise); });
  v.Section("lidar_noise", [&c](auto& s) { Fields(s, c.lidar_noise); });
}

template <typename V>
void Fields(V& v, ScriptedWalkConfig& c) {
  v.Field("height", &c.height, Range{0.0, 10.0}, "base above the ground estimate (m)");
  v.Field("height_jitter", &c.height_jitter, Range{0.0, 10.0}, "per-episode base height offset, +-m");
  v.Field("pitch_jitter", &c.pitch_jitter, Range{0.0, 1.0}, "per-episode pitch offset, +-rad");
  v.Field("vx_min", &c.vx_min, Range{-10.0, 10.0}, "forward speed commands (m/s)");
  v.Field("vx_max", &c.vx_max, Range{-10.0, 10.0}, "");
  v.Field("vy_max", &c.vy_max, Range{0.0, 10.0}, "lateral commands in +-vy_max (m/s)");
  v.Field("wz_max", &c.wz_max, Range{0.0, 10.0}, "yaw-rate commands in +-wz_max (rad/s)");
  v.Field("resample_min_s", &c.resample_min_s, Range{1e-3, 1e4}, "a new command every U(min, max) s");
  v.Field("resample_max_s", &c.resample_max_s, Range{1e-3, 1e4}, "");
  v.Field("command_tau", &c.command_tau, Range{0.0, 100.0}, "lag of the command behind its target (s)");
  v.Field("gait_frequency", &c.gait_frequency, Range{0.0, 10.0}, "strides per second (Hz)");
  v.Field("bob_amplitude", &c.bob_amplitude, Range{0.0, 1.0}, "vertical bobbing (m)");
  v.Field("roll_amplitude", &c.roll_amplitude, Range{0.0, 1.0}, "lateral sway (rad)");
  v.Field("pitch_amplitude", &c.pitch_amplitude, Range{0.0, 1.0}, "fore-aft sway (rad)");
  v.Field("lean_per_speed", &c.lean_per_speed, Range{-1.0, 1.0}, "forward pitch per m/s (rad)");
  v.Field("hip_amplitude", &c.hip_amplitude, Range{0.0, 2.0}, "hip pitch swing (rad)");
  v.Field("knee_amplitude", &c.knee_amplitude, Range{0.0, 3.0}, "extra knee bend of the swing leg (rad)");
  v.Field("arm_amplitude", &c.arm_amplitude, Range{0.0, 2.0}, "shoulder pitch swing (rad)");
  v.Field("ground_radius", &c.ground_radius, Range{0.0, 5.0}, "ground estimate footprint (m)");
  v.Field("ground_tau", &c.ground_tau, Range{0.0, 10.0}, "low-pass of the ground estimate (s)");
  v.Field("tile_margin", &c.tile_margin, Range{0.0, 100.0}, "the walk keeps this far inside a tile (m)");
}

template <typename V>
void Fields(V& v, DatasetConfig& c) {
  v.Field("samples", &c.samples, Range{1, 2147483647}, "frames, rounded up to whole episodes");
  v.Field("sequence_length", &c.sequence_length, Range{1, 100000}, "frames per episode");
  v.Field("frame_rate", &c.frame_rate, Range{1e-3, 1e3}, "frames per second (Hz)");
  v.Field("train_share", &c.train_share, Range{0.0, 1.0}, "episodes in the train split");
  v.Field("val_share", &c.val_share, Range{0.0, 1.0}, "episodes in the validation split");
  v.Field("split_seed", &c.split_seed, Any{}, "seed of the split");
  v.Field("seed", &c.seed, Any{}, "walk, tiles and LiDAR noise; env e uses seed + e");
  v.Field("compression", &c.compression, Range{0, 9}, "deflate level (0: none)");
  v.Field("chunk_frames", &c.chunk_frames, Range{1, 100000}, "frames per HDF5 chunk");
  v.Field("preview_frames", &c.preview_frames, Range{0, 1000}, "frames written by --preview");
  v.Section("walk", [&c](auto& w) { Fields(w, c.walk); });
}

// Stage 1 and 2 share the optimizer keys, at the level of their own section.
template <typename V>
void Fields(V& v, eds::OptimConfig& c) {
  v.Field("epochs", &c.epochs, Range{1, 1000000}, "passes over the train split");
  v.Field("batch_size", &c.batch_size, Range{1, 1000000}, "stage 1: frames; stage 2: sequences");
  v.Field("lr", &c.lr, Range{0.0, 10.0}, "AdamW learning rate");
  v.Field("weight_decay", &c.weight_decay, Range{0.0, 10.0}, "AdamW decoupled weight decay");
  v.Field("grad_clip", &c.grad_clip, Range{0.0, 1e6}, "max global gradient norm (0 = none)");
  v.Field("plateau_patience", &c.plateau_patience, Range{0, 1000000}, "epochs without improvement before the lr drops");
  v.Field("plateau_factor", &c.plateau_factor, Range{0.0, 1.0}, "lr factor on a plateau");
  v.Field("min_lr", &c.min_lr, Range{0.0, 10.0}, "lr floor");
  v.Field("seed", &c.seed, Any{}, "init and shuffles");
  v.Field("threads", &c.threads, Range{0, 4096}, "OpenMP threads, 0 = all cores");
}

template <typename V>
void Fields(V& v, eds::ModalityConfig& c) {
  v.Field("downsample", &c.downsample, Range{1, 64}, "average pooling before the encoder");
  v.Field("input_offset", &c.input_offset, Any{}, "enters as (x - offset) / scale");
  v.Field("input_scale", &c.input_scale, Any{}, "");
  v.Field("conv_channels", &c.conv_channels, Any{}, "stride-2 3x3 convolutions' channels");
  v.Field("latent_dim", &c.latent_dim, Range{1, 1 << 20}, "encoder output width");
  v.Field("activation", &c.activation, Any{}, "elu | relu | tanh");
}

template <typename V>
void Fields(V& v, eds::AutoencoderTrainConfig& c) {
  Fields(v, c.optim);
  v.Section("corruption", [&c](auto& k) {
    k.Field("noise_std", &c.corruption.noise_std, Range{0.0, 10.0}, "Gaussian noise on the depth / range channel (m)");
    k.Field("occlusion_max_share", &c.corruption.occlusion_max_share, Range{0.0, 1.0}, "zeroed share of the image, at most");
    k.Field("occlusion_max_rects", &c.corruption.occlusion_max_rects, Range{1, 1000}, "zeroed rectangles per frame");
  });
  v.Section("depth", [&c](auto& m) { Fields(m, c.depth); });
  v.Section("lidar", [&c](auto& m) {
    Fields(m, c.lidar);
    m.Field("mask_channel", &c.lidar_mask_channel, Any{}, "the range mask as a second channel");
  });
  v.Field("max_train_frames", &c.max_train_frames, Range{0, 2147483647}, "train frames in memory (0 = all)");
  v.Field("max_val_frames", &c.max_val_frames, Range{1, 2147483647}, "validation frames, evenly spaced");
  v.Field("preview_frames", &c.preview_frames, Range{0, 64}, "rows of the reconstruction PNG");
}

template <typename V>
void Fields(V& v, eds::EdsTrainConfig& c) {
  Fields(v, c.optim);
  v.Field("seq_len", &c.seq_len, Range{1, 100000}, "BPTT window (frames)");
  v.Field("samples_per_epoch", &c.samples_per_epoch, Range{0, 2147483647}, "frames per epoch (0 = the train split's)");
  v.Field("finetune_encoders", &c.finetune_encoders, Any{}, "train the pretrained encoders too");
  v.Field("encode_chunk", &c.encode_chunk, Range{1, 1000000}, "frames per Encode call when caching latents");
  v.Field("depth_noise_copies", &c.depth_noise_copies, Range{0, 64}, "noisy encodings of each train frame's depth (the dataset camera's stereo noise; 0 = clean)");
  v.Section("loss", [&c](auto& l) {
    l.Field("pixel", &c.loss.pixel, OneOf{{"mse", "l1"}},
            "pixel-wise term: mse (the paper; blurs an uncertain edge) or l1 (keeps it a step)");
    l.Field("edge_weight", &c.loss.edge_weight, Range{0.0, 1e6}, "weight of the edge-aware L1 term");
  });
  v.Section("model", [&c](auto& m) {
    eds::ReconstructorConfig& r = c.reconstructor;
    m.Field("fusion_dim", &r.fusion_dim, Range{1, 1 << 16}, "Linear + LayerNorm width");
    m.Field("gru_hidden", &r.gru_hidden, Range{1, 1 << 16}, "GRU hidden width");
    m.Field("gru_layers", &r.gru_layers, Range{1, 64}, "stacked GRUs");
    m.Field("head_hidden", &r.head_hidden, Range{1, 1 << 16}, "first FC layer of the head");
    m.Field("head_activation", &r.head_activation, Any{}, "elu | relu | tanh");
  });
}

}  // namespace hmloco::app
