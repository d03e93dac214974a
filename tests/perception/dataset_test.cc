// The perception dataset: HDF5 round trip with exact values, the split by episode, refusal of
// incomplete / wrong-version / damaged files, the window sampler, the scripted walk against its
// commanded path, and a tiny recording's shapes and state fields.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "envs/scene.h"
#include "perception/dataset/dataset_format.h"
#include "perception/dataset/dataset_reader.h"
#include "perception/dataset/dataset_recorder.h"
#include "perception/dataset/dataset_split.h"
#include "perception/dataset/dataset_writer.h"
#include "policy/nn/hdf5_attributes.h"
#include "perception/dataset/motion_driver.h"
#include "perception/dataset/scripted_walk.h"
#include "perception/dataset/state_features.h"
#include "tests/envs/env_test_config.h"
#include "tests/perception/builtin_layout.h"
#include "tests/test_support.h"

namespace hmloco {
namespace {

std::string TempFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("hmloco_dataset_test_" + std::to_string(getpid()) + "_" + name))
      .string();
}

DatasetLayout SmallLayout() { return BuiltinLayout(3, 4, 2, 5, 3, 2); }

DatasetMetadata SmallMetadata() {
  DatasetMetadata m;
  m.layout = SmallLayout();
  m.sequence_length = 7;
  m.terrain_types = {"flat", "stairs_up"};
  m.terrain_levels = 3;
  m.sensors_config = "{}";
  m.grid_resolution = 0.1;
  return m;
}

// Value of element i of array `a` of frame `f` of episode `e`: unique and exactly representable.
float Value(int a, int e, int f, int i) { return a * 100000.0f + e * 1000.0f + f * 10.0f + i * 0.25f; }

void FillEpisode(int e, int frames, EpisodeBuffer* b) {
  const DatasetLayout& l = b->layout;
  b->Clear();
  for (int f = 0; f < frames; ++f) {
    const int depth_size = l.Image(kDepthImage).size(), range_size = l.Image(kRangeImage).size();
    for (int i = 0; i < depth_size; ++i) b->image(kDepthImage)[f * depth_size + i] = Value(0, e, f, i);
    for (int i = 0; i < range_size; ++i) {
      b->image(kRangeImage)[f * range_size + i] = Value(1, e, f, i);
      b->image(kRangeMaskImage)[f * range_size + i] = static_cast<float>((e + f + i) % 2);
    }
    for (int i = 0; i < 15; ++i) b->state[f * 15 + i] = Value(2, e, f, i);
    for (int i = 0; i < l.grid_size(); ++i) b->heightmap[f * l.grid_size() + i] = Value(3, e, f, i);
    b->terrain[f * 2] = e % 2;
    b->terrain[f * 2 + 1] = f % 3;
    ++b->frames;
  }
}

// Episodes of lengths 5, 7, 3, 7, ... written and finished.
void WriteSmallFile(const std::string& path, const std::vector<int>& lengths) {
  DatasetWriter writer(path, SmallMetadata(), {1, 2});
  EpisodeBuffer b;
  b.Allocate(SmallLayout(), 7);
  for (size_t e = 0; e < lengths.size(); ++e) {
    FillEpisode(static_cast<int>(e), lengths[e], &b);
    EXPECT_EQ(writer.AppendEpisode(b), static_cast<int>(e));
  }
  writer.Finish(0.7, 0.15, 5);
}

std::string ErrorOf(const std::string& path) {
  try {
    DatasetReader reader(path);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

TEST(DatasetFile, RoundTripReturnsTheWrittenFramesInOrder) {
  const std::string path = TempFile("roundtrip.h5");
  const std::vector<int> lengths = {5, 7, 3, 7};
  WriteSmallFile(path, lengths);
  DatasetReader reader(path);
  const DatasetInfo& info = reader.info();
  EXPECT_EQ(info.num_episodes, 4);
  EXPECT_EQ(info.num_frames, 22);
  EXPECT_EQ(info.layout.images, SmallLayout().images);  // names, sizes and pixel types
  EXPECT_EQ(info.layout.grid.nx, 3);
  EXPECT_EQ(info.layout.grid.ny, 2);
  EXPECT_EQ(info.frame_rate, 10.0);
  EXPECT_EQ(info.sequence_length, 7);
  EXPECT_EQ(info.terrain_types, (std::vector<std::string>{"flat", "stairs_up"}));
  EXPECT_FALSE(info.interrupted);
  for (int e = 0; e < 4; ++e) EXPECT_EQ(reader.EpisodeLength(e), lengths[e]);
  EXPECT_EQ(reader.EpisodeFirstRow(2), 12);

  SequenceBatch batch;
  for (int e = 0; e < 4; ++e) {
    for (int start = 0; start + 2 <= lengths[e]; ++start) {
      const int len = std::min(3, lengths[e] - start);
      reader.ReadSequence(e, start, len, &batch);
      ASSERT_EQ(batch.length, len);
      ASSERT_EQ(batch.Image(kDepthImage).rows(), 12);
      ASSERT_EQ(batch.heightmap.rows(), 6);
      for (int t = 0; t < len; ++t) {
        const int f = start + t;
        for (int i = 0; i < 12; ++i) ASSERT_EQ(batch.Image(kDepthImage)(i, t), Value(0, e, f, i));
        for (int i = 0; i < 10; ++i) {
          ASSERT_EQ(batch.Image(kRangeImage)(i, t), Value(1, e, f, i));
          ASSERT_EQ(batch.Image(kRangeMaskImage)(i, t), static_cast<float>((e + f + i) % 2));
        }
        for (int i = 0; i < 15; ++i) ASSERT_EQ(batch.state(i, t), Value(2, e, f, i));
        for (int i = 0; i < 6; ++i) ASSERT_EQ(batch.heightmap(i, t), Value(3, e, f, i));
        ASSERT_EQ(batch.terrain(0, t), e % 2);
        ASSERT_EQ(batch.terrain(1, t), f % 3);
      }
    }
  }
  EXPECT_THROW(reader.ReadSequence(2, 1, 3, &batch), DatasetError);  // past the episode's end
  EXPECT_THROW(reader.ReadSequence(4, 0, 1, &batch), DatasetError);

  // The raw file: names, shapes, ids and attributes as documented.
  H5::H5File f(path, H5F_ACC_RDONLY);
  const std::map<std::string, std::vector<hsize_t>> shapes = {
      {"depth", {22, 3, 4}},  {"range", {22, 2, 5}}, {"range_mask", {22, 2, 5}},
      {"state", {22, 15}},    {"heightmap", {22, 2, 3}}, {"terrain", {22, 2}},
      {"episode", {22}},      {"frame", {22}}};
  for (const auto& [name, dims] : shapes) {
    H5::DataSpace space = f.openDataSet(name).getSpace();
    std::vector<hsize_t> got(space.getSimpleExtentNdims());
    space.getSimpleExtentDims(got.data());
    EXPECT_EQ(got, dims) << name;
  }
  std::vector<int> episode(22), frame(22);
  f.openDataSet("episode").read(episode.data(), H5::PredType::NATIVE_INT);
  f.openDataSet("frame").read(frame.data(), H5::PredType::NATIVE_INT);
  EXPECT_EQ(episode[12], 2);
  EXPECT_EQ(frame[12], 0);
  EXPECT_EQ(frame[21], 6);
  EXPECT_EQ(f.openDataSet("range_mask").getDataType().getSize(), 1u);
  EXPECT_EQ(ReadIntAttribute(f, "complete", path), 1);
  EXPECT_EQ(ReadIntAttribute(f, "format_version", path), kDatasetFormatVersion);
  EXPECT_EQ(ReadIntAttribute(f, "depth_noise_applied", path), 0);
  EXPECT_EQ(ReadIntAttribute(f, "lidar_noise_applied", path), 1);
  EXPECT_EQ(ReadIntAttribute(f, "num_frames", path), 22);
  EXPECT_DOUBLE_EQ(ReadDoubleAttribute(f, "grid_resolution", path), 0.1);
  f.close();
  std::filesystem::remove(path);
}

TEST(DatasetFile, NonFiniteFrameIsAnErrorNamingFieldEpisodeAndFrame) {
  const std::string path = TempFile("nonfinite.h5");
  {
    DatasetWriter writer(path, SmallMetadata(), {1, 2});
    EpisodeBuffer b;
    b.Allocate(SmallLayout(), 7);
    FillEpisode(0, 5, &b);
    writer.AppendEpisode(b);
    FillEpisode(1, 5, &b);
    b.heightmap[3 * SmallLayout().grid_size() + 4] = std::numeric_limits<float>::quiet_NaN();
    writer.AppendEpisode(b);
    writer.Finish(0.7, 0.15, 5);
  }
  DatasetReader reader(path);
  SequenceBatch batch;
  EXPECT_NO_THROW(reader.ReadSequence(0, 0, 5, &batch));
  EXPECT_NO_THROW(reader.ReadSequence(1, 0, 3, &batch));  // frames 0..2 are clean
  try {
    reader.ReadSequence(1, 1, 4, &batch);
    ADD_FAILURE() << "the NaN frame was read";
  } catch (const DatasetError& e) {
    const std::string what = e.what();
    for (const char* part : {"nonfinite.h5", "heightmap", "episode 1", "frame 3", "NaN"}) {
      EXPECT_NE(what.find(part), std::string::npos) << what << " lacks " << part;
    }
  }
  EXPECT_TRUE(reader.InterruptionNote().empty());
  std::filesystem::remove(path);
}

TEST(DatasetFile, InterruptedRecordingTellsItsConsumers) {
  const std::string path = TempFile("interrupted.h5");
  {
    DatasetWriter writer(path, SmallMetadata(), {1, 2});
    EpisodeBuffer b;
    b.Allocate(SmallLayout(), 7);
    FillEpisode(0, 5, &b);
    writer.AppendEpisode(b);
    writer.Finish(0.7, 0.15, 5, /*interrupted=*/true);
  }
  DatasetReader reader(path);
  const std::string note = reader.InterruptionNote();
  EXPECT_NE(note.find("interrupted.h5"), std::string::npos) << note;
  EXPECT_NE(note.find("stopped early"), std::string::npos) << note;
  EXPECT_NE(note.find("1 episodes, 5 frames"), std::string::npos) << note;
  std::filesystem::remove(path);
}

TEST(DatasetSplit, ByEpisodeDisjointCoveringSeeded) {
  const EpisodeSplit s = MakeEpisodeSplit(20, 0.7, 0.15, 3);
  EXPECT_EQ(s.train.size(), 14u);
  EXPECT_EQ(s.val.size(), 3u);
  EXPECT_EQ(s.test.size(), 3u);
  std::set<int> all;
  for (const auto* v : {&s.train, &s.val, &s.test}) all.insert(v->begin(), v->end());
  EXPECT_EQ(all.size(), 20u);  // disjoint and covering 0..19
  EXPECT_EQ(*all.begin(), 0);
  EXPECT_EQ(*all.rbegin(), 19);
  EXPECT_EQ(MakeEpisodeSplit(20, 0.7, 0.15, 3).val, s.val);
  EXPECT_NE(MakeEpisodeSplit(20, 0.7, 0.15, 4).train, s.train);
  const EpisodeSplit small = MakeEpisodeSplit(3, 0.7, 0.15, 0);
  EXPECT_EQ(small.train.size() + small.val.size() + small.test.size(), 3u);
  EXPECT_EQ(small.val.size(), 1u);
  EXPECT_EQ(small.test.size(), 1u);

  // The file stores the split Finish made from its seed.
  const std::string path = TempFile("split.h5");
  WriteSmallFile(path, std::vector<int>(20, 2));
  DatasetReader reader(path);
  const EpisodeSplit expected = MakeEpisodeSplit(20, 0.7, 0.15, 5);
  EXPECT_EQ(reader.Episodes(DatasetSplit::kTrain), expected.train);
  EXPECT_EQ(reader.Episodes(DatasetSplit::kVal), expected.val);
  EXPECT_EQ(reader.Episodes(DatasetSplit::kTest), expected.test);
  std::filesystem::remove(path);
}

TEST(DatasetFile, IncompleteFileIsRefusedNamingTheFile) {
  const std::string path = TempFile("incomplete.h5");
  {
    DatasetWriter writer(path, SmallMetadata(), {1, 2});
    EpisodeBuffer b;
    b.Allocate(SmallLayout(), 7);
    FillEpisode(0, 7, &b);
    writer.AppendEpisode(b);
  }  // destroyed without Finish: an interrupted run
  const std::string error = ErrorOf(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("incomplete: the writer was interrupted; re-run hmloco dataset"),
            std::string::npos)
      << error;
  std::filesystem::remove(path);
}

TEST(DatasetFile, WrongVersionAndMissingDatasetAreRefusedByName) {
  const std::string path = TempFile("damaged.h5");
  WriteSmallFile(path, {3, 3, 3});
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    WriteIntAttribute(f, "format_version", kDatasetFormatVersion + 1);
  }
  std::string error = ErrorOf(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("format_version " + std::to_string(kDatasetFormatVersion + 1)),
            std::string::npos)
      << error;
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    WriteIntAttribute(f, "format_version", kDatasetFormatVersion);
    f.unlink("range_mask");
  }
  error = ErrorOf(path);
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find("missing dataset 'range_mask'"), std::string::npos) << error;
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    WriteIntAttribute(f, "complete", 0);
  }
  EXPECT_NE(ErrorOf(path).find("incomplete"), std::string::npos);
  std::filesystem::remove(path);
  EXPECT_NE(ErrorOf(path).find(path), std::string::npos);  // no file at all
}

TEST(DatasetFile, AFileWithoutImageNamesHoldsTheBuiltInThree) {
  // Files written before the `images` attribute existed (every dataset of earlier releases).
  const std::string path = TempFile("unnamed_images.h5");
  WriteSmallFile(path, {5, 7});
  {
    H5::H5File f(path, H5F_ACC_RDWR);
    ASSERT_EQ(ReadStringAttribute(f, "images", path), "depth,range,range_mask");
    f.removeAttr("images");
  }
  DatasetReader reader(path);
  EXPECT_EQ(reader.info().layout.images, SmallLayout().images);
  SequenceBatch batch;
  reader.ReadSequence(1, 0, 7, &batch);
  EXPECT_EQ(batch.Image(kRangeMaskImage)(3, 6), static_cast<float>((1 + 6 + 3) % 2));
  std::filesystem::remove(path);
}

TEST(SequenceSampler, WindowsLieInsideEpisodesOfTheSplitAndCoverThemAll) {
  const std::string path = TempFile("sampler.h5");
  WriteSmallFile(path, {5, 7, 3, 7, 6, 4, 7, 2, 7, 5});
  DatasetReader reader(path);
  const int length = 3;
  SequenceSampler sampler(reader, DatasetSplit::kTrain, length, 11);
  int64_t expected_windows = 0;
  for (int e : reader.Episodes(DatasetSplit::kTrain)) {
    expected_windows += std::max(0, reader.EpisodeLength(e) - length + 1);
  }
  EXPECT_EQ(sampler.num_windows(), expected_windows);
  const std::set<int> train(reader.Episodes(DatasetSplit::kTrain).begin(),
                            reader.Episodes(DatasetSplit::kTrain).end());
  std::map<std::pair<int, int>, int> seen;
  SequenceSampler same(reader, DatasetSplit::kTrain, length, 11);
  for (int k = 0; k < 2000; ++k) {
    const SequenceWindow w = sampler.Next();
    const SequenceWindow w2 = same.Next();
    ASSERT_EQ(w.episode, w2.episode);
    ASSERT_EQ(w.start_frame, w2.start_frame);
    ASSERT_TRUE(train.count(w.episode)) << w.episode;
    ASSERT_GE(w.start_frame, 0);
    ASSERT_LE(w.start_frame + length, reader.EpisodeLength(w.episode));
    ++seen[{w.episode, w.start_frame}];
  }
  EXPECT_EQ(static_cast<int64_t>(seen.size()), expected_windows);
  EXPECT_THROW(SequenceSampler(reader, DatasetSplit::kTrain, 8, 0), DatasetError);
  std::filesystem::remove(path);
}

// --- The scripted walk and a recording, on the G1 over a small terrain. ---

EnvConfig SmallEnv(const std::vector<std::string>& types) {
  EnvConfig env;
  env.num_envs = 2;
  env.threads = 2;
  env.robot.mjcf = testing::RepoPath("assets/g1/g1.xml");
  env.robot.joints = testing::G1Joints();
  env.terrain.types = types;
  env.terrain.num_levels = 2;
  env.terrain.tile_size = 6.0;
  env.terrain.border = 1.0;
  env.terrain.curriculum = false;
  return env;
}

TEST(ScriptedWalk, FollowsTheCommandedPathAtWalkingHeight) {
  EnvConfig env = SmallEnv({"flat"});
  const TerrainMap terrain(env.terrain);
  const MjModelPtr m = BuildSceneModel(env.robot, env.sim, terrain);
  MjDataPtr d(mj_makeData(m.get()));
  ScriptedWalkConfig c;
  c.vx_min = c.vx_max = 0.5;  // a constant command: straight line at 0.5 m/s
  c.vy_max = 0.0;
  c.wz_max = 0.0;
  c.command_tau = 0.0;
  const double dt = 0.02;
  ScriptedWalk walk(m.get(), env.robot, c, terrain, dt);
  Rng rng(1);
  const Eigen::Vector2d start(-1.0, 0.5);
  const double yaw = 0.3;
  walk.Reset(start, yaw, Eigen::Vector2d::Zero(), 100.0, rng, d.get());
  Eigen::Vector3d prev = walk.base().pos_w;
  const int steps = 150;  // 3 s
  double min_h = 1e9, max_h = -1e9;
  for (int k = 0; k < steps; ++k) {
    walk.Step(rng, d.get());
    const BaseKinematics& b = walk.base();
    // Velocities are consistent with the motion: R * v_b * dt is the displacement.
    const Eigen::Vector3d v_w = b.quat_w.toRotationMatrix() * b.lin_vel_b;
    ASSERT_LT((v_w * dt - (b.pos_w - prev)).norm(), 1e-9);
    ASSERT_NEAR(std::hypot(v_w.x(), v_w.y()), 0.5, 1e-9);
    ASSERT_NEAR(std::abs(b.ang_vel_b.z()), 0.0, 0.5);  // sway only: no turning
    prev = b.pos_w;
    const double h = b.pos_w.z() - terrain.Height(b.pos_w.x(), b.pos_w.y());
    min_h = std::min(min_h, h);
    max_h = std::max(max_h, h);
    // The free joint carries the pose.
    ASSERT_DOUBLE_EQ(d->qpos[2], b.pos_w.z());
  }
  const Eigen::Vector2d expected = start + 0.5 * steps * dt * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  EXPECT_LT((walk.base().pos_w.head<2>() - expected).norm(), 1e-9);
  EXPECT_NEAR(YawOf(walk.base().quat_w), yaw, 1e-9);
  EXPECT_GE(min_h, c.height - c.bob_amplitude - 1e-9);
  EXPECT_LE(max_h, c.height + c.bob_amplitude + 1e-9);
  EXPECT_GT(max_h - min_h, c.bob_amplitude);  // it bobs

  // Turning at a constant yaw rate: the heading integrates the command.
  ScriptedWalkConfig turn = c;
  turn.wz_max = 0.4;
  ScriptedWalk turning(m.get(), env.robot, turn, terrain, dt);
  turning.Reset(start, 0.0, Eigen::Vector2d::Zero(), 100.0, rng, d.get());
  const double wz = turning.command().z();
  for (int k = 0; k < 50; ++k) turning.Step(rng, d.get());
  EXPECT_NEAR(turning.yaw(), std::remainder(wz * 50 * dt, 2 * M_PI), 1e-9);
}

TEST(ScriptedWalk, HeightAndPitchJitterVaryPerEpisodeWithinTheirBounds) {
  EnvConfig env = SmallEnv({"flat"});
  const TerrainMap terrain(env.terrain);
  const MjModelPtr m = BuildSceneModel(env.robot, env.sim, terrain);
  MjDataPtr d(mj_makeData(m.get()));
  ScriptedWalkConfig c;
  c.vx_min = c.vx_max = 0.0;  // standing: no bob, no lean, no sway
  c.vy_max = c.wz_max = 0.0;
  c.height_jitter = 0.06;
  c.pitch_jitter = 0.08;
  ScriptedWalk walk(m.get(), env.robot, c, terrain, 0.02);
  Rng rng(5);
  double h_lo = 1e9, h_hi = -1e9, p_lo = 1e9, p_hi = -1e9;
  for (int episode = 0; episode < 40; ++episode) {
    walk.Reset(Eigen::Vector2d(0.5, -0.5), 0.0, Eigen::Vector2d::Zero(), 100.0, rng, d.get());
    for (int k = 0; k < 5; ++k) walk.Step(rng, d.get());
    const BaseKinematics& b = walk.base();
    const double h = b.pos_w.z() - terrain.Height(b.pos_w.x(), b.pos_w.y());
    // The offsets hold for the whole episode, within their bounds.
    EXPECT_NEAR(h, c.height + walk.height_offset(), 1e-9);
    const Eigen::Vector3d forward = b.quat_w.toRotationMatrix().col(0);
    EXPECT_NEAR(-std::asin(forward.z()), walk.pitch_offset(), 1e-9);
    ASSERT_LE(std::abs(walk.height_offset()), c.height_jitter);
    ASSERT_LE(std::abs(walk.pitch_offset()), c.pitch_jitter);
    h_lo = std::min(h_lo, walk.height_offset()), h_hi = std::max(h_hi, walk.height_offset());
    p_lo = std::min(p_lo, walk.pitch_offset()), p_hi = std::max(p_hi, walk.pitch_offset());
  }
  // 40 episodes spread over most of the range.
  EXPECT_GT(h_hi - h_lo, c.height_jitter);
  EXPECT_GT(p_hi - p_lo, c.pitch_jitter);
  // Without jitter: no offsets.
  c.height_jitter = c.pitch_jitter = 0.0;
  ScriptedWalk plain(m.get(), env.robot, c, terrain, 0.02);
  plain.Reset(Eigen::Vector2d(0.5, -0.5), 0.0, Eigen::Vector2d::Zero(), 100.0, rng, d.get());
  EXPECT_EQ(plain.height_offset(), 0.0);
  EXPECT_EQ(plain.pitch_offset(), 0.0);
}

TEST(ScriptedWalk, KeepsWalkingHeightOverStairsAndStaysOnItsTile) {
  EnvConfig env = SmallEnv({"stairs_up", "slope_up"});  // level 1 = the hardest of 2
  const TerrainMap terrain(env.terrain);
  const MjModelPtr m = BuildSceneModel(env.robot, env.sim, terrain);
  MjDataPtr d(mj_makeData(m.get()));
  DatasetConfig dc;
  const double dt = 0.02;
  for (int column = 0; column < 2; ++column) {
    ScriptedWalk walk(m.get(), env.robot, dc.walk, terrain, dt);
    Rng rng(7 + column);
    const Eigen::Vector2d center = terrain.TileCenter(1, column);
    const double half = 0.5 * terrain.tile_size();
    walk.Reset(center, 0.0, center, half, rng, d.get());
    for (int k = 0; k < 1000; ++k) {  // 20 s: it must turn back before the tile's edges
      walk.Step(rng, d.get());
      const Eigen::Vector3d p = walk.base().pos_w;
      ASSERT_NEAR(p.z() - walk.ground(), dc.walk.height, dc.walk.bob_amplitude + 1e-9);
      ASSERT_NEAR(p.z() - terrain.Height(p.x(), p.y()), dc.walk.height, 0.3) << k;
      int level = -1, col = -1;
      ASSERT_TRUE(terrain.TileAt(p.x(), p.y(), &level, &col)) << k;
      ASSERT_EQ(col, column) << k;
      ASSERT_EQ(level, 1) << k;
    }
  }
}

TEST(StateFeatures, RelativePositionAndOrientationColumns) {
  BaseKinematics b;
  b.pos_w = Eigen::Vector3d(3, 4, 0.8);
  b.quat_w = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()) *
             Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY());
  b.lin_vel_b = Eigen::Vector3d(0.5, 0.1, 0);
  b.ang_vel_b = Eigen::Vector3d(0, 0, 0.3);
  float f[15];
  ComputeStateFeatures(b, b.pos_w, YawOf(b.quat_w), f);
  for (int i = 6; i < 9; ++i) EXPECT_FLOAT_EQ(f[i], 0.0f);
  EXPECT_FLOAT_EQ(f[0], 0.5f);
  EXPECT_FLOAT_EQ(f[5], 0.3f);
  // At the start yaw the relative orientation is the pitch alone.
  EXPECT_NEAR(f[9], std::cos(0.1), 1e-6);
  EXPECT_NEAR(f[10], 0.0, 1e-6);
  EXPECT_NEAR(f[11], -std::sin(0.1), 1e-6);
  // One metre ahead along the start heading reads (1, 0, 0).
  BaseKinematics ahead = b;
  ahead.pos_w += Eigen::Vector3d(std::cos(1.0), std::sin(1.0), 0);
  ComputeStateFeatures(ahead, b.pos_w, 1.0, f);
  EXPECT_NEAR(f[6], 1.0, 1e-6);
  EXPECT_NEAR(f[7], 0.0, 1e-6);
}

TEST(DatasetRecorder, TinyRecordingHasConsistentFramesAndState) {
  EnvConfig env = SmallEnv({"flat", "stairs_up"});
  SensorsConfig sensors;
  sensors.depth.width = 32;
  sensors.depth.height = 24;
  sensors.lidar.points_per_frame = 3000;
  DatasetConfig dc;
  dc.samples = 20;  // 4 episodes of 5 frames from 2 envs
  dc.sequence_length = 5;
  dc.chunk_frames = 2;
  ScriptedDriver driver(env, dc);
  const std::string path = TempFile("recording.h5");
  DatasetMetadata meta = MakeDatasetMetadata(sensors, env, dc, driver.terrain());
  int calls = 0;
  {
    DatasetWriter writer(path, meta, {dc.compression, dc.chunk_frames});
    const RecordResult r = RecordDataset(driver, sensors, env.heightmap, dc, 2, &writer,
                                         [&](const RecordProgress&) { ++calls; });
    EXPECT_EQ(r.episodes, 4);
    EXPECT_EQ(r.frames, 20);
    EXPECT_FALSE(r.interrupted);
    writer.Finish(dc.train_share, dc.val_share, dc.split_seed);
  }
  EXPECT_GE(calls, 5);
  DatasetReader reader(path);
  const DatasetInfo& info = reader.info();
  EXPECT_EQ(info.num_frames, 20);
  EXPECT_EQ(info.layout.images, BuiltinLayout(24, 32, 40, 276, 15, 11).images);
  EXPECT_EQ(info.layout.grid.nx, 15);
  EXPECT_EQ(info.layout.grid.ny, 11);
  EXPECT_NE(info.sensors_config.find("\"points_per_frame\": 3000"), std::string::npos);
  SequenceBatch batch;
  for (int e = 0; e < 4; ++e) {
    reader.ReadSequence(e, 0, 5, &batch);
    for (int i = 6; i < 9; ++i) EXPECT_FLOAT_EQ(batch.state(i, 0), 0.0f) << e;
    for (int t = 0; t < 5; ++t) {
      const Eigen::Vector3f c0 = batch.state.col(t).segment<3>(9);
      const Eigen::Vector3f c1 = batch.state.col(t).segment<3>(12);
      EXPECT_NEAR(c0.norm(), 1.0, 1e-5);
      EXPECT_NEAR(c1.norm(), 1.0, 1e-5);
      EXPECT_NEAR(c0.dot(c1), 0.0, 1e-5);
      const auto depth = batch.Image(kDepthImage).col(t), range = batch.Image(kRangeImage).col(t);
      EXPECT_GE(depth.minCoeff(), 0.0f);
      EXPECT_LE(depth.maxCoeff(), sensors.depth.max_range + 1e-5);
      EXPECT_GT((depth.array() < sensors.depth.max_range).count(), 100);  // ground
      EXPECT_GE(range.minCoeff(), sensors.range_image.min_range - 1e-5);
      EXPECT_LE(range.maxCoeff(), sensors.range_image.max_range + 1e-5);
      EXPECT_GT(batch.Image(kRangeMaskImage).col(t).sum(), 100.0f);  // many measured pixels
      EXPECT_TRUE(batch.heightmap.col(t).allFinite());
      // Walking at 0.75 m over the ground: the heightmap (height - base + 0.78) is near 0.03.
      EXPECT_LT(std::abs(batch.heightmap.col(t).mean() - 0.03), 0.6);
      EXPECT_GE(batch.terrain(0, t), 0);
      EXPECT_LT(batch.terrain(0, t), 2);
    }
    // The robot moves forward: the relative position grows along the start heading.
    EXPECT_GT(std::hypot(batch.state(6, 4), batch.state(7, 4)), 0.05f);
  }
  std::filesystem::remove(path);

  // A stop request before the first frame: nothing written, reported as interrupted.
  std::atomic<bool> stop{true};
  const std::string path2 = TempFile("stopped.h5");
  DatasetWriter writer(path2, meta, {dc.compression, dc.chunk_frames});
  const RecordResult r = RecordDataset(driver, sensors, env.heightmap, dc, 2, &writer, {}, &stop);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.episodes, 0);
  writer.Finish(0.7, 0.15, 0, r.interrupted);
  DatasetReader stopped(path2);
  EXPECT_TRUE(stopped.info().interrupted);
  EXPECT_EQ(stopped.info().num_episodes, 0);
  std::filesystem::remove(path2);
}

// A driver whose every frame breaks the sequence (a policy that falls at once).
class AlwaysBrokenDriver : public MotionDriver {
 public:
  explicit AlwaysBrokenDriver(MotionDriver* inner) : inner_(inner) {}
  int num_envs() const override { return inner_->num_envs(); }
  const mjModel* model() const override { return inner_->model(); }
  const TerrainMap& terrain() const override { return inner_->terrain(); }
  const mjData* data(int env) const override { return inner_->data(env); }
  BaseKinematics Base(int env) const override { return inner_->Base(env); }
  void Advance() override {
    inner_->Advance();
    ++advances;
  }
  bool Broken(int) const override { return true; }
  void NextSequence(int env) override { inner_->NextSequence(env); }
  int advances = 0;

 private:
  MotionDriver* inner_;
};

TEST(DatasetRecorder, GivesUpOnADriverWhoseSequencesAlwaysBreak) {
  EnvConfig env = SmallEnv({"flat"});
  SensorsConfig sensors;
  sensors.depth.width = 8;
  sensors.depth.height = 6;
  sensors.lidar.points_per_frame = 200;
  DatasetConfig dc;
  dc.samples = 10;
  dc.sequence_length = 5;
  ScriptedDriver scripted(env, dc);
  AlwaysBrokenDriver driver(&scripted);
  const std::string path = TempFile("always_broken.h5");
  DatasetWriter writer(path, MakeDatasetMetadata(sensors, env, dc, driver.terrain()),
                       {dc.compression, dc.chunk_frames});
  try {
    RecordDataset(driver, sensors, env.heightmap, dc, 1, &writer);
    ADD_FAILURE() << "recorded forever-broken sequences";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(std::to_string(kMaxBrokenSequencesInARow) + " sequences in a row"),
              std::string::npos) << what;
    EXPECT_NE(what.find("dataset.sequence_length"), std::string::npos) << what;
  }
  EXPECT_EQ(driver.advances, kMaxBrokenSequencesInARow);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hmloco
