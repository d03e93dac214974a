#include "perception/dataset/dataset_writer.h"

#include <H5Cpp.h>

#include <algorithm>
#include <stdexcept>

#include "perception/dataset/dataset_format.h"
#include "policy/nn/hdf5_attributes.h"
#include "policy/nn/hdf5_error.h"

namespace hmloco {

struct DatasetWriter::Impl {
  explicit Impl(const std::string& path) : file(path, H5F_ACC_TRUNC) {}
  H5::H5File file;
  std::vector<H5::DataSet> images;  // (layout.images)
  H5::DataSet state, heightmap, terrain, episode, frame;
};

namespace {

// An extendible (N, dims...) dataset starting empty, chunked along N and deflated.
H5::DataSet CreateExtendible(H5::H5File& file, const std::string& name, const H5::DataType& type,
                             const std::vector<hsize_t>& frame_dims, int chunk_frames,
                             int compression) {
  std::vector<hsize_t> dims = {0}, max_dims = {H5S_UNLIMITED}, chunk = {hsize_t(chunk_frames)};
  for (hsize_t d : frame_dims) {
    dims.push_back(d);
    max_dims.push_back(d);
    chunk.push_back(d);
  }
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data(), max_dims.data());
  H5::DSetCreatPropList props;
  props.setChunk(static_cast<int>(chunk.size()), chunk.data());
  if (compression > 0) {
    props.setShuffle();
    props.setDeflate(compression);
  }
  return file.createDataSet(name, type, space, props);
}

// Extends ds by `frames` rows after `start` and writes data (frames x frame_dims) there.
void AppendRows(H5::DataSet& ds, int64_t start, int frames, const void* data,
                const H5::DataType& mem_type) {
  H5::DataSpace space = ds.getSpace();
  const int rank = space.getSimpleExtentNdims();
  std::vector<hsize_t> dims(rank);
  space.getSimpleExtentDims(dims.data());
  dims[0] = static_cast<hsize_t>(start + frames);
  ds.extend(dims.data());
  H5::DataSpace file_space = ds.getSpace();
  std::vector<hsize_t> offset(rank, 0), count = dims;
  offset[0] = static_cast<hsize_t>(start);
  count[0] = static_cast<hsize_t>(frames);
  file_space.selectHyperslab(H5S_SELECT_SET, count.data(), offset.data());
  H5::DataSpace mem_space(rank, count.data());
  ds.write(data, mem_type, mem_space, file_space);
}

void WriteIds(H5::Group& group, const std::string& name, const std::vector<int>& ids) {
  const hsize_t dims[1] = {ids.size()};
  H5::DataSpace space(1, dims);
  H5::DataSet ds = group.createDataSet(name, H5::PredType::STD_I32LE, space);
  if (!ids.empty()) ds.write(ids.data(), H5::PredType::NATIVE_INT);
}

}  // namespace

DatasetWriter::DatasetWriter(const std::string& path, const DatasetMetadata& metadata,
                             const DatasetWriteOptions& options)
    : path_(path), metadata_(metadata) {
  if (options.chunk_frames < 1) throw std::runtime_error(path + ": chunk_frames must be >= 1");
  try {
    nn::CaptureHdf5Errors();
    impl_ = std::make_unique<Impl>(path);
    H5::H5File& f = impl_->file;
    const DatasetLayout& l = metadata.layout;
    const int cf = options.chunk_frames, small = std::max(options.chunk_frames, 256);
    const int level = options.compression;
    const auto f32 = H5::PredType::IEEE_F32LE;
    const auto i32 = H5::PredType::STD_I32LE;
    const auto u8 = H5::PredType::STD_U8LE;
    for (const ImageChannel& c : l.images) {
      const H5::DataType& type = c.type == PixelType::kUint8 ? u8 : f32;
      impl_->images.push_back(
          CreateExtendible(f, c.name, type, {hsize_t(c.rows), hsize_t(c.cols)}, cf, level));
    }
    impl_->state = CreateExtendible(f, "state", f32, {kDatasetStateDim}, small, level);
    impl_->heightmap = CreateExtendible(f, "heightmap", f32,
                                        {hsize_t(l.grid.ny), hsize_t(l.grid.nx)}, small, level);
    impl_->terrain = CreateExtendible(f, "terrain", i32, {2}, small, level);
    impl_->episode = CreateExtendible(f, "episode", i32, {}, small, level);
    impl_->frame = CreateExtendible(f, "frame", i32, {}, small, level);

    WriteStringAttribute(f, "format", kDatasetFormat);
    WriteIntAttribute(f, "format_version", kDatasetFormatVersion);
    WriteIntAttribute(f, "complete", 0);
    WriteIntAttribute(f, "interrupted", 0);
    WriteIntAttribute(f, "num_episodes", 0);
    WriteIntAttribute(f, "num_frames", 0);
    WriteDatasetMetadata(f, metadata);
    f.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {
    const std::string reason = nn::Hdf5FailureText(e);
    CloseQuietly();
    throw std::runtime_error(path + ": cannot create the dataset file (" + reason + ")");
  }
}

DatasetWriter::~DatasetWriter() { CloseQuietly(); }

// Closes every object explicitly (a failing close throws here instead of printing from the
// destructors); the file's complete attribute stays 0.
void DatasetWriter::CloseQuietly() {
  if (!impl_) return;
  std::vector<H5::DataSet*> datasets = {&impl_->state, &impl_->heightmap, &impl_->terrain,
                                         &impl_->episode, &impl_->frame};
  for (H5::DataSet& ds : impl_->images) datasets.push_back(&ds);
  for (H5::DataSet* ds : datasets) {
    try {
      ds->close();
    } catch (const H5::Exception&) {
    }
  }
  try {
    impl_->file.close();
  } catch (const H5::Exception&) {
    // Never closed twice (hdf5_error.h): its objects are left as they are, on purpose.
    static_cast<void>(impl_.release());
    nn::NoteAbandonedHdf5File();
    return;
  }
  impl_.reset();
}

int DatasetWriter::AppendEpisode(const EpisodeBuffer& e) {
  if (!impl_) throw std::runtime_error(path_ + ": AppendEpisode after Finish or a failed write");
  const DatasetLayout& l = metadata_.layout;
  if (e.layout.images != l.images || e.layout.grid != l.grid) {
    throw std::runtime_error(path_ + ": episode layout differs from the file's");
  }
  const int n = e.frames;
  const int id = num_episodes_;
  if (static_cast<int>(ids_.size()) < n) ids_.resize(n);
  try {
    // Images are float in memory; HDF5 converts a mask's 0 / 1 to the file's uint8.
    for (size_t i = 0; i < impl_->images.size(); ++i) {
      AppendRows(impl_->images[i], num_frames_, n, e.images[i].data(),
                 H5::PredType::NATIVE_FLOAT);
    }
    AppendRows(impl_->state, num_frames_, n, e.state.data(), H5::PredType::NATIVE_FLOAT);
    AppendRows(impl_->heightmap, num_frames_, n, e.heightmap.data(), H5::PredType::NATIVE_FLOAT);
    AppendRows(impl_->terrain, num_frames_, n, e.terrain.data(), H5::PredType::NATIVE_INT32);
    std::fill(ids_.begin(), ids_.begin() + n, id);
    AppendRows(impl_->episode, num_frames_, n, ids_.data(), H5::PredType::NATIVE_INT32);
    for (int k = 0; k < n; ++k) ids_[k] = k;
    AppendRows(impl_->frame, num_frames_, n, ids_.data(), H5::PredType::NATIVE_INT32);
  } catch (const H5::Exception& ex) {
    const std::string reason = nn::Hdf5FailureText(ex);
    CloseQuietly();  // a failed write leaves nothing worth finishing
    throw std::runtime_error(path_ + ": writing episode " + std::to_string(id) + " failed (" +
                             reason + ")");
  }
  ++num_episodes_;
  num_frames_ += n;
  return id;
}

void DatasetWriter::Finish(double train_share, double val_share, uint64_t split_seed,
                           bool interrupted) {
  if (!impl_) throw std::runtime_error(path_ + ": Finish called twice");
  try {
    H5::H5File& f = impl_->file;
    const EpisodeSplit split = MakeEpisodeSplit(num_episodes_, train_share, val_share, split_seed);
    H5::Group g = f.createGroup("split");
    WriteIds(g, "train", split.train);
    WriteIds(g, "val", split.val);
    WriteIds(g, "test", split.test);
    WriteIntAttribute(f, "num_episodes", num_episodes_);
    WriteIntAttribute(f, "num_frames", num_frames_);
    WriteIntAttribute(f, "interrupted", interrupted ? 1 : 0);
    WriteIntAttribute(f, "split_seed", static_cast<int64_t>(split_seed));
    WriteDoubleAttribute(f, "train_share", train_share);
    WriteDoubleAttribute(f, "val_share", val_share);
    // Everything else reaches the disk before the file says it is complete.
    f.flush(H5F_SCOPE_GLOBAL);
    WriteIntAttribute(f, "complete", 1);
    f.flush(H5F_SCOPE_GLOBAL);
    f.close();
  } catch (const H5::Exception& e) {
    const std::string reason = nn::Hdf5FailureText(e);
    CloseQuietly();
    throw std::runtime_error(path_ + ": finishing the dataset failed (" + reason + ")");
  }
  impl_.reset();
}

}  // namespace hmloco
