#include "perception/eds/evaluation/eds_evaluator.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>

#include "perception/dataset/state_features.h"
#include "perception/eds/eds_inference.h"
#include "perception/eds/modality_images.h"

namespace hmloco::eds {
namespace {

constexpr int kChunkFrames = 32;  // frames read per slot at a time (bounded memory)

std::string Size(int a, int b) { return std::to_string(a) + " x " + std::to_string(b); }

// A used modality's input against the dataset's images (modality_images.h): each of its
// raw_channels images present, of the encoder's size.
void CheckModality(const ModalityConfig& m, const std::string& encoder, const DatasetLayout& l,
                   const std::string& model_file, const std::string& dataset_file) {
  const std::vector<std::string>& images = ModalityImages(m.name);
  if (m.raw_channels > static_cast<int>(images.size())) {
    throw std::runtime_error(model_file + ": " + encoder + " expects " +
                             std::to_string(m.raw_channels) + " channels, the " + m.name +
                             " input has at most " + std::to_string(images.size()));
  }
  for (int ch = 0; ch < m.raw_channels; ++ch) {
    const std::string& name = images[ch];
    const int i = l.ImageIndex(name);
    if (i < 0) {
      throw std::runtime_error(model_file + ": the model uses " + m.name + " (" + encoder +
                               ") but dataset " + dataset_file + " has no '" + name +
                               "' images");
    }
    const ImageChannel& image = l.images[i];
    if (m.raw_height != image.rows || m.raw_width != image.cols) {
      throw std::runtime_error(model_file + ": " + encoder + " expects " +
                               std::to_string(m.raw_channels) + " x " +
                               Size(m.raw_height, m.raw_width) +
                               " images (raw_channels x raw_height x raw_width), dataset " +
                               dataset_file + ": dataset '" + name + "' has " +
                               Size(image.rows, image.cols) + " per frame");
    }
  }
}

// Column `frame` of the modality's images, stacked channel by channel into `out`.
void StackFrame(const ModalityConfig& m, const SequenceBatch& batch, int frame,
                Eigen::Ref<Eigen::VectorXf> out) {
  const std::vector<std::string>& images = ModalityImages(m.name);
  const Eigen::Index hw = static_cast<Eigen::Index>(m.raw_height) * m.raw_width;
  for (int ch = 0; ch < m.raw_channels; ++ch) {
    out.segment(ch * hw, hw) = batch.Image(images[ch]).col(frame);
  }
}

struct Slot {
  int episode = -1;  // -1: idle
  int length = 0, frame = 0;
  int chunk_start = 0;  // first frame held in data
  SequenceBatch data;
};

}  // namespace

std::vector<int> SplitEpisodes(const DatasetReader& reader, const std::string& split) {
  if (split == "train") return reader.Episodes(DatasetSplit::kTrain);
  if (split == "val") return reader.Episodes(DatasetSplit::kVal);
  if (split == "test") return reader.Episodes(DatasetSplit::kTest);
  if (split == "all") {
    std::vector<int> all(reader.info().num_episodes);
    for (int e = 0; e < reader.info().num_episodes; ++e) all[e] = e;
    return all;
  }
  throw std::invalid_argument("split '" + split + "': expected train, val, test or all");
}

void CheckModelMatchesDataset(const EdsConfig& c, const std::string& model_file,
                              const DatasetReader& reader) {
  const DatasetLayout& l = reader.info().layout;
  const std::string& data = reader.path();
  if (c.grid.nx != l.grid.nx || c.grid.ny != l.grid.ny) {
    throw std::runtime_error(model_file + ": grid_nx x grid_ny " + Size(c.grid.nx, c.grid.ny) +
                             " differs from dataset " + data + ": heightmap grid_nx x grid_ny " +
                             Size(l.grid.nx, l.grid.ny));
  }
  if (c.state_dim != kDatasetStateDim) {
    throw std::runtime_error(model_file + ": state_dim " + std::to_string(c.state_dim) +
                             ", dataset " + data + ": dataset 'state' has " +
                             std::to_string(kDatasetStateDim) + " features");
  }
  if (c.use_depth) CheckModality(c.depth, "depth_encoder", l, model_file, data);
  if (c.use_lidar) CheckModality(c.lidar, "lidar_encoder", l, model_file, data);
}

EdsEvaluation EvaluateEds(const std::string& model_file, const std::string& dataset_file,
                          const EdsEvaluationOptions& options) {
  std::unique_ptr<EdsModel> model = EdsModel::Load(model_file);
  DatasetReader reader(dataset_file);
  return EvaluateEds(std::move(model), model_file, reader, options);
}

EdsEvaluation EvaluateEds(std::unique_ptr<EdsModel> model, const std::string& model_name,
                          DatasetReader& reader, const EdsEvaluationOptions& options) {
  const EdsConfig config = model->config();
  CheckModelMatchesDataset(config, model_name, reader);
  const DatasetInfo& info = reader.info();
  if (!(info.frame_rate > 0.0)) {
    throw std::runtime_error(reader.path() + ": attribute frame_rate is " +
                             std::to_string(info.frame_rate) + ", expected > 0");
  }
  const std::vector<int> episodes = SplitEpisodes(reader, options.split);

  EdsEvaluation result;
  result.model = model_name;
  result.dataset = reader.path();
  result.split = options.split;
  result.grid.nx = config.grid.nx;
  result.grid.ny = config.grid.ny;
  result.frame_rate = info.frame_rate;
  result.terrain_names = info.terrain_types;
  HeightmapMetricsOptions mo;
  mo.grid.nx = config.grid.nx;
  mo.grid.ny = config.grid.ny;
  mo.edge_threshold = options.edge_threshold;
  mo.time_bin_edges = options.time_bin_edges;
  mo.terrain_names = info.terrain_types;
  HeightmapMetrics metrics(mo);

  const int num_slots =
      std::clamp(options.batch_episodes, 1, std::max(1, static_cast<int>(episodes.size())));
  EdsInference inference(std::move(model), num_slots);
  const int lidar_rows = config.lidar.raw_dim();
  Matrix depth, lidar, state;  // (raw_dim x slots), (15 x slots): this step's inputs
  if (config.use_depth) depth.setZero(config.depth.raw_dim(), num_slots);
  if (config.use_lidar) lidar.setZero(lidar_rows, num_slots);
  state.setZero(config.state_dim, num_slots);
  std::vector<uint8_t> reset(num_slots, 0);
  std::vector<Slot> slots(num_slots);

  size_t next = 0;
  auto read_chunk = [&](Slot& s) {
    s.chunk_start = s.frame;
    reader.ReadSequence(s.episode, s.frame, std::min(kChunkFrames, s.length - s.frame), &s.data);
  };
  auto start_next = [&](Slot& s) {
    s.episode = -1;
    while (next < episodes.size() && s.episode < 0) {
      const int e = episodes[next++];
      const int length = reader.EpisodeLength(e);
      if (length <= 0) continue;
      s.episode = e;
      s.length = length;
      s.frame = 0;
      read_chunk(s);
      ++result.episodes;
    }
  };
  for (Slot& s : slots) start_next(s);

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<EdsExampleFrame>& examples = result.examples;
  const int max_examples = std::max(0, options.example_frames);
  while (std::any_of(slots.begin(), slots.end(), [](const Slot& s) { return s.episode >= 0; })) {
    for (int b = 0; b < num_slots; ++b) {
      Slot& s = slots[b];
      reset[b] = s.episode >= 0 && s.frame == 0;
      if (s.episode < 0) continue;  // idle at the tail: last inputs stay, output ignored
      const int c = s.frame - s.chunk_start;
      if (config.use_depth) StackFrame(config.depth, s.data, c, depth.col(b));
      if (config.use_lidar) StackFrame(config.lidar, s.data, c, lidar.col(b));
      state.col(b) = s.data.state.col(c);
    }
    const Matrix& pred = inference.Step(config.use_depth ? &depth : nullptr,
                                        config.use_lidar ? &lidar : nullptr, state, reset);
    for (int b = 0; b < num_slots; ++b) {
      Slot& s = slots[b];
      if (s.episode < 0) continue;
      const int c = s.frame - s.chunk_start;
      const auto target = s.data.heightmap.col(c);
      const int terrain = s.data.terrain(0, c);
      const double time_s = s.frame / info.frame_rate;
      metrics.Add(pred.col(b), target, terrain, time_s);
      ++result.frames;

      if (max_examples > 0) {
        const std::vector<uint8_t> band =
            HeightmapMetrics::EdgeBand(target, config.grid.nx, config.grid.ny,
                                       options.edge_threshold);
        const double share = std::count(band.begin(), band.end(), 1) /
                             static_cast<double>(band.size());
        // One per episode: replace the episode's kept frame, or the weakest when full.
        auto same = std::find_if(examples.begin(), examples.end(),
                                 [&](const EdsExampleFrame& x) { return x.episode == s.episode; });
        auto weakest = std::min_element(
            examples.begin(), examples.end(),
            [](const EdsExampleFrame& a, const EdsExampleFrame& x) {
              return a.edge_share < x.edge_share;
            });
        EdsExampleFrame* slot = nullptr;
        if (same != examples.end()) {
          if (share > same->edge_share) slot = &*same;
        } else if (static_cast<int>(examples.size()) < max_examples) {
          slot = &examples.emplace_back();
        } else if (share > weakest->edge_share) {
          slot = &*weakest;
        }
        if (slot != nullptr) {
          slot->episode = s.episode;
          slot->frame = s.frame;
          slot->terrain_type = terrain;
          slot->time_s = time_s;
          slot->edge_share = share;
          slot->mae_cm = 100.0 * (pred.col(b) - target).cwiseAbs().cast<double>().mean();
          slot->pred = pred.col(b);
          slot->target = target;
        }
      }

      if (++s.frame == s.length) {
        start_next(s);
      } else if (s.frame - s.chunk_start == s.data.length) {
        read_chunk(s);
      }
    }
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::stable_sort(examples.begin(), examples.end(),
                   [](const EdsExampleFrame& a, const EdsExampleFrame& b) {
                     return a.edge_share > b.edge_share;
                   });
  result.metrics = metrics.Summary();
  return result;
}

}  // namespace hmloco::eds
