// The perception dataset file (HDF5, readable with h5py), format_version 1.
//
// Datasets (N frames; episodes are contiguous runs of rows, frames in order). First one per
// sensor image (perception/sensors/frame_sensor.h), named as the root attribute `images` lists
// them (a file without it holds the three below):
//   depth       (N, depth_rows, depth_cols) float32  metric depth along the optical axis (m),
//               CLEAN (no depth noise: the trainers corrupt inputs themselves); 0 = nearer than
//               min_range, max_range = no surface in range
//   range       (N, range_rows, range_cols) float32  filtered LiDAR range image (m), clipped to
//               [min_range, max_range]; the LiDAR's range noise and dropped returns ARE applied
//   range_mask  (N, range_rows, range_cols) uint8    1 = measured pixel, 0 = filled or empty
// then:
//   state       (N, 15) float32   perception/dataset/state_features.h
//   heightmap   (N, grid_ny, grid_nx) float32  ground truth; [iy][ix] = point iy * nx + ix of
//               envs/heightmap/heightmap_grid.h (ix forward from the rear edge, iy leftward from
//               the right edge); value = terrain height - base height + grid_base_offset
//   terrain     (N, 2) int32      terrain type (column of terrain_types) and difficulty level of
//               the tile under the base
//   episode     (N) int32         episode id (0..num_episodes-1)
//   frame       (N) int32         frame index within the episode (0..)
//   split/train, split/val, split/test   (int32 lists of episode ids)
// Root attributes: format ("hmloco-perception-dataset"), format_version, complete (0 while
// writing; 1 only after the last flush), interrupted (1 if the run was stopped early and finished
// with the episodes written so far), num_episodes, num_frames, sequence_length, frame_rate,
// images (comma-separated image names, in sensor order), sensors_config (JSON of SensorsConfig),
// config (the resolved YAML), driver ("scripted_walk" or "policy"), checkpoint, terrain_types
// (comma-separated), terrain_levels, depth_noise_applied (0), lidar_noise_applied (1),
// state_fields, grid_nx, grid_ny, grid_resolution, grid_length, grid_width, grid_offset_x,
// grid_base_offset, grid_clip, split_seed, train_share, val_share.
#pragma once

namespace hmloco {

inline constexpr const char* kDatasetFormat = "hmloco-perception-dataset";
inline constexpr int kDatasetFormatVersion = 1;
inline constexpr const char* kDatasetStateFields =
    "lin_vel_b(3) ang_vel_b(3) pos_rel_start_yaw_frame(3) rot_col0(3) rot_col1(3)";

}  // namespace hmloco
