#include "perception/eds/eds_benchmark.h"

#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "perception/eds/eds_inference.h"
#include "perception/eds/eds_model.h"
#include "policy/nn/adam.h"
#include "policy/nn/loss.h"
#include "policy/nn/random.h"

namespace hmloco::eds {
namespace {

double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double WallMs() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct Timing {
  double cpu_ms = std::numeric_limits<double>::infinity();   // per call
  double wall_ms = std::numeric_limits<double>::infinity();  // per call
};

// One warm-up call (allocation), then the best of `blocks` blocks of `repeats` calls.
template <class F>
Timing TimeBest(F&& f, int repeats, int blocks) {
  f();
  Timing best;
  for (int b = 0; b < blocks; ++b) {
    const double cpu0 = ThreadCpuMs(), wall0 = WallMs();
    for (int r = 0; r < repeats; ++r) f();
    best.cpu_ms = std::min(best.cpu_ms, (ThreadCpuMs() - cpu0) / repeats);
    best.wall_ms = std::min(best.wall_ms, (WallMs() - wall0) / repeats);
  }
  return best;
}

Matrix Uniform(int rows, int cols, double lo, double hi, std::mt19937_64& rng) {
  Matrix m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    m.data()[i] = static_cast<nn::Scalar>(nn::Uniform(lo, hi, rng));
  }
  return m;
}

// Restores OpenMP's thread count however the run ends.
class OmpThreadsGuard {
 public:
  explicit OmpThreadsGuard(int threads) : saved_(omp_get_max_threads()) {
    omp_set_num_threads(threads);
  }
  ~OmpThreadsGuard() { omp_set_num_threads(saved_); }

 private:
  int saved_;
};

struct GemmShape {
  int m, n, k;          // (m x k) * (k x n)
  bool lhs_transposed;  // W^T * dY
  bool rhs_transposed;  // dY * X^T
  int count;            // times per training step
};

// The GEMMs of one training step (eds_model.cc, gru.cc): the forward runs step by step on B
// columns; the backward recomputes fusion and head forward on all T*B columns, takes weight and
// input gradients on T*B columns, and the GRU's recurrent input gradient step by step.
std::vector<GemmShape> TrainingGemms(const EdsConfig& c, int steps, int batch) {
  const int tb = steps * batch, h = c.reconstructor.gru_hidden;
  std::vector<GemmShape> s;
  auto linear = [&](int in, int out) {
    s.push_back({out, batch, in, false, false, steps});  // forward per step
    s.push_back({out, tb, in, false, false, 1});         // backward's recompute
    s.push_back({out, in, tb, false, true, 1});          // dW = dY X^T
    s.push_back({in, tb, out, true, false, 1});          // dX = W^T dY
  };
  linear(c.fusion_input_dim(), c.reconstructor.fusion_dim);
  for (int l = 0; l < c.reconstructor.gru_layers; ++l) {
    const int in = l == 0 ? c.reconstructor.fusion_dim : h;
    s.push_back({3 * h, batch, in, false, false, steps});  // W_ih x_t
    s.push_back({3 * h, batch, h, false, false, steps});   // W_hh h_t
    s.push_back({h, batch, 3 * h, true, false, steps});    // dh += W_hh^T dg_h
    s.push_back({3 * h, h, tb, false, true, 1});           // dW_hh
    s.push_back({3 * h, in, tb, false, true, 1});          // dW_ih
    s.push_back({in, tb, 3 * h, true, false, 1});          // dX
  }
  linear(h, c.reconstructor.head_hidden);
  linear(c.reconstructor.head_hidden, c.num_points());
  return s;
}

// Eigen's GEMM alone (noalias) on the shapes, each run `count` times per pass: GFLOP/s.
double GemmGflops(const std::vector<GemmShape>& shapes, int repeats, int blocks,
                  std::mt19937_64& rng) {
  struct Buffers {
    Matrix a, b, c;
  };
  std::vector<Buffers> buffers;
  double flops = 0.0;
  for (const GemmShape& s : shapes) {
    Buffers buf;
    buf.a = s.lhs_transposed ? Uniform(s.k, s.m, -1, 1, rng) : Uniform(s.m, s.k, -1, 1, rng);
    buf.b = s.rhs_transposed ? Uniform(s.n, s.k, -1, 1, rng) : Uniform(s.k, s.n, -1, 1, rng);
    buf.c = Matrix::Zero(s.m, s.n);
    buffers.push_back(std::move(buf));
    flops += 2.0 * s.m * s.n * s.k * s.count;
  }
  const Timing t = TimeBest(
      [&] {
        for (size_t i = 0; i < shapes.size(); ++i) {
          Buffers& b = buffers[i];
          for (int r = 0; r < shapes[i].count; ++r) {
            if (shapes[i].lhs_transposed) {
              b.c.noalias() = b.a.transpose() * b.b;
            } else if (shapes[i].rhs_transposed) {
              b.c.noalias() += b.a * b.b.transpose();
            } else {
              b.c.noalias() = b.a * b.b;
            }
          }
        }
      },
      repeats, blocks);
  return flops / t.cpu_ms * 1e-6;
}

void CheckPositive(const char* name, int value) {
  if (value <= 0) {
    throw std::invalid_argument(std::string("RunEdsBenchmark: ") + name +
                                " must be positive, got " + std::to_string(value));
  }
}

}  // namespace

EdsBenchmarkResult RunEdsBenchmark(const EdsBenchmarkConfig& config) {
  CheckPositive("batch_envs", config.batch_envs);
  CheckPositive("seq_len", config.seq_len);
  CheckPositive("seq_batch", config.seq_batch);
  CheckPositive("single_repeats", config.single_repeats);
  CheckPositive("batch_repeats", config.batch_repeats);
  CheckPositive("train_repeats", config.train_repeats);
  CheckPositive("gemm_repeats", config.gemm_repeats);
  CheckPositive("blocks", config.blocks);
  const EdsConfig& c = config.model;
  c.Validate();
  const OmpThreadsGuard one_thread(1);
  std::mt19937_64 rng(config.seed);

  EdsBenchmarkResult result;
  result.threads = Eigen::nbThreads();

  // Inference: frames with plausible ranges (metres); the values do not change the work.
  auto time_inference = [&](int envs, int repeats) {
    EdsInference inference(std::make_unique<EdsModel>(c, config.seed), envs);
    const Matrix depth = Uniform(c.depth.raw_dim(), envs, 0.3, 3.0, rng);  // (raw_dim x E)
    const Matrix lidar = Uniform(c.lidar.raw_dim(), envs, 0.3, 3.0, rng);  // (raw_dim x E)
    const Matrix state = Uniform(c.state_dim, envs, -1.0, 1.0, rng);       // (state_dim x E)
    const Matrix* d = c.use_depth ? &depth : nullptr;
    const Matrix* l = c.use_lidar ? &lidar : nullptr;
    return TimeBest([&] { inference.Step(d, l, state); }, repeats, config.blocks);
  };
  {
    const EdsModel probe(c, config.seed);
    result.encoder_macs_per_frame = probe.EncoderMacsPerFrame();
    result.reconstructor_macs_per_frame = probe.ReconstructorMacsPerFrame();
  }
  const Timing single = time_inference(1, config.single_repeats);
  result.infer_ms_single = single.cpu_ms;
  result.infer_ms_single_wall = single.wall_ms;
  const Timing batch = time_inference(config.batch_envs, config.batch_repeats);
  result.infer_ms_batch = batch.cpu_ms;
  result.infer_ms_batch_wall = batch.wall_ms;

  // Stage-2 training step on precomputed latents (frozen encoders).
  const int steps = config.seq_len, b = config.seq_batch, tb = steps * b;
  EdsModel model(c, config.seed + 1);
  const Matrix latents = Uniform(c.latent_total(), tb, -1.0, 1.0, rng);  // (latent_total x T*B)
  const Matrix state = Uniform(c.state_dim, tb, -1.0, 1.0, rng);         // (state_dim x T*B)
  const Matrix target = Uniform(c.num_points(), tb, -0.1, 0.1, rng);     // (num_points x T*B)
  const Matrix h0 = Matrix::Zero(model.state_dim(), b);                  // (layers*hidden x B)
  const Matrix prev0 = Matrix::Zero(c.num_points(), b);                  // (num_points x B)
  Matrix grad;                                                            // (num_points x T*B)
  nn::AdamW optimizer(model.Parameters());
  const Timing train = TimeBest(
      [&] {
        optimizer.ZeroGrad();
        nn::MseLoss(model.ForwardSequence(latents, state, steps, h0, prev0), target, &grad);
        model.BackwardSequence(grad);
        optimizer.Step();
      },
      config.train_repeats, config.blocks);
  result.train_step_ms = train.cpu_ms;
  result.train_step_ms_wall = train.wall_ms;
  result.train_samples_per_s = b / train.cpu_ms * 1e3;
  result.train_flops_per_sequence = 6.0 * result.reconstructor_macs_per_frame * steps;
  const double recomputed_macs =
      static_cast<double>(c.fusion_input_dim()) * c.reconstructor.fusion_dim +
      static_cast<double>(c.reconstructor.gru_hidden) * c.reconstructor.head_hidden +
      static_cast<double>(c.reconstructor.head_hidden) * c.num_points();
  result.executed_train_flops_per_sequence =
      result.train_flops_per_sequence + 2.0 * recomputed_macs * steps;
  result.gflops = result.train_flops_per_sequence * b / train.cpu_ms * 1e-6;
  result.executed_gflops = result.executed_train_flops_per_sequence * b / train.cpu_ms * 1e-6;

  result.gemm_peak_gflops =
      GemmGflops(TrainingGemms(c, steps, b), config.gemm_repeats, config.blocks, rng);
  result.gemm_square_gflops =
      GemmGflops({{512, 512, 512, false, false, 1}}, config.gemm_repeats, config.blocks, rng);
  return result;
}

}  // namespace hmloco::eds
