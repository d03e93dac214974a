// Adam/AdamW state in HDF5 (for checkpoints and --resume): the moment tensors as datasets named
// "<param>.exp_avg" / "<param>.exp_avg_sq" in group, plus attributes `optimizer` ("Adam" or
// "AdamW"), `step` (int), `lr` (double) and `format_version`.
#pragma once

#include <H5Cpp.h>

#include <string>

#include "policy/nn/adam.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

void SaveOptimizerState(H5::Group& group, Adam& optimizer);
// Restores the moments, the step count and the learning rate. Throws std::runtime_error
// (naming source) when the optimizer kind, a tensor name or a shape differs.
void LoadOptimizerState(const H5::Group& group, Adam& optimizer, const std::string& source);

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
