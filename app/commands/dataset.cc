// hmloco dataset: records the perception dataset (perception/dataset/dataset_format.h) with the
// scripted kinematic walk, or with a policy checkpoint driving the VecEnv. A progress bar with
// ETA on stderr; --preview DIR writes PNGs of a few frames (depth | range | mask | heightmap).
//
// Ctrl-C: the first one stops recording after the current frame, drops the unfinished episodes
// and finishes the file as complete with the episodes written so far (attribute interrupted = 1);
// a second Ctrl-C kills the process and leaves OUT.tmp marked incomplete (complete = 0), which
// readers refuse; the file is written as OUT.tmp and renamed to OUT only when finished.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/atomic_file.h"
#include "app/cli_checks.h"
#include "app/commands/command.h"
#include "app/config/yaml_document.h"
#include "app/env_factory.h"
#include "app/format.h"
#include "app/interrupt.h"
#include "app/output_guard.h"
#include "app/policy_contract.h"
#include "app/plot/image_grid.h"
#include "app/run_directory.h"
#include "envs/scene.h"
#include "perception/dataset/dataset_reader.h"
#include "perception/dataset/dataset_split.h"
#include "perception/dataset/dataset_recorder.h"
#include "perception/dataset/dataset_writer.h"
#include "perception/dataset/motion_driver.h"
#include "rl/checkpoint.h"

namespace hmloco::app {
namespace {

// A policy stepping the VecEnv; a sequence breaks where its env's episode ended.
class PolicyDriver : public MotionDriver {
 public:
  PolicyDriver(const AppConfig& config, const std::string& checkpoint, double frame_rate)
      : env_(MakeVecEnv(config)), policy_(rl::LoadPolicy(checkpoint, &info_)) {
    RequirePolicyFitsEnv(*policy_, info_.contract, checkpoint, *env_);
    RequireEveryTerrainTypeRecorded(config.env.terrain);
    steps_per_frame_ = ControlStepsPerFrame(frame_rate, env_->step_dt());
    broken_.assign(env_->num_envs(), 0);
    env_->Reset();
  }
  int num_envs() const override { return env_->num_envs(); }
  const mjModel* model() const override { return env_->model(); }
  const TerrainMap& terrain() const override { return env_->terrain(); }
  const mjData* data(int env) const override { return env_->data(env); }
  BaseKinematics Base(int env) const override {
    const RobotState& s = env_->state(env);
    return {s.base_pos_w, s.base_quat_w, s.base_lin_vel_b, s.base_ang_vel_b};
  }
  void Advance() override {
    std::fill(broken_.begin(), broken_.end(), 0);
    for (int s = 0; s < steps_per_frame_; ++s) {
      env_->Step(policy_->ActInference(env_->policy_obs()));
      for (int i = 0; i < num_envs(); ++i) {
        if (env_->dones()[i] > 0) broken_[i] = 1;
      }
    }
  }
  bool Broken(int env) const override { return broken_[env] != 0; }
  void NextSequence(int env) override {}  // the next window of the same env episode

 private:
  // The VecEnv keeps env i on one terrain column for good (TerrainCurriculum), unlike the
  // scripted walk's tile shuffle: too few envs would leave whole types out of the dataset.
  void RequireEveryTerrainTypeRecorded(const TerrainConfig& terrain) const {
    const TerrainMap& map = env_->terrain();
    if (map.is_plane()) return;
    std::vector<int> envs_on(map.num_types(), 0);  // (num_types)
    for (int i = 0; i < num_envs(); ++i) ++envs_on[env_->curriculum().column(i)];
    std::string missing;  // names of the types with a share of the envs but none on them
    int wanted = 0, covered = 0;
    for (int c = 0; c < map.num_types(); ++c) {
      if (!terrain.type_shares.empty() && terrain.type_shares[c] == 0) continue;
      ++wanted;
      if (envs_on[c] > 0) {
        ++covered;
      } else {
        missing += (missing.empty() ? "" : ", ");
        missing += TerrainTypeName(map.type_of_column(c));
      }
    }
    if (missing.empty()) return;
    throw ConfigError("env.num_envs",
                      std::to_string(num_envs()) + " envs driven by a policy cover " +
                          std::to_string(covered) + " of " +
                          std::to_string(wanted) + " terrain types (each env stays on one), so " +
                          missing + " would never be recorded: use at least " +
                          std::to_string(wanted) + " envs (a multiple records every type equally)");
  }

  rl::CheckpointInfo info_;  // before policy_: LoadPolicy fills it
  std::unique_ptr<VecEnv> env_;
  std::unique_ptr<ActorCritic> policy_;
  int steps_per_frame_ = 1;
  std::vector<char> broken_;  // (num_envs)
};

// One updating line on stderr, redrawn at most 5 times a second; a bar left unfinished (an
// error stopped the recording) ends its line, so the error's message starts on its own.
class ProgressBar {
 public:
  ~ProgressBar() {
    if (open_line_) std::fprintf(stderr, "\n");
  }
  void Update(const RecordProgress& p, bool final = false) {
    if (!final && p.seconds - last_ < 0.2) return;
    last_ = p.seconds;
    const double frac = p.target_frames > 0 ? double(p.captured) / p.target_frames : 1.0;
    const int width = 30, filled = static_cast<int>(frac * width);
    const double rate = p.seconds > 0 ? p.captured / p.seconds : 0.0;
    const double eta = rate > 0 ? (p.target_frames - p.captured) / rate : -1;
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %3.0f%% %lld/%lld frames, %d/%d episodes, %.1f frames/s, ETA %s ",
                 bar.c_str(), 100 * frac, static_cast<long long>(p.captured),
                 static_cast<long long>(p.target_frames), p.episodes, p.target_episodes, rate,
                 FormatDuration(eta).c_str());
    if (final) std::fprintf(stderr, "\n");
    open_line_ = !final;
    std::fflush(stderr);
  }

 private:
  double last_ = -1.0;
  bool open_line_ = false;
};

// PNGs of a few frames spread over the file: depth | range image | mask | heightmap.
void WritePreview(const std::string& file, const std::string& dir, int frames) {
  DatasetReader reader(file);
  const DatasetInfo& info = reader.info();
  const DatasetLayout& l = info.layout;
  std::filesystem::create_directories(dir);
  using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  SequenceBatch batch;
  const int count = std::min(frames, info.num_episodes);
  for (int k = 0; k < count; ++k) {
    const int episode = static_cast<int>(static_cast<int64_t>(k) * info.num_episodes / count);
    const int frame = reader.EpisodeLength(episode) / 2;
    reader.ReadSequence(episode, frame, 1, &batch);
    // One tile per sensor image, then the ground-truth heightmap.
    std::vector<plot::ImageTile> tiles;
    for (const ImageChannel& c : l.images) {
      plot::ImageTile& t = tiles.emplace_back();
      t.title = c.name == kDepthImage       ? "depth (m)"
                : c.name == kRangeImage     ? "LiDAR range (m)"
                : c.name == kRangeMaskImage ? "measured mask"
                                            : c.name;
      t.image = Eigen::Map<const RowMajor>(batch.Image(c.name).data(), c.rows, c.cols);
      t.vmin = 0.0;
      if (c.type == PixelType::kUint8) {
        t.colormap = &plot::Colormap::Gray();
        t.vmax = 1.0;
      }
    }
    plot::ImageTile& hm = tiles.emplace_back();
    hm.title = "heightmap GT (m)";
    hm.image = plot::HeightmapImage(Eigen::VectorXf(batch.heightmap.col(0)), l.grid.nx, l.grid.ny);
    hm.colormap = &plot::Colormap::Diverging();
    hm.symmetric = true;
    const int type = batch.terrain(0, 0), level = batch.terrain(1, 0);
    plot::ImageGridOptions options;
    options.title = "episode " + std::to_string(episode) + ", frame " + std::to_string(frame) +
                    ": " +
                    (type >= 0 && type < static_cast<int>(info.terrain_types.size())
                         ? info.terrain_types[type]
                         : std::to_string(type)) +
                    ", level " + std::to_string(level);
    options.columns = static_cast<int>(tiles.size());
    const std::string png = dir + "/frame_e" + std::to_string(episode) + "_f" +
                            std::to_string(frame) + ".png";
    plot::RenderImageGrid(tiles, options).SavePng(png);
    spdlog::info("preview: {}", png);
  }
}

struct DatasetOptions {
  ConfigOptions config;
  std::string out;
  int samples = 0;
  std::string preview;
  std::string checkpoint;
};

// With --checkpoint, the env sections the policy's contract fixes (robot, physics, observations,
// commands, heightmap grid, terminations) come from the checkpoint's own config, the rest
// (terrain, envs, sensors, recording) from the dataset config; --set still has the last word.
ConfigOptions WithThePolicysEnv(const DatasetOptions& o) {
  ConfigOptions options = o.config;
  if (o.checkpoint.empty()) return options;
  const YamlDocument trained = YamlDocument::FromString(
      rl::ReadCheckpointInfo(o.checkpoint).config_text, o.checkpoint + " (its config)");
  std::vector<std::string> sections;
  for (const char* section : {"robot", "sim", "observations", "commands", "heightmap",
                              "terminations"}) {
    const YAML::Node node = trained.root()[section];
    if (!node) continue;
    YAML::Emitter flow;
    flow << YAML::Flow << node;
    sections.push_back(std::string(section) + "=" + flow.c_str());
  }
  options.overrides.insert(options.overrides.begin(), sections.begin(), sections.end());
  return options;
}

void RunDataset(const DatasetOptions& o) {
  RequireDistinctFiles({"--out", o.out}, {{"--checkpoint", o.checkpoint}});
  AppConfig config = WithThePolicysEnv(o).Load();
  if (o.samples > 0) config.dataset.samples = o.samples;
  std::unique_ptr<MotionDriver> driver;
  try {
    if (o.checkpoint.empty()) {
      driver = std::make_unique<ScriptedDriver>(config.env, config.dataset);
    } else {
      driver = std::make_unique<PolicyDriver>(config, o.checkpoint, config.dataset.frame_rate);
    }
  } catch (const ConfigError& e) {
    RethrowWithFile(config.doc, e);
  }
  DatasetMetadata metadata =
      MakeDatasetMetadata(config.sensors, config.env, config.dataset, driver->terrain());
  metadata.config = config.doc.Dump();
  metadata.driver = o.checkpoint.empty() ? "scripted_walk" : "policy";
  metadata.checkpoint = o.checkpoint;
  if (const auto parent = std::filesystem::path(o.out).parent_path(); !parent.empty()) {
    std::filesystem::create_directories(parent);
  }
  // Said now, not hours later by pretrain-ae: the split needs episodes for validation.
  const int episodes = (config.dataset.samples + config.dataset.sequence_length - 1) /
                       config.dataset.sequence_length;
  const EpisodeSplit split = MakeEpisodeSplit(episodes, config.dataset.train_share,
                                              config.dataset.val_share, config.dataset.split_seed);
  if (split.val.empty() || split.train.empty()) {
    spdlog::warn("dataset: {} episodes ({} frames of {}) leave the {} split empty: pretrain-ae "
                 "and train-eds will refuse this file (record at least 3 episodes)",
                 episodes, config.dataset.samples, config.dataset.sequence_length,
                 split.train.empty() ? "train" : "validation");
  }
  spdlog::info("dataset: {} frames ({} envs, {} frames per episode, driver {}) -> {}",
               config.dataset.samples, driver->num_envs(), config.dataset.sequence_length,
               metadata.driver, o.out);
  // Recorded into OUT.tmp and renamed over OUT when finished: an existing OUT stays whole until
  // then, whatever stops the recording (a config error, a kill, a full disk).
  PendingFile output(o.out);
  DatasetWriter writer(output.tmp(), metadata,
                       {config.dataset.compression, config.dataset.chunk_frames});
  ProgressBar bar;
  RecordProgress last;
  RecordResult result;
  try {
    // Ctrl-C ends recording after the current frame; the episodes so far are kept.
    InterruptScope interrupt;
    result = RecordDataset(
        *driver, config.sensors, config.env.heightmap, config.dataset, config.env.threads, &writer,
        [&](const RecordProgress& p) {
          last = p;
          bar.Update(p);
        },
        &interrupt.flag());
  } catch (const ConfigError& e) {
    RethrowWithFile(config.doc, e);
  }
  bar.Update(last, true);
  writer.Finish(config.dataset.train_share, config.dataset.val_share, config.dataset.split_seed,
                result.interrupted);
  output.Commit();
  const double mib = std::filesystem::file_size(o.out) / (1024.0 * 1024.0);
  spdlog::info("{}{} episodes, {} frames in {:.1f} s ({:.1f} samples/s), {:.1f} MiB: {}",
               result.interrupted ? "interrupted: finished with " : "", result.episodes,
               result.frames, result.seconds, result.frames / std::max(result.seconds, 1e-9), mib,
               o.out);
  if (!o.preview.empty() && result.episodes > 0) {
    WritePreview(o.out, o.preview, config.dataset.preview_frames);
  }
}

}  // namespace

std::string DefaultDatasetConfigPath() {
  return ResolveRepoPath("configs/perception/dataset.yaml");
}

void AddDatasetCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("dataset", "record the perception dataset (HDF5)");
  auto o = std::make_shared<DatasetOptions>();
  AddConfigOptions(cmd, &o->config, DefaultDatasetConfigPath());
  cmd->add_option("--out", o->out, "output file (.h5)")->required();
  cmd->add_option("--samples", o->samples, "frames to record (overrides dataset.samples)")
      ->check(InRange(1, 1e9));
  cmd->add_option("--preview", o->preview, "write PNG previews of a few frames into DIR");
  cmd->add_option("--checkpoint", o->checkpoint,
                  "policy checkpoint driving the robots (default: the scripted walk)");
  cmd->callback([o]() { RunDataset(*o); });
}

}  // namespace hmloco::app
