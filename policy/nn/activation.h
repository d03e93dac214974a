// Activation modules by name, for configs: "elu", "relu", "tanh", "identity".
#pragma once

#include <memory>
#include <string>

#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

// The activation module for `name`; nullptr for "identity" (no module is inserted). Throws
// std::invalid_argument naming an unknown activation and the accepted names.
std::unique_ptr<Module> MakeActivation(const std::string& name);

// Whether MakeActivation accepts `name`.
bool IsActivationName(const std::string& name);

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
