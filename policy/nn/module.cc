#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

void Module::ZeroGrad() {
  for (Param& p : Parameters()) p.grad->setZero();
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
