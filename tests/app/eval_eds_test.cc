// eval-eds end to end on a tiny dataset and a tiny random EDS model: the evaluator's metrics equal
// those computed by hand from EdsInference run on each episode alone (so slots refilled with
// reset flags leak nothing between episodes), whatever the batch; a grid mismatch, a modality of
// the wrong size and a missing dataset give errors naming the files and the field; the CLI
// writes metrics.json and the PNGs and --json prints one parseable object with the keys.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands/command.h"
#include "perception/dataset/dataset_reader.h"
#include "perception/dataset/dataset_writer.h"
#include "perception/eds/eds_inference.h"
#include "perception/eds/eds_model.h"
#include "perception/eds/evaluation/eds_evaluator.h"
#include "tests/perception/builtin_layout.h"

namespace hmloco::eds {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  return (fs::temp_directory_path() /
          ("hmloco_eval_eds_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

DatasetLayout TinyLayout() { return BuiltinLayout(12, 16, 8, 20, 4, 3); }

const std::vector<int> kLengths = {7, 5, 7, 3, 6, 7};

// Episodes of kLengths with smooth random inputs; heightmaps are a step of random height at a
// random ix (so some frames have an edge band), terrain type = episode % 3.
void WriteTinyDataset(const std::string& path, const DatasetLayout& l) {
  DatasetMetadata meta;
  meta.layout = l;
  meta.sequence_length = 7;
  meta.frame_rate = 10.0;
  meta.terrain_types = {"flat", "stairs_up", "rough"};
  meta.sensors_config = "{}";
  meta.grid_resolution = 0.1;
  DatasetWriter writer(path, meta, {1, 4});
  EpisodeBuffer b;
  b.Allocate(l, 7);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (size_t e = 0; e < kLengths.size(); ++e) {
    b.Clear();
    for (int f = 0; f < kLengths[e]; ++f) {
      const int depth_size = l.Image(kDepthImage).size(), range_size = l.Image(kRangeImage).size();
      for (int i = 0; i < depth_size; ++i) b.image(kDepthImage)[f * depth_size + i] = 0.5f + u(rng);
      for (int i = 0; i < range_size; ++i) {
        b.image(kRangeImage)[f * range_size + i] = 0.3f + 2.0f * u(rng);
        b.image(kRangeMaskImage)[f * range_size + i] = u(rng) < 0.8f;
      }
      for (int i = 0; i < 15; ++i) b.state[f * 15 + i] = u(rng) - 0.5f;
      const int step_ix = static_cast<int>(u(rng) * 4);
      const float rise = 0.15f * u(rng);
      for (int iy = 0; iy < l.grid.ny; ++iy) {
        for (int ix = 0; ix < l.grid.nx; ++ix) {
          b.heightmap[f * l.grid_size() + iy * l.grid.nx + ix] =
              -0.05f + (ix >= step_ix ? rise : 0.0f) + 0.01f * u(rng);
        }
      }
      b.terrain[f * 2] = static_cast<int>(e % 3);
      b.terrain[f * 2 + 1] = 0;
      ++b.frames;
    }
    writer.AppendEpisode(b);
  }
  writer.Finish(0.5, 0.25, 3);
}

EdsConfig TinyConfig(const DatasetLayout& l) {
  EdsConfig c;
  const ImageChannel &depth = l.Image(kDepthImage), &range = l.Image(kRangeImage);
  c.depth = {.name = "depth", .raw_channels = 1, .raw_height = depth.rows,
             .raw_width = depth.cols, .downsample = 2, .input_offset = 1.0,
             .input_scale = 0.5, .conv_channels = {2, 3, 4, 4}, .latent_dim = 6};
  c.lidar = {.name = "lidar", .raw_channels = 2, .raw_height = range.rows,
             .raw_width = range.cols, .circular_width = true, .input_offset = 1.3,
             .input_scale = 1.0, .conv_channels = {2, 3, 3, 4}, .latent_dim = 5};
  c.grid.nx = l.grid.nx;
  c.grid.ny = l.grid.ny;
  c.reconstructor.fusion_dim = 8;
  c.reconstructor.gru_hidden = 7;
  c.reconstructor.gru_layers = 2;
  c.reconstructor.head_hidden = 9;
  c.height_scale = 0.1;
  return c;
}

struct Fixture {
  std::string dataset = TempPath("data.h5");
  std::string model = TempPath("model.h5");
  Fixture() {
    WriteTinyDataset(dataset, TinyLayout());
    EdsModel(TinyConfig(TinyLayout()), 11).Save(model);
  }
  ~Fixture() {
    fs::remove(dataset);
    fs::remove(model);
  }
};

// MAE, RMSE (cm) and frames of the model on the episodes, each run alone on a fresh inference.
struct HandMetrics {
  double mae_cm = 0, rmse_cm = 0;
  int64_t frames = 0;
  std::map<int, std::pair<double, int64_t>> terrain;  // type -> (abs sum, cells)
};

HandMetrics ByHand(const std::string& model_file, const std::string& dataset,
                   const std::vector<int>& episodes) {
  EdsInference inference(model_file, 1);
  DatasetReader reader(dataset);
  const EdsConfig& c = inference.config();
  double abs = 0, sq = 0;
  int64_t cells = 0;
  HandMetrics h;
  for (int e : episodes) {
    SequenceBatch s;
    reader.ReadSequence(e, 0, reader.EpisodeLength(e), &s);
    inference.ResetAll();
    for (int f = 0; f < s.length; ++f) {
      Matrix depth = s.Image(kDepthImage).col(f);
      Matrix lidar(c.lidar.raw_dim(), 1);
      lidar << s.Image(kRangeImage).col(f), s.Image(kRangeMaskImage).col(f);
      const Matrix pred = inference.Step(&depth, &lidar, Matrix(s.state.col(f)));
      const Eigen::VectorXd err =
          (pred.col(0) - s.heightmap.col(f)).cast<double>() * 100.0;
      abs += err.cwiseAbs().sum();
      sq += err.squaredNorm();
      cells += err.size();
      h.terrain[s.terrain(0, f)].first += err.cwiseAbs().sum();
      h.terrain[s.terrain(0, f)].second += err.size();
      ++h.frames;
    }
  }
  h.mae_cm = abs / cells;
  h.rmse_cm = std::sqrt(sq / cells);
  return h;
}

TEST(EvalEds, MatchesEpisodesRunAloneForAnyBatch) {
  Fixture fx;
  std::vector<int> all(kLengths.size());
  for (size_t e = 0; e < all.size(); ++e) all[e] = static_cast<int>(e);
  const HandMetrics hand = ByHand(fx.model, fx.dataset, all);
  for (int batch : {1, 4, 16}) {
    EdsEvaluationOptions o;
    o.split = "all";
    o.batch_episodes = batch;
    o.example_frames = 3;
    const EdsEvaluation r = EvaluateEds(fx.model, fx.dataset, o);
    EXPECT_EQ(r.episodes, 6) << batch;
    EXPECT_EQ(r.frames, 35) << batch;
    EXPECT_EQ(r.metrics.frames, 35) << batch;
    EXPECT_NEAR(r.metrics.mae_cm, hand.mae_cm, 1e-4 * hand.mae_cm) << batch;
    EXPECT_NEAR(r.metrics.rmse_cm, hand.rmse_cm, 1e-4 * hand.rmse_cm) << batch;
    ASSERT_EQ(r.metrics.per_terrain.size(), 3u);
    const char* names[3] = {"flat", "stairs_up", "rough"};
    for (int t = 0; t < 3; ++t) {
      EXPECT_EQ(r.metrics.per_terrain[t].name, names[t]);
      EXPECT_NEAR(r.metrics.per_terrain[t].mae_cm,
                  hand.terrain.at(t).first / hand.terrain.at(t).second, 1e-3);
    }
    // Time bins: frames 0..4 in [0, 0.5), 5..6 in [0.5, 1) at 10 Hz.
    EXPECT_EQ(r.metrics.by_time[0].frames, 5 * 5 + 3);
    EXPECT_EQ(r.metrics.by_time[1].frames, 35 - 28);
    // Examples: 3 distinct episodes, largest edge share first, each with its frame's MAE.
    ASSERT_EQ(r.examples.size(), 3u);
    EXPECT_GE(r.examples[0].edge_share, r.examples[1].edge_share);
    EXPECT_GE(r.examples[1].edge_share, r.examples[2].edge_share);
    EXPECT_NE(r.examples[0].episode, r.examples[1].episode);
    EXPECT_NE(r.examples[1].episode, r.examples[2].episode);
    EXPECT_NEAR(r.examples[0].mae_cm,
                100.0 * (r.examples[0].pred - r.examples[0].target).cwiseAbs().mean(), 1e-4);
  }

  // The test split alone.
  DatasetReader reader(fx.dataset);
  const std::vector<int> test = reader.Episodes(DatasetSplit::kTest);
  ASSERT_FALSE(test.empty());
  const EdsEvaluation r = EvaluateEds(fx.model, fx.dataset, {});
  EXPECT_EQ(r.split, "test");
  EXPECT_EQ(r.episodes, static_cast<int>(test.size()));
  EXPECT_NEAR(r.metrics.mae_cm, ByHand(fx.model, fx.dataset, test).mae_cm, 1e-3);
}

std::string ErrorOf(const std::string& model, const std::string& dataset,
                    const std::string& split = "test") {
  try {
    EdsEvaluationOptions o;
    o.split = split;
    EvaluateEds(model, dataset, o);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(EvalEds, MismatchesNameTheFilesAndTheField) {
  Fixture fx;
  // Grid: a 5 x 3 model on the 4 x 3 dataset.
  DatasetLayout wide = TinyLayout();
  wide.grid.nx = 5;
  const std::string wide_model = TempPath("wide.h5");
  EdsModel(TinyConfig(wide), 1).Save(wide_model);
  std::string error = ErrorOf(wide_model, fx.dataset);
  EXPECT_NE(error.find(wide_model), std::string::npos) << error;
  EXPECT_NE(error.find(fx.dataset), std::string::npos) << error;
  EXPECT_NE(error.find("grid_nx"), std::string::npos) << error;
  EXPECT_NE(error.find("5 x 3"), std::string::npos) << error;

  // Depth images of another size.
  DatasetLayout big = TinyLayout();
  big.images[big.ImageIndex(kDepthImage)].rows = 16;
  const std::string big_model = TempPath("big.h5");
  EdsModel(TinyConfig(big), 1).Save(big_model);
  error = ErrorOf(big_model, fx.dataset);
  EXPECT_NE(error.find(big_model), std::string::npos) << error;
  EXPECT_NE(error.find(fx.dataset), std::string::npos) << error;
  EXPECT_NE(error.find("'depth'"), std::string::npos) << error;
  EXPECT_NE(error.find("raw_height"), std::string::npos) << error;

  // A dataset without the LiDAR range images.
  const std::string no_range = TempPath("no_range.h5");
  WriteTinyDataset(no_range, TinyLayout());
  H5::H5File(no_range, H5F_ACC_RDWR).unlink("range");
  error = ErrorOf(fx.model, no_range);
  EXPECT_NE(error.find(no_range), std::string::npos) << error;
  EXPECT_NE(error.find("'range'"), std::string::npos) << error;

  error = ErrorOf(fx.model, fx.dataset, "everything");
  EXPECT_NE(error.find("everything"), std::string::npos) << error;
  for (const std::string& f : {wide_model, big_model, no_range}) fs::remove(f);
}

// Runs `hmloco eval-eds ARGS` in process; returns stdout.
std::string RunCli(const std::vector<std::string>& args) {
  CLI::App app;
  app::AddEvalEdsCommand(app);
  std::vector<std::string> argv_s = {"hmloco", "eval-eds"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  std::ostringstream out;
  std::streambuf* old = std::cout.rdbuf(out.rdbuf());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  return out.str();
}

TEST(EvalEds, CliWritesFilesAndJson) {
  Fixture fx;
  const std::string dir = TempPath("out");
  fs::remove_all(dir);
  const std::string printed =
      RunCli({"--model", fx.model, "--dataset", fx.dataset, "--split", "all", "--out", dir,
              "--json", "--batch", "3"});
  const nlohmann::json j = nlohmann::json::parse(printed);  // the whole of stdout
  for (const char* key : {"mae_cm", "rmse_cm", "p95_cm", "within_1cm", "within_2cm",
                          "within_5cm", "edge_mae_cm", "per_terrain_mae_cm", "mae_by_time_cm",
                          "frames", "episodes", "model", "dataset", "split"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["frames"], 35);
  EXPECT_EQ(j["episodes"], 6);
  EXPECT_EQ(j["split"], "all");
  EXPECT_EQ(j["model"], fx.model);
  EXPECT_TRUE(j["per_terrain_mae_cm"].contains("stairs_up"));
  ASSERT_EQ(j["mae_by_time_cm"].size(), 5u);
  EXPECT_EQ(j["mae_by_time_cm"][0]["t_min"], 0.0);
  EXPECT_EQ(j["mae_by_time_cm"][0]["t_max"], 0.5);
  EXPECT_TRUE(j["mae_by_time_cm"][4]["t_max"].is_null());  // open-ended
  EXPECT_NEAR(j["mae_cm"].get<double>(), ByHand(fx.model, fx.dataset, {0, 1, 2, 3, 4, 5}).mae_cm,
              1e-3);
  EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir + "/metrics.json")), j);
  EXPECT_GT(fs::file_size(dir + "/error_map.png"), 100u);
  EXPECT_GT(fs::file_size(dir + "/examples.png"), 100u);

  // Without --json: the table, and the default output directory beside the model.
  const std::string table = RunCli({"--model", fx.model, "--dataset", fx.dataset});
  EXPECT_NE(table.find("MAE (cm)"), std::string::npos) << table;
  EXPECT_NE(table.find("edge-band MAE"), std::string::npos) << table;
  const fs::path default_dir = fs::path(fx.model).parent_path() /
                               (fs::path(fx.model).stem().string() + "_eval");
  EXPECT_TRUE(fs::exists(default_dir / "metrics.json"));
  fs::remove_all(dir);
  fs::remove_all(default_dir);
}

}  // namespace
}  // namespace hmloco::eds
