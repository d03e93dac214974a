// Streams perception episodes into an HDF5 file (layout: dataset_format.h). Datasets are
// extendible, chunked (chunk_frames frames per chunk for images) and deflate-compressed; each
// AppendEpisode extends them and writes the episode, so memory stays bounded whatever the number
// of frames. The file is marked complete only by Finish(): a writer destroyed without it (an
// exception, a crash) leaves complete = 0 and readers refuse the file.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perception/dataset/dataset_metadata.h"
#include "perception/dataset/dataset_split.h"
#include "perception/dataset/episode_buffer.h"

namespace hmloco {

struct DatasetWriteOptions {
  int compression = 2;   // deflate level, 0 = none
  int chunk_frames = 8;  // image datasets; the small ones use max(chunk_frames, 256)
};

class DatasetWriter {
 public:
  // Creates (truncates) path; throws std::runtime_error naming the file.
  DatasetWriter(const std::string& path, const DatasetMetadata& metadata,
                const DatasetWriteOptions& options);
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  // Appends the buffer's frames as the next episode (id num_episodes()); the buffer's layout must
  // match the metadata's. Returns the episode id.
  int AppendEpisode(const EpisodeBuffer& episode);

  // Writes the split (by episode) and the counts, sets complete = 1, flushes and closes.
  // `interrupted` records that the run stopped before its target.
  void Finish(double train_share, double val_share, uint64_t split_seed, bool interrupted = false);

  int num_episodes() const { return num_episodes_; }
  int64_t num_frames() const { return num_frames_; }
  const std::string& path() const { return path_; }

 private:
  void CloseQuietly();
  struct Impl;
  std::string path_;
  DatasetMetadata metadata_;
  std::unique_ptr<Impl> impl_;
  int num_episodes_ = 0;
  int64_t num_frames_ = 0;
  std::vector<int32_t> ids_;  // (capacity) scratch for the episode / frame columns
};

}  // namespace hmloco
