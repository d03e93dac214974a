// Runs an EDS model over every episode of a dataset split in order, frame by frame, as the env's
// heightmap source does (EdsInference::Step with a reset flag at each episode start), and
// accumulates HeightmapMetrics against the dataset's ground-truth heightmaps. Several episodes
// run at once, one per column ("slot"): a slot whose episode ends takes the next one and is reset
// on its first frame, so every episode's predictions equal those of a fresh model run on it
// alone.
//
// Inputs per frame (eds_config.h): depth (depth_rows * depth_cols, metres, the dataset's clean
// depth), LiDAR (range rows, then range_mask rows when the model has the mask channel), the
// 15-d state (state_features.h, relative to the episode start), time since the episode started
// = frame / frame_rate.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "envs/heightmap/grid_shape.h"
#include "perception/dataset/dataset_reader.h"
#include "perception/eds/eds_model.h"
#include "perception/eds/evaluation/heightmap_metrics.h"

namespace hmloco::eds {

struct EdsEvaluationOptions {
  std::string split = "test";  // test | val | train | all
  int batch_episodes = 16;     // episodes run side by side (columns)
  int example_frames = 4;      // frames kept for figures: largest edge-band share, one per episode
  double edge_threshold = 0.05;                                  // m, HeightmapMetricsOptions
  std::vector<double> time_bin_edges = {0.0, 0.5, 1.0, 2.0, 3.2};  // s
};

// One evaluated frame kept for the comparison figure.
struct EdsExampleFrame {
  int episode = 0, frame = 0, terrain_type = 0;
  double time_s = 0.0, edge_share = 0.0, mae_cm = 0.0;
  Eigen::VectorXf pred, target;  // (num_points) metres, grid order
};

struct EdsEvaluation {
  std::string model, dataset, split;
  int episodes = 0;
  int64_t frames = 0;
  GridShape grid;
  double frame_rate = 0.0;
  std::vector<std::string> terrain_names;
  HeightmapMetricsSummary metrics;
  std::vector<EdsExampleFrame> examples;  // by edge share, largest first
  double seconds = 0.0;                   // wall time of the evaluation loop
};

// The episodes of split "train" | "val" | "test" | "all" (all: every episode, ascending).
// Throws std::invalid_argument naming the value for another name.
std::vector<int> SplitEpisodes(const DatasetReader& reader, const std::string& split);

// Throws std::runtime_error naming both files and the field when the model cannot run on the
// dataset: grid (grid_nx x grid_ny), state_dim, or the image sizes of a used modality (depth /
// range) differ.
void CheckModelMatchesDataset(const EdsConfig& config, const std::string& model_file,
                              const DatasetReader& reader);

// Loads both files (their errors name them), checks them and evaluates.
EdsEvaluation EvaluateEds(const std::string& model_file, const std::string& dataset_file,
                          const EdsEvaluationOptions& options);
// Evaluates an already built model; model_name is used in messages and the result.
EdsEvaluation EvaluateEds(std::unique_ptr<EdsModel> model, const std::string& model_name,
                          DatasetReader& reader, const EdsEvaluationOptions& options);

}  // namespace hmloco::eds
