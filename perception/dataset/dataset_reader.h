// Reads a perception dataset file (layout: dataset_format.h) for the autoencoder and EDS trainers:
// the episodes of a split, their lengths, random access to fixed-length sequences and a seeded
// sampler of (episode, start) windows. Refuses, with a DatasetError naming the file, a file that
// is not complete (the writer was interrupted), of another format or format_version, or missing a
// dataset or attribute (naming it).
#pragma once

#include <H5Cpp.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "envs/random.h"
#include "perception/dataset/dataset_metadata.h"
#include "perception/dataset/dataset_split.h"
#include "perception/dataset/episode_buffer.h"

namespace hmloco {

class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What the file says about itself (written by the writer), and what it holds.
struct DatasetInfo : DatasetMetadata {
  int num_episodes = 0;
  int64_t num_frames = 0;
  bool interrupted = false;  // the recording was stopped early and kept its episodes
};

// One sequence of `length` consecutive frames of one episode. Samples are columns: column t is
// frame start_frame + t; images are flattened row-major (index row * cols + col), heightmaps in
// grid order (iy * nx + ix).
struct SequenceBatch {
  int episode = -1, start_frame = 0, length = 0;
  // By name (DatasetLayout::images), each (rows * cols x length): "depth" metres, clean;
  // "range" metres; "range_mask" 1 = measured, 0 = filled.
  std::map<std::string, Eigen::MatrixXf> images;
  Eigen::MatrixXf state;       // (kDatasetStateDim x length) state_features.h
  Eigen::MatrixXf heightmap;   // (num_points x length) metres
  Eigen::MatrixXi terrain;     // (2 x length) type (column), level
  // Throws DatasetError naming the image when the dataset has none of that name.
  const Eigen::MatrixXf& Image(const std::string& name) const;
};

struct SequenceWindow {
  int episode = 0, start_frame = 0;
};

class DatasetReader {
 public:
  // Opens and checks the file; throws DatasetError naming it.
  explicit DatasetReader(const std::string& path);

  const std::string& path() const { return path_; }
  const DatasetInfo& info() const { return info_; }
  const EpisodeSplit& split() const { return split_; }
  const std::vector<int>& Episodes(DatasetSplit split) const { return split_.of(split); }
  int EpisodeLength(int episode) const;
  int64_t EpisodeFirstRow(int episode) const;

  // Frames start_frame .. start_frame + length - 1 of `episode` into *out (resized on a change of
  // length only). Throws DatasetError for an out-of-range episode or window, and for a NaN or
  // Inf in any frame (naming the field, episode and frame: it would reach the loss as NaN).
  void ReadSequence(int episode, int start_frame, int length, SequenceBatch* out);

  // For consumers to print: empty for a full recording; for one stopped early (Ctrl-C) a line
  // naming the file and what it holds, so a model trained on it is not mistaken for the planned
  // run.
  std::string InterruptionNote() const;

 private:
  H5::DataSet Open(const std::string& name, int rank, const std::vector<hsize_t>& frame_dims);
  void ReadRows(H5::DataSet& ds, int64_t row, int length, void* out, const H5::DataType& type);

  std::string path_;
  H5::H5File file_;
  DatasetInfo info_;
  EpisodeSplit split_;
  std::vector<int64_t> first_row_;  // (num_episodes + 1) row of each episode's first frame
  std::vector<H5::DataSet> images_;  // (info_.layout.images)
  H5::DataSet state_, heightmap_, terrain_;
};

// Uniform over all windows of `length` frames that lie within one episode of a split (an episode
// of L frames has L - length + 1). Seeded: the same seed gives the same windows.
class SequenceSampler {
 public:
  // Throws DatasetError if no episode of the split is at least `length` frames long.
  SequenceSampler(const DatasetReader& reader, DatasetSplit split, int length, uint64_t seed);
  int64_t num_windows() const { return cumulative_.empty() ? 0 : cumulative_.back(); }
  SequenceWindow Next();

 private:
  std::vector<int> episodes_;        // episodes with at least one window
  std::vector<int64_t> cumulative_;  // (episodes_) windows up to and including each
  Rng rng_;
};

}  // namespace hmloco
