// The layer interface. Forward caches what Backward needs; Backward takes dLoss/dOutput and
// returns dLoss/dInput, accumulating (+=) parameter gradients. Adding a layer is one file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

class Module {
 public:
  virtual ~Module() = default;
  // x: (in_dim x batch) -> (out_dim x batch). The returned reference stays valid until the next
  // Forward of this module.
  virtual const Matrix& Forward(const Matrix& x) = 0;
  // grad_out: (out_dim x batch) of the last Forward -> (in_dim x batch).
  virtual const Matrix& Backward(const Matrix& grad_out) = 0;
  // Named value/gradient pairs, with names prefixed by the submodule path ("0.weight").
  virtual std::vector<Param> Parameters() { return {}; }
  virtual std::string TypeName() const = 0;

  void ZeroGrad();
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
