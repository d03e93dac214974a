// Warm start across observation changes: columns of shared observation slices are copied, new
// slices start at zero, so the new policy acts (and values) exactly as the old one whatever the
// new inputs hold; normalizers follow the mapping; mismatches that cannot be mapped name the file.
#include "rl/warm_start.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <random>

namespace hmloco::rl {
namespace {

namespace fs = std::filesystem;

struct Slice {
  std::string name;
  int size;
};

int Dim(const std::vector<Slice>& slices) {
  int d = 0;
  for (const Slice& s : slices) d += s.size;
  return d;
}

void AddGroup(const std::string& group, const std::vector<Slice>& slices, CheckpointContract* c) {
  std::vector<std::string> names;
  std::vector<double> offsets, sizes;
  int offset = 0;
  for (const Slice& s : slices) {
    names.push_back(s.name);
    offsets.push_back(offset);
    sizes.push_back(s.size);
    offset += s.size;
  }
  c->SetStrings("obs." + group + ".slice_names", names);
  c->SetVector("obs." + group + ".slice_offsets", offsets);
  c->SetVector("obs." + group + ".slice_sizes", sizes);
}

CheckpointContract Contract(const std::vector<Slice>& actor, const std::vector<Slice>& critic,
                            std::vector<std::string> joints = {"j0", "j1", "j2"}) {
  CheckpointContract c;
  c.SetStrings("joint_names", joints);
  AddGroup("policy", actor, &c);
  AddGroup("critic", critic, &c);
  return c;
}

// Records per-term scales as MakePolicyContract does ("obs.<group>.terms" / "term_scale").
void AddScales(const std::string& group, const std::vector<Slice>& slices,
               const std::map<std::string, double>& scales, CheckpointContract* c) {
  std::vector<std::string> terms;
  std::vector<double> scale;
  for (const Slice& s : slices) {
    terms.push_back(s.name);
    scale.push_back(scales.count(s.name) ? scales.at(s.name) : 1.0);
  }
  c->SetStrings("obs." + group + ".terms", terms);
  c->SetVector("obs." + group + ".term_scale", scale);
}

// Rows of `to` for the slices it shares with `from` (same name and size) copied from `from`.
Eigen::MatrixXf CopyShared(const Eigen::MatrixXf& from, const std::vector<Slice>& from_slices,
                           Eigen::MatrixXf to, const std::vector<Slice>& to_slices) {
  int to_offset = 0;
  for (const Slice& t : to_slices) {
    int from_offset = 0;
    for (const Slice& f : from_slices) {
      if (f.name == t.name && f.size == t.size) {
        to.middleRows(to_offset, t.size) = from.middleRows(from_offset, f.size);
      }
      from_offset += f.size;
    }
    to_offset += t.size;
  }
  return to;
}

void ExpectError(const std::function<void()>& f, const std::vector<std::string>& parts);

class WarmStartTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hmloco_warm_start_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    config_.actor_hidden_dims = {16, 8};
    config_.critic_hidden_dims = {12};
    config_.actor_obs_normalization = true;
    config_.critic_obs_normalization = true;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // A trained-looking source policy: random weights, a non-trivial log_std and normalizers fed
  // with shifted, scaled data.
  std::string SaveSource(const ActorCriticConfig& config, int action_dim = 3,
                         std::vector<std::string> joints = {"j0", "j1", "j2"}) {
    ActorCritic source(Dim(src_actor_), Dim(src_critic_), action_dim, config, 7);
    source.log_std().setConstant(-0.7f);
    std::mt19937 gen(1);
    std::normal_distribution<float> n(0.f, 1.f);
    auto random = [&](int rows, int cols) {
      Eigen::MatrixXf m(rows, cols);
      for (int j = 0; j < cols; ++j)
        for (int i = 0; i < rows; ++i) m(i, j) = 2.f + 3.f * n(gen);
      return m;
    };
    // Orthogonal init zeroes the output biases: give every tensor some weight.
    for (const nn::Param& p : source.Parameters()) {
      if (p.name != "log_std") *p.value = random(p.value->rows(), p.value->cols()) * 0.1f;
    }
    if (source.actor_normalizer()) source.actor_normalizer()->Update(random(Dim(src_actor_), 64));
    if (source.critic_normalizer()) {
      source.critic_normalizer()->Update(random(Dim(src_critic_), 64));
    }
    const std::string path = Path("source.h5");
    CheckpointInfo info;
    info.contract = Contract(src_actor_, src_critic_, joints);
    AddScales("policy", src_actor_, src_actor_scales_, &info.contract);
    SaveCheckpoint(path, source, nullptr, info);
    return path;
  }

  fs::path dir_;
  ActorCriticConfig config_;
  std::vector<Slice> src_actor_ = {{"base_ang_vel", 3}, {"joint_pos", 3}, {"last_action", 3}};
  std::vector<Slice> src_critic_ = {{"base_lin_vel", 3}, {"joint_pos", 3}};
  std::map<std::string, double> src_actor_scales_ = {{"joint_pos", 0.5}};
  // New terms in the middle and at the end; joint_pos changes position.
  std::vector<Slice> dst_actor_ = {
      {"base_ang_vel", 3}, {"heightmap", 6}, {"joint_pos", 3}, {"last_action", 3}};
  std::vector<Slice> dst_critic_ = {{"joint_pos", 3}, {"base_lin_vel", 3}, {"heightmap_gt", 6}};
};

TEST_F(WarmStartTest, NewPolicyActsAndValuesExactlyAsTheOldOneWhateverTheNewInputs) {
  for (bool normalize : {false, true}) {
    SCOPED_TRACE(normalize ? "with normalizers" : "without normalizers");
    config_.actor_obs_normalization = config_.critic_obs_normalization = normalize;
    const std::string path = SaveSource(config_);
    std::unique_ptr<ActorCritic> source = LoadPolicy(path);

    ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 3, config_, 99);
    const WarmStartReport report =
        InitFromPolicy(path, Contract(dst_actor_, dst_critic_), "target.yaml", &target);
    ASSERT_EQ(report.groups.size(), 2u);
    EXPECT_EQ(report.groups[0].copied,
              (std::vector<std::string>{"base_ang_vel", "joint_pos", "last_action"}));
    EXPECT_EQ(report.groups[0].zeroed, (std::vector<std::string>{"heightmap"}));
    EXPECT_EQ(report.groups[1].zeroed, (std::vector<std::string>{"heightmap_gt"}));

    Eigen::MatrixXf actor_obs = Eigen::MatrixXf::Random(Dim(src_actor_), 5) * 4.f;
    Eigen::MatrixXf critic_obs = Eigen::MatrixXf::Random(Dim(src_critic_), 5) * 4.f;
    // The new inputs hold anything (a heightmap of +-10): they must not change the output.
    const Eigen::MatrixXf new_actor = CopyShared(
        actor_obs, src_actor_, Eigen::MatrixXf::Random(Dim(dst_actor_), 5) * 10.f, dst_actor_);
    const Eigen::MatrixXf new_critic = CopyShared(
        critic_obs, src_critic_, Eigen::MatrixXf::Random(Dim(dst_critic_), 5) * 10.f, dst_critic_);
    // Equal up to the float summation order of the first layer (the shared columns sit at other
    // offsets, so the GEMM adds the same products in another order): a few ulps of O(1) values.
    const Eigen::MatrixXf old_actions = source->ActInference(actor_obs);
    const Eigen::MatrixXf new_actions = target.ActInference(new_actor);
    EXPECT_LT((new_actions - old_actions).cwiseAbs().maxCoeff(), 1e-5f);
    const Eigen::MatrixXf old_values = source->Value(critic_obs);
    EXPECT_LT((target.Value(new_critic) - old_values).cwiseAbs().maxCoeff(), 1e-5f);
    EXPECT_EQ(target.log_std(), source->log_std());
    if (normalize) {
      // Shared columns keep their statistics, new ones start at mean 0, var 1.
      EXPECT_EQ(target.actor_normalizer()->count(), source->actor_normalizer()->count());
      EXPECT_EQ(target.actor_normalizer()->mean()[0], source->actor_normalizer()->mean()[0]);
      EXPECT_EQ(target.actor_normalizer()->var()[9], source->actor_normalizer()->var()[3]);
      EXPECT_EQ(target.actor_normalizer()->mean()[3], 0.0);
      EXPECT_EQ(target.actor_normalizer()->var()[8], 1.0);
    }
  }
}

// A policy given a history (ObservationGroup names its frames "term@t-k"): the newest frame
// takes the single-frame policy's columns, the older frames start at zero, so it acts as before
// whatever the older frames hold.
TEST_F(WarmStartTest, AHistoryStartsWithTheNewestFrameAsTheOldInputAndTheOlderAtZero) {
  config_.actor_obs_normalization = config_.critic_obs_normalization = false;
  const std::string path = SaveSource(config_);
  std::unique_ptr<ActorCritic> source = LoadPolicy(path);
  std::vector<Slice> stacked;
  for (const char* frame : {"@t-1", "@t-0"}) {
    for (const Slice& s : src_actor_) stacked.push_back({s.name + frame, s.size});
  }
  ActorCritic target(Dim(stacked), Dim(src_critic_), 3, config_, 99);
  const WarmStartReport report =
      InitFromPolicy(path, Contract(stacked, src_critic_), "target.yaml", &target);
  EXPECT_EQ(report.groups[0].copied,
            (std::vector<std::string>{"base_ang_vel@t-0", "joint_pos@t-0", "last_action@t-0"}));
  EXPECT_EQ(report.groups[0].zeroed,
            (std::vector<std::string>{"base_ang_vel@t-1", "joint_pos@t-1", "last_action@t-1"}));
  const Eigen::MatrixXf obs = Eigen::MatrixXf::Random(Dim(src_actor_), 5) * 4.f;
  Eigen::MatrixXf stacked_obs(Dim(stacked), 5);
  stacked_obs.topRows(Dim(src_actor_)) = Eigen::MatrixXf::Random(Dim(src_actor_), 5) * 10.f;
  stacked_obs.bottomRows(Dim(src_actor_)) = obs;
  EXPECT_LT((target.ActInference(stacked_obs) - source->ActInference(obs)).cwiseAbs().maxCoeff(),
            1e-5f);
}

TEST_F(WarmStartTest, TermWithAnotherScaleActsAsBefore) {
  // joint_pos observed at scale 0.5 in the file and at 2.0 in the new policy: the new inputs are
  // 4x the old ones, the weights (or, with a normalizer, its statistics) take the factor 1/4.
  for (bool normalize : {false, true}) {
    SCOPED_TRACE(normalize ? "with normalizers" : "without normalizers");
    config_.actor_obs_normalization = config_.critic_obs_normalization = normalize;
    const std::string path = SaveSource(config_);
    std::unique_ptr<ActorCritic> source = LoadPolicy(path);
    CheckpointContract contract = Contract(src_actor_, src_critic_);
    AddScales("policy", src_actor_, {{"joint_pos", 2.0}}, &contract);
    ActorCritic target(Dim(src_actor_), Dim(src_critic_), 3, config_, 3);
    const WarmStartReport report = InitFromPolicy(path, contract, "target.yaml", &target);
    ASSERT_EQ(report.groups[0].rescaled.size(), 1u);
    EXPECT_EQ(report.groups[0].rescaled[0].first, "joint_pos");
    EXPECT_DOUBLE_EQ(report.groups[0].rescaled[0].second, 0.25);
    EXPECT_NE(report.Summary().find("joint_pos weights x0.25"), std::string::npos)
        << report.Summary();
    EXPECT_TRUE(report.groups[1].rescaled.empty());  // the critic records no scales

    const Eigen::MatrixXf old_obs = Eigen::MatrixXf::Random(Dim(src_actor_), 5) * 4.f;
    Eigen::MatrixXf new_obs = old_obs;
    new_obs.middleRows(3, 3) *= 4.f;  // joint_pos: raw * 2.0 instead of raw * 0.5
    // Equal to float round-off relative to the outputs (the rescaled normalizer divides by a
    // square root of another variance).
    const Eigen::MatrixXf old_actions = source->ActInference(old_obs);
    const float magnitude = std::max(1.f, old_actions.cwiseAbs().maxCoeff());
    EXPECT_LT((target.ActInference(new_obs) - old_actions).cwiseAbs().maxCoeff(),
              1e-5f * magnitude);
    // Unscaled inputs give another action: the check above can fail.
    EXPECT_GT((target.ActInference(old_obs) - old_actions).cwiseAbs().maxCoeff(),
              1e-3f * magnitude);
  }
}

TEST_F(WarmStartTest, SliceOfAnotherSizeStartsAtZero) {
  const std::string path = SaveSource(config_);
  std::vector<Slice> actor = {{"base_ang_vel", 3}, {"joint_pos", 3}, {"last_action", 4}};
  ActorCritic target(Dim(actor), Dim(src_critic_), 3, config_, 1);
  const WarmStartReport report =
      InitFromPolicy(path, Contract(actor, src_critic_), "target.yaml", &target);
  EXPECT_EQ(report.groups[0].zeroed, (std::vector<std::string>{"last_action"}));
  const Eigen::MatrixXf& w = *target.Parameters()[0].value;  // actor.0.weight
  EXPECT_TRUE(w.rightCols(4).isZero());
  EXPECT_FALSE(w.leftCols(6).isZero());
}

TEST_F(WarmStartTest, ResetTermsStartAtZeroWhereTheFileHasThem) {
  const std::string path = SaveSource(config_);
  std::unique_ptr<ActorCritic> source = LoadPolicy(path);
  ActorCritic target(Dim(src_actor_), Dim(src_critic_), 3, config_, 1);
  WarmStartOptions reset_joint_pos;
  reset_joint_pos.reset_terms = {"joint_pos"};
  const WarmStartReport report = InitFromPolicy(path, Contract(src_actor_, src_critic_),
                                                "target.yaml", &target, reset_joint_pos);
  EXPECT_EQ(report.groups[0].zeroed, (std::vector<std::string>{"joint_pos"}));
  EXPECT_EQ(report.groups[1].zeroed, (std::vector<std::string>{"joint_pos"}));
  const Eigen::MatrixXf& actor = *target.Parameters()[0].value;  // actor.0.weight: 9 columns
  EXPECT_TRUE(actor.middleCols(3, 3).isZero());
  EXPECT_EQ(actor.leftCols(3), source->Parameters()[0].value->leftCols(3));
  EXPECT_EQ(actor.rightCols(3), source->Parameters()[0].value->rightCols(3));
  // The reset term no longer changes the action; the others still do.
  Eigen::MatrixXf obs = Eigen::MatrixXf::Random(Dim(src_actor_), 2);
  const Eigen::MatrixXf before = target.ActInference(obs);
  obs.middleRows(3, 3).setRandom();
  EXPECT_EQ(target.ActInference(obs), before);
  // A reset term that neither group has is a typo, not a no-op.
  ActorCritic other(Dim(src_actor_), Dim(src_critic_), 3, config_, 1);
  WarmStartOptions reset_heightmap;
  reset_heightmap.reset_terms = {"heightmap"};
  ExpectError([&] { InitFromPolicy(path, Contract(src_actor_, src_critic_), "target.yaml", &other,
                                   reset_heightmap); },
              {"target.yaml", "--init-zero heightmap"});
}

TEST_F(WarmStartTest, IsIdempotentOnTheSameLayout) {
  const std::string path = SaveSource(config_);
  std::unique_ptr<ActorCritic> source = LoadPolicy(path);
  ActorCritic target(Dim(src_actor_), Dim(src_critic_), 3, config_, 5);
  InitFromPolicy(path, Contract(src_actor_, src_critic_), "same.yaml", &target);
  const Eigen::MatrixXf obs = Eigen::MatrixXf::Random(Dim(src_actor_), 3);
  const Eigen::MatrixXf expected = source->ActInference(obs);
  EXPECT_EQ(target.ActInference(obs), expected);
}

void ExpectError(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    for (const std::string& p : parts) {
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << " lacks " << p;
    }
  }
}

// --init-widen: wider hidden layers from a narrower file, together with a new observation term.
TEST_F(WarmStartTest, WiderHiddenLayersActAndValueAsTheFileAndTheNewUnitsLearn) {
  const std::string path = SaveSource(config_);
  std::unique_ptr<ActorCritic> source = LoadPolicy(path);
  ActorCriticConfig wider = config_;
  wider.actor_hidden_dims = {32, 11};  // the file: {16, 8}
  wider.critic_hidden_dims = {20};     // the file: {12}
  ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 3, wider, 99);
  WarmStartOptions widen;
  widen.widen_hidden = true;
  const WarmStartReport report =
      InitFromPolicy(path, Contract(dst_actor_, dst_critic_), "target.yaml", &target, widen);
  // actor.{0,2,4}.weight, actor.{0,2}.bias, critic.{0,2}.weight, critic.0.bias
  EXPECT_EQ(report.widened.size(), 8u);
  EXPECT_NE(report.Summary().find("actor.0.weight (16 x 9) -> (32 x 15)"), std::string::npos)
      << report.Summary();

  const Eigen::MatrixXf actor_obs = Eigen::MatrixXf::Random(Dim(src_actor_), 5) * 4.f;
  const Eigen::MatrixXf critic_obs = Eigen::MatrixXf::Random(Dim(src_critic_), 5) * 4.f;
  const Eigen::MatrixXf new_actor = CopyShared(
      actor_obs, src_actor_, Eigen::MatrixXf::Random(Dim(dst_actor_), 5) * 10.f, dst_actor_);
  const Eigen::MatrixXf new_critic = CopyShared(
      critic_obs, src_critic_, Eigen::MatrixXf::Random(Dim(dst_critic_), 5) * 10.f, dst_critic_);
  const Eigen::MatrixXf old_actions = source->ActInference(actor_obs);
  EXPECT_LT((target.ActInference(new_actor) - old_actions).cwiseAbs().maxCoeff(), 1e-5f);
  const Eigen::MatrixXf old_values = source->Value(critic_obs);
  EXPECT_LT((target.Value(new_critic) - old_values).cwiseAbs().maxCoeff(), 1e-5f);

  // The new units are alive: they keep random incoming weights, and the first backward pass
  // reaches the (zero) weights from them into the old units.
  std::map<std::string, nn::Param> params;
  for (const nn::Param& p : target.Parameters()) params[p.name] = p;
  EXPECT_FALSE(params["actor.0.weight"].value->bottomRows(16).isZero());
  EXPECT_TRUE(params["actor.2.weight"].value->topRightCorner(8, 16).isZero());
  target.ZeroGrad();
  std::mt19937_64 rng(3);
  target.Act(new_actor, new_critic, rng, /*update_normalizers=*/false);
  const Eigen::MatrixXf actions = target.actions();
  target.Evaluate(target.actor_input(), target.critic_input(), actions);
  target.Backward(Eigen::MatrixXf::Ones(1, 5), Eigen::MatrixXf::Ones(1, 5), 0.0);
  EXPECT_GT(params["actor.2.weight"].grad->topRightCorner(8, 16).cwiseAbs().maxCoeff(), 0.f);
  EXPECT_GT(params["critic.2.weight"].grad->rightCols(8).cwiseAbs().maxCoeff(), 0.f);

  // Narrower or deeper stays an error, naming the flag.
  ActorCriticConfig narrower = config_;
  narrower.actor_hidden_dims = {16, 4};
  ActorCritic small(Dim(dst_actor_), Dim(dst_critic_), 3, narrower, 1);
  ExpectError([&] { InitFromPolicy(path, Contract(dst_actor_, dst_critic_), "target.yaml",
                                   &small, widen); },
              {path, "target.yaml", "actor.2.weight", "--init-widen"});
  ActorCriticConfig deeper = config_;
  deeper.critic_hidden_dims = {12, 12};
  ActorCritic deep(Dim(dst_actor_), Dim(dst_critic_), 3, deeper, 1);
  ExpectError([&] { InitFromPolicy(path, Contract(dst_actor_, dst_critic_), "target.yaml",
                                   &deep, widen); },
              {path, "target.yaml", "critic.", "--init-widen"});
}

TEST_F(WarmStartTest, MismatchesNameBothFilesAndTheField) {
  const std::string path = SaveSource(config_);
  const CheckpointContract contract = Contract(dst_actor_, dst_critic_);
  {
    ActorCriticConfig wider = config_;
    wider.actor_hidden_dims = {32, 8};
    ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 3, wider, 1);
    ExpectError([&] { InitFromPolicy(path, contract, "target.yaml", &target); },
                {path, "target.yaml", "actor.0.weight", "hidden_dims"});
  }
  {
    ActorCriticConfig deeper = config_;
    deeper.critic_hidden_dims = {12, 12};
    ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 3, deeper, 1);
    ExpectError([&] { InitFromPolicy(path, contract, "target.yaml", &target); },
                {path, "target.yaml", "critic.", "hidden_dims"});
  }
  {
    ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 4, config_, 1);
    ExpectError([&] { InitFromPolicy(path, contract, "target.yaml", &target); },
                {path, "action_dim"});
  }
  {
    ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 3, config_, 1);
    ExpectError([&] {
      InitFromPolicy(path, Contract(dst_actor_, dst_critic_, {"j0", "j2", "j1"}), "target.yaml",
                     &target);
    }, {path, "joint_names", "action 1", "'j1' vs 'j2'"});
  }
  {
    ActorCriticConfig plain = config_;
    plain.actor_obs_normalization = false;
    ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 3, plain, 1);
    ExpectError([&] { InitFromPolicy(path, contract, "target.yaml", &target); },
                {path, "actor_obs_normalization"});
  }
  {
    ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 3, config_, 1);
    CheckpointContract no_layout;
    no_layout.SetStrings("joint_names", {"j0", "j1", "j2"});
    ExpectError([&] { InitFromPolicy(path, no_layout, "target.yaml", &target); },
                {"target.yaml", "obs.policy.slice_names"});
  }
  {
    ActorCritic target(Dim(dst_actor_), Dim(dst_critic_), 3, config_, 1);
    ExpectError([&] { InitFromPolicy(Path("missing.h5"), contract, "target.yaml", &target); },
                {"missing.h5"});
  }
}

}  // namespace
}  // namespace hmloco::rl
