#include "policy/nn/activation.h"

#include <stdexcept>

#include "policy/nn/elu.h"
#include "policy/nn/relu.h"
#include "policy/nn/tanh.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

bool IsActivationName(const std::string& name) {
  return name == "elu" || name == "relu" || name == "tanh" || name == "identity";
}

std::unique_ptr<Module> MakeActivation(const std::string& name) {
  if (name == "elu") return std::make_unique<Elu>();
  if (name == "relu") return std::make_unique<Relu>();
  if (name == "tanh") return std::make_unique<Tanh>();
  if (name == "identity") return nullptr;
  throw std::invalid_argument("unknown activation '" + name +
                              "' (expected one of: elu, relu, tanh, identity)");
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
