// Gated recurrent units with PyTorch's equations (torch.nn.GRU), gates in the order r, z, n:
//   r  = sigmoid(W_ir x + b_ir + W_hr h + b_hr)
//   z  = sigmoid(W_iz x + b_iz + W_hz h + b_hz)
//   n  = tanh(W_in x + b_in + r .* (W_hn h + b_hn))
//   h' = (1 - z) .* n + z .* h
// weight_ih (3H x in) and weight_hh (3H x H) stack the r, z, n blocks by rows, as PyTorch's
// weight_ih_l0 / weight_hh_l0; biases (3H x 1). Initialization as PyTorch: every tensor
// ~ U(-1/sqrt(H), 1/sqrt(H)), drawn in the order weight_ih, weight_hh, bias_ih, bias_hh.
//
// Sequences are step-major column blocks: a sequence of T steps of a batch of B is one
// (dim x T*B) matrix whose columns [t*B, (t+1)*B) are step t. Training runs the forward pass over
// a sequence (all at once, or step by step when the next input depends on the last output),
// caching every step, then Backward takes dLoss/dOutput at every step (H x T*B) and returns
// dLoss/dInput at every step, the gradient of the initial state, and accumulates (+=) parameter
// gradients (backpropagation through time). Step() is the inference path: one step with the
// state carried by the caller, no caching; it allocates only when the batch size changes.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

using ConstMatrixRef = Eigen::Ref<const Matrix>;
using MatrixRef = Eigen::Ref<Matrix>;

// One GRU layer.
class GruCell {
 public:
  GruCell(int input_dim, int hidden_dim, std::mt19937_64& rng);

  // Starts a sequence of `steps` steps from h0 (H x B) for step-by-step training.
  void Begin(int steps, const ConstMatrixRef& h0);
  // Step t (0-based, in order) of the sequence begun: x_t (in x B) -> h_{t+1} (H x B), a view
  // valid until the next Begin/ForwardSequence.
  Matrix::ConstColsBlockXpr ForwardStep(int t, const ConstMatrixRef& x_t);
  // The whole sequence at once: x (in x T*B), h0 (H x B) -> outputs (H x T*B). The input
  // projection of all steps is one GEMM.
  Matrix::ConstColsBlockXpr ForwardSequence(const ConstMatrixRef& x, int steps,
                                            const ConstMatrixRef& h0);
  // Outputs h_1..h_T (H x T*B) of the last sequence.
  Matrix::ConstColsBlockXpr outputs() const;
  // h_{t+1} (H x B), the output of step t.
  Matrix::ConstColsBlockXpr output(int t) const;
  // The last state h_T (H x B).
  Matrix::ConstColsBlockXpr final_state() const;

  // grad_out: dLoss/dh_t for t = 1..T (H x T*B); grad_final: an extra dLoss/dh_T (H x B) or
  // null. Returns dLoss/dx (in x T*B); grad_h0() is then dLoss/dh0 (H x B).
  const Matrix& Backward(const ConstMatrixRef& grad_out, const Matrix* grad_final = nullptr);
  const Matrix& grad_h0() const { return grad_h0_; }

  // Inference: h (H x B) <- GRU(x (in x B), h), without caching.
  void Step(const ConstMatrixRef& x, MatrixRef h);

  // "weight_ih", "weight_hh", "bias_ih", "bias_hh" with `suffix` appended ("_l0").
  std::vector<Param> Parameters(const std::string& suffix = "");
  void ZeroGrad();
  std::string TypeName() const { return "GRUCell"; }

  int input_dim() const { return static_cast<int>(weight_ih_.cols()); }
  int hidden_dim() const { return hidden_; }
  int steps() const { return steps_; }
  int batch() const { return batch_; }
  Matrix& weight_ih() { return weight_ih_; }
  Matrix& weight_hh() { return weight_hh_; }
  Matrix& bias_ih() { return bias_ih_; }
  Matrix& bias_hh() { return bias_hh_; }

 private:
  // Gates of step t from its input projection gi (3H x B), reading h_t and writing h_{t+1}.
  void Gates(int t, const ConstMatrixRef& gi);

  int hidden_;
  Matrix weight_ih_, weight_hh_;            // (3H x in), (3H x H)
  Matrix bias_ih_, bias_hh_;                // (3H x 1)
  Matrix weight_ih_grad_, weight_hh_grad_;  // shaped like the weights
  Matrix bias_ih_grad_, bias_hh_grad_;      // (3H x 1)

  int steps_ = 0, batch_ = 0;
  Matrix x_;          // (in x T*B) inputs of the sequence
  Matrix h_;          // (H x (T+1)*B) h_0 .. h_T
  Matrix r_, z_, n_;  // (H x T*B) gate values
  Matrix ghn_;        // (H x T*B) W_hn h + b_hn
  Matrix gi_;         // (3H x T*B) input projections (ForwardSequence) or (3H x B) (ForwardStep)
  Matrix gh_;         // (3H x B)
  Matrix dgi_, dgh_;  // (3H x T*B) gradients of the input / hidden projections
  Matrix dh_;         // (H x B) gradient carried back through time
  Matrix grad_x_;     // (in x T*B)
  Matrix grad_h0_;    // (H x B)
  Matrix step_gi_, step_gh_;  // (3H x B) inference workspace
};

// A stack of GRU layers (torch.nn.GRU(num_layers=L)); layer l > 0 reads layer l-1's output.
// The state of all layers is one (L*H x B) matrix, layer l in rows [l*H, (l+1)*H).
class Gru {
 public:
  Gru(int input_dim, int hidden_dim, int num_layers, std::mt19937_64& rng);

  void Begin(int steps, const ConstMatrixRef& h0);  // h0 (L*H x B)
  // x_t (in x B) -> top layer's h_{t+1} (H x B).
  Matrix::ConstColsBlockXpr ForwardStep(int t, const ConstMatrixRef& x_t);
  // x (in x T*B) -> top layer's outputs (H x T*B); layer by layer, one input GEMM per layer.
  Matrix::ConstColsBlockXpr ForwardSequence(const ConstMatrixRef& x, int steps,
                                            const ConstMatrixRef& h0);
  Matrix::ConstColsBlockXpr outputs() const { return layers_.back().outputs(); }
  // (L*H x B) state after the last step.
  const Matrix& final_state();

  // grad_out (H x T*B): dLoss/d(top output) at every step; grad_final (L*H x B) or null.
  // Returns dLoss/dx (in x T*B); grad_h0() (L*H x B).
  const Matrix& Backward(const ConstMatrixRef& grad_out, const Matrix* grad_final = nullptr);
  const Matrix& grad_h0() const { return grad_h0_; }

  // Inference: state (L*H x B) advanced by one step of x (in x B); returns the top layer's new
  // state (H x B), a view into *state.
  Eigen::Block<Matrix> Step(const ConstMatrixRef& x, Matrix* state);

  // PyTorch's names: weight_ih_l0, weight_hh_l0, bias_ih_l0, bias_hh_l0, weight_ih_l1, ...
  std::vector<Param> Parameters();
  void ZeroGrad();
  std::string TypeName() const { return "GRU"; }

  int input_dim() const { return layers_.front().input_dim(); }
  int hidden_dim() const { return layers_.front().hidden_dim(); }
  int num_layers() const { return static_cast<int>(layers_.size()); }
  int state_dim() const { return num_layers() * hidden_dim(); }
  GruCell& layer(int l) { return layers_.at(l); }

 private:
  std::vector<GruCell> layers_;
  Matrix final_state_;  // (L*H x B)
  Matrix grad_h0_;      // (L*H x B)
  Matrix grad_final_;   // (H x B) one layer's share of grad_final
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
