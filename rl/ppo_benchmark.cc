#include "rl/ppo_benchmark.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <vector>

#include "policy/gaussian.h"
#include "policy/nn/grad_clip.h"
#include "rl/ppo_losses.h"
#include "rl/runner.h"

namespace hmloco::rl {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct GemmShape {
  int m, n, k;          // (m x k) * (k x n)
  bool lhs_transposed;  // W^T * dY
  bool rhs_transposed;  // dY * X^T
};

// The GEMMs of one forward + backward pass of an Mlp on `batch` samples.
void AppendMlpGemms(const nn::Mlp& mlp, int batch, std::vector<GemmShape>* shapes,
                    double* flops_per_sample) {
  for (const nn::Linear* l : mlp.linear_layers()) {
    const int in = l->in_dim(), out = l->out_dim();
    shapes->push_back({out, batch, in, false, false});  // Y = W X
    shapes->push_back({out, in, batch, false, true});   // dW += dY X^T
    *flops_per_sample += 4.0 * in * out;
    if (l->input_grad_enabled()) {
      shapes->push_back({in, batch, out, true, false});  // dX = W^T dY
      *flops_per_sample += 2.0 * in * out;
    }
  }
}

// Eigen's GEMM alone, noalias, on the same shapes: FLOP/s over `repeats` passes.
double GemmPeakGflops(const std::vector<GemmShape>& shapes, int repeats) {
  struct Buffers {
    Eigen::MatrixXf a, b, c;
  };
  std::vector<Buffers> buffers;
  double flops = 0.0;
  for (const GemmShape& s : shapes) {
    Buffers buf;
    buf.a =
        s.lhs_transposed ? Eigen::MatrixXf::Random(s.k, s.m) : Eigen::MatrixXf::Random(s.m, s.k);
    buf.b =
        s.rhs_transposed ? Eigen::MatrixXf::Random(s.n, s.k) : Eigen::MatrixXf::Random(s.k, s.n);
    buf.c = Eigen::MatrixXf::Zero(s.m, s.n);
    buffers.push_back(std::move(buf));
    flops += 2.0 * s.m * s.n * s.k;
  }
  auto pass = [&]() {
    for (size_t i = 0; i < shapes.size(); ++i) {
      Buffers& b = buffers[i];
      if (shapes[i].lhs_transposed) {
        b.c.noalias() = b.a.transpose() * b.b;
      } else if (shapes[i].rhs_transposed) {
        b.c.noalias() += b.a * b.b.transpose();
      } else {
        b.c.noalias() = b.a * b.b;
      }
    }
  };
  pass();  // warm-up
  const auto start = Clock::now();
  for (int r = 0; r < repeats; ++r) pass();
  return flops * repeats / Seconds(start, Clock::now()) * 1e-9;
}

}  // namespace

PpoBenchmarkResult RunPpoBenchmark(VecEnvInterface& env, const PpoBenchmarkConfig& config) {
  PpoBenchmarkResult result;
  result.threads = Eigen::nbThreads();
  PpoConfig ppo_config = config.ppo;
  ppo_config.max_iterations = config.warmup_iterations + 1;
  OnPolicyRunner runner(&env, config.policy, ppo_config, config.seed);

  // --- One training iteration (after warm-up ones) ---
  IterationLog log;
  for (int i = 0; i <= config.warmup_iterations; ++i) log = runner.RunIteration();
  result.iteration_env_steps = log.iteration_env_steps;
  result.collect_s = log.collection_s;
  result.update_s = log.update_s;
  result.iteration_steps_per_s = log.steps_per_s;

  // --- Minibatch steps on the last rollout ---
  ActorCritic& ac = runner.actor_critic();
  Ppo& ppo = runner.ppo();
  const RolloutStorage& storage = runner.storage();
  const int minibatch_size = storage.num_samples() / ppo_config.num_mini_batches;
  result.minibatch_size = minibatch_size;
  std::vector<GemmShape> shapes;
  AppendMlpGemms(ac.actor(), minibatch_size, &shapes, &result.flops_per_sample);
  AppendMlpGemms(ac.critic(), minibatch_size, &shapes, &result.flops_per_sample);

  std::mt19937_64 rng(config.seed);
  std::vector<int> perm;
  storage.ShuffledIndices(rng, &perm);
  const Eigen::MatrixXf old_log_std = ac.log_std();
  const int repeats = std::max(1, config.minibatch_repeats);
  const int num_batches = std::max(1, ppo_config.num_mini_batches);
  Minibatch batch;
  Eigen::MatrixXf grad_log_prob, grad_values;
  std::vector<nn::Param> params = ac.Parameters();

  // Whole steps as Ppo::Update runs them.
  auto whole_step = [&](int r) {
    storage.Gather(perm.data() + static_cast<size_t>(r % num_batches) * minibatch_size,
                   minibatch_size, &batch);
    ppo.UpdateMinibatch(batch, old_log_std);
  };
  whole_step(0);
  auto start = Clock::now();
  for (int r = 0; r < repeats; ++r) whole_step(r);
  const double step_s = Seconds(start, Clock::now()) / repeats;
  result.update_samples_per_s = minibatch_size / step_s;
  result.gflops = result.flops_per_sample * minibatch_size / step_s * 1e-9;

  // The same step phase by phase (same work as Ppo::UpdateMinibatch, timed in pieces).
  const float clip = static_cast<float>(ppo_config.clip_param);
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    storage.Gather(perm.data() + static_cast<size_t>(r % num_batches) * minibatch_size,
                   minibatch_size, &batch);
    const auto t1 = Clock::now();
    ac.Evaluate(batch.actor_obs, batch.critic_obs, batch.actions);
    const auto t2 = Clock::now();
    GaussianKlMean(batch.old_action_mean, old_log_std, ac.eval_action_mean(), ac.log_std());
    ClippedSurrogate(ac.eval_log_prob(), batch.old_log_prob, batch.advantages, clip,
                     &grad_log_prob);
    ValueLoss(ac.eval_values(), batch.old_values, batch.returns, clip,
              ppo_config.use_clipped_value_loss, &grad_values);
    const auto t3 = Clock::now();
    ac.ZeroGrad();
    ac.Backward(grad_log_prob, grad_values, -ppo_config.entropy_coef);
    const auto t4 = Clock::now();
    nn::ClipGradNorm(params, ppo_config.max_grad_norm);
    ppo.optimizer().Step();
    const auto t5 = Clock::now();
    result.gather_s += Seconds(t0, t1) / repeats;
    result.forward_s += Seconds(t1, t2) / repeats;
    result.loss_s += Seconds(t2, t3) / repeats;
    result.backward_s += Seconds(t3, t4) / repeats;
    result.optimizer_s += Seconds(t4, t5) / repeats;
  }
  result.forward_backward_gflops =
      result.flops_per_sample * minibatch_size / (result.forward_s + result.backward_s) * 1e-9;
  result.gemm_peak_gflops = GemmPeakGflops(shapes, repeats);
  return result;
}

}  // namespace hmloco::rl
