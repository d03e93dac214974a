#include "perception/dataset/dataset_reader.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "perception/dataset/dataset_format.h"
#include "perception/dataset/dataset_metadata.h"
#include "policy/nn/hdf5_attributes.h"
#include "policy/nn/hdf5_error.h"

namespace hmloco {

DatasetReader::DatasetReader(const std::string& path) : path_(path) {
  nn::CaptureHdf5Errors();
  try {
    file_.openFile(path, H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    throw DatasetError(path + ": cannot open as an HDF5 file (" + nn::Hdf5FailureText(e) +
                       "); a writer killed mid-write leaves such a file: re-run hmloco dataset");
  }
  try {
    if (!HasAttribute(file_, "format") ||
        ReadStringAttribute(file_, "format", path) != kDatasetFormat) {
      throw DatasetError(path + ": not a perception dataset (attribute format is not '" +
                         std::string(kDatasetFormat) + "')");
    }
    const int64_t version = ReadIntAttribute(file_, "format_version", path);
    if (version != kDatasetFormatVersion) {
      throw DatasetError(path + ": format_version " + std::to_string(version) +
                         ", this reader reads " + std::to_string(kDatasetFormatVersion) +
                         "; re-run hmloco dataset");
    }
    if (ReadIntAttribute(file_, "complete", path) != 1) {
      throw DatasetError(path + ": incomplete: the writer was interrupted; re-run hmloco dataset");
    }
    DatasetInfo& in = info_;
    static_cast<DatasetMetadata&>(in) = ReadDatasetMetadata(file_, path);
    DatasetLayout& l = in.layout;
    in.num_episodes = static_cast<int>(ReadIntAttribute(file_, "num_episodes", path));
    in.num_frames = ReadIntAttribute(file_, "num_frames", path);
    in.interrupted = ReadIntAttribute(file_, "interrupted", path) != 0;

    // Image sizes and pixel types come from the datasets themselves.
    for (ImageChannel& c : l.images) {
      images_.push_back(Open(c.name, 3, {}));
      hsize_t dims[3];
      images_.back().getSpace().getSimpleExtentDims(dims);
      c.rows = static_cast<int>(dims[1]);
      c.cols = static_cast<int>(dims[2]);
      c.type = images_.back().getDataType() == H5::PredType::STD_U8LE ? PixelType::kUint8
                                                                      : PixelType::kFloat32;
    }
    state_ = Open("state", 2, {kDatasetStateDim});
    heightmap_ = Open("heightmap", 3, {hsize_t(l.grid.ny), hsize_t(l.grid.nx)});
    terrain_ = Open("terrain", 2, {2});
    H5::DataSet episode = Open("episode", 1, {});
    Open("frame", 1, {});

    // Episodes are contiguous runs of rows with ids 0, 1, 2, ...
    std::vector<int32_t> ids(static_cast<size_t>(in.num_frames));
    if (in.num_frames > 0) episode.read(ids.data(), H5::PredType::NATIVE_INT32);
    first_row_.assign(1, 0);
    for (int64_t r = 0; r < in.num_frames; ++r) {
      const int expected = static_cast<int>(first_row_.size()) - 1;
      if (ids[r] == expected + 1 && r > 0) {
        first_row_.push_back(r);
      } else if (ids[r] != expected) {
        throw DatasetError(path + ": dataset 'episode' is not contiguous at row " +
                           std::to_string(r));
      }
    }
    first_row_.push_back(in.num_frames);
    if (in.num_frames == 0) first_row_.assign(1, 0);
    if (static_cast<int>(first_row_.size()) - 1 != in.num_episodes) {
      throw DatasetError(path + ": attribute num_episodes (" + std::to_string(in.num_episodes) +
                         ") differs from dataset 'episode'");
    }

    for (DatasetSplit s : {DatasetSplit::kTrain, DatasetSplit::kVal, DatasetSplit::kTest}) {
      const std::string name = std::string("split/") + DatasetSplitName(s);
      if (!file_.nameExists("split") || !file_.nameExists(name)) {
        throw DatasetError(path + ": missing dataset '" + name + "'");
      }
      H5::DataSet d = file_.openDataSet(name);
      hsize_t n = 0;
      d.getSpace().getSimpleExtentDims(&n);
      std::vector<int>& v = s == DatasetSplit::kTrain ? split_.train
                            : s == DatasetSplit::kVal   ? split_.val
                                                        : split_.test;
      v.resize(n);
      if (n > 0) d.read(v.data(), H5::PredType::NATIVE_INT);
      for (int e : v) {
        if (e < 0 || e >= in.num_episodes) {
          throw DatasetError(path + ": dataset '" + name + "' names episode " +
                             std::to_string(e) + " of " + std::to_string(in.num_episodes));
        }
      }
    }
  } catch (const H5::Exception& e) {
    throw DatasetError(path + ": " + nn::Hdf5FailureText(e));
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const DatasetError*>(&e)) throw;
    throw DatasetError(e.what());
  }
}

H5::DataSet DatasetReader::Open(const std::string& name, int rank,
                                const std::vector<hsize_t>& frame_dims) {
  if (!file_.nameExists(name)) throw DatasetError(path_ + ": missing dataset '" + name + "'");
  H5::DataSet ds = file_.openDataSet(name);
  H5::DataSpace space = ds.getSpace();
  std::vector<hsize_t> dims(std::max(space.getSimpleExtentNdims(), 1));
  space.getSimpleExtentDims(dims.data());
  bool ok = space.getSimpleExtentNdims() == rank &&
            static_cast<int64_t>(dims[0]) == info_.num_frames;
  for (size_t i = 0; ok && i < frame_dims.size(); ++i) ok = dims[i + 1] == frame_dims[i];
  if (!ok) {
    std::string shape;
    for (hsize_t d : dims) shape += (shape.empty() ? "" : ", ") + std::to_string(d);
    throw DatasetError(path_ + ": dataset '" + name + "' has shape (" + shape + "), expected " +
                       std::to_string(rank) + " dimensions with " +
                       std::to_string(info_.num_frames) + " frames");
  }
  return ds;
}

int DatasetReader::EpisodeLength(int episode) const {
  if (episode < 0 || episode >= info_.num_episodes) {
    throw DatasetError(path_ + ": no episode " + std::to_string(episode));
  }
  return static_cast<int>(first_row_[episode + 1] - first_row_[episode]);
}

int64_t DatasetReader::EpisodeFirstRow(int episode) const {
  EpisodeLength(episode);
  return first_row_[episode];
}

void DatasetReader::ReadRows(H5::DataSet& ds, int64_t row, int length, void* out,
                             const H5::DataType& type) {
  H5::DataSpace file_space = ds.getSpace();
  const int rank = file_space.getSimpleExtentNdims();
  std::vector<hsize_t> dims(rank), offset(rank, 0);
  file_space.getSimpleExtentDims(dims.data());
  offset[0] = static_cast<hsize_t>(row);
  dims[0] = static_cast<hsize_t>(length);
  file_space.selectHyperslab(H5S_SELECT_SET, dims.data(), offset.data());
  H5::DataSpace mem_space(rank, dims.data());
  ds.read(out, type, mem_space, file_space);
}

void DatasetReader::ReadSequence(int episode, int start_frame, int length, SequenceBatch* out) {
  const int episode_length = EpisodeLength(episode);
  if (length < 1 || start_frame < 0 || start_frame + length > episode_length) {
    throw DatasetError(path_ + ": window of " + std::to_string(length) + " frames at frame " +
                       std::to_string(start_frame) + " is outside episode " +
                       std::to_string(episode) + " (" + std::to_string(episode_length) +
                       " frames)");
  }
  const DatasetLayout& l = info_.layout;
  if (out->length != length || out->heightmap.rows() != l.grid_size() ||
      out->images.size() != l.images.size()) {
    out->images.clear();
    for (const ImageChannel& c : l.images) out->images[c.name].resize(c.size(), length);
    out->state.resize(kDatasetStateDim, length);
    out->heightmap.resize(l.grid_size(), length);
    out->terrain.resize(2, length);
  }
  out->episode = episode;
  out->start_frame = start_frame;
  out->length = length;
  const int64_t row = first_row_[episode] + start_frame;
  try {
    // A frame's row-major image is one contiguous column of the (pixels x length) matrix; HDF5
    // converts a uint8 mask to float.
    for (size_t i = 0; i < images_.size(); ++i) {
      ReadRows(images_[i], row, length, out->images[l.images[i].name].data(),
               H5::PredType::NATIVE_FLOAT);
    }
    ReadRows(state_, row, length, out->state.data(), H5::PredType::NATIVE_FLOAT);
    ReadRows(heightmap_, row, length, out->heightmap.data(), H5::PredType::NATIVE_FLOAT);
    ReadRows(terrain_, row, length, out->terrain.data(), H5::PredType::NATIVE_INT);
  } catch (const H5::Exception& e) {
    throw DatasetError(path_ + ": reading episode " + std::to_string(episode) + " failed (" +
                       nn::Hdf5FailureText(e) + ")");
  }
  std::vector<std::pair<std::string, const Eigen::MatrixXf*>> fields = {
      {"state", &out->state}, {"heightmap", &out->heightmap}};
  for (const auto& [name, image] : out->images) fields.emplace_back(name, &image);
  for (const auto& [field, m] : fields) {
    if (m->allFinite()) continue;
    for (int f = 0; f < m->cols(); ++f) {
      if (m->col(f).allFinite()) continue;
      int k = 0;
      while (std::isfinite(m->col(f)[k])) ++k;
      throw DatasetError(path_ + ": " + field + " of episode " + std::to_string(episode) +
                         " frame " + std::to_string(start_frame + f) + " holds " +
                         (std::isnan(m->col(f)[k]) ? "NaN" : "Inf") + " (element " +
                         std::to_string(k) + "); re-record the dataset");
    }
  }
}

const Eigen::MatrixXf& SequenceBatch::Image(const std::string& name) const {
  const auto it = images.find(name);
  if (it != images.end()) return it->second;
  std::string known;
  for (const auto& [key, image] : images) known += (known.empty() ? "" : ", ") + key;
  throw DatasetError("the dataset has no image '" + name + "' (it has: " + known + ")");
}

std::string DatasetReader::InterruptionNote() const {
  if (!info_.interrupted) return "";
  return path_ + ": the recording was stopped early (Ctrl-C); it holds " +
         std::to_string(info_.num_episodes) + " episodes, " + std::to_string(info_.num_frames) +
         " frames, fewer than its config asked for";
}

SequenceSampler::SequenceSampler(const DatasetReader& reader, DatasetSplit split, int length,
                                 uint64_t seed)
    : rng_(seed) {
  int64_t total = 0;
  for (int e : reader.Episodes(split)) {
    const int windows = reader.EpisodeLength(e) - length + 1;
    if (length < 1 || windows <= 0) continue;
    total += windows;
    episodes_.push_back(e);
    cumulative_.push_back(total);
  }
  if (total == 0) {
    throw DatasetError(reader.path() + ": no episode of split '" + DatasetSplitName(split) +
                       "' has " + std::to_string(length) + " frames");
  }
}

SequenceWindow SequenceSampler::Next() {
  const int64_t total = cumulative_.back();
  int64_t k = static_cast<int64_t>(rng_.Uniform() * static_cast<double>(total));
  k = std::min(k, total - 1);
  const size_t i = std::upper_bound(cumulative_.begin(), cumulative_.end(), k) - cumulative_.begin();
  const int64_t before = i == 0 ? 0 : cumulative_[i - 1];
  return {episodes_[i], static_cast<int>(k - before)};
}

}  // namespace hmloco
