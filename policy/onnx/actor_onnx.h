// The actor of a policy as an ONNX model (opset 13, IR version 7), for deployment runtimes
// (onnxruntime, TensorRT, ...): input "obs" (batch x actor_obs_dim, float32, the observation
// after the terms' scales, as the env hands it to the policy), output "actions" (batch x
// action_dim): the deterministic action of hmloco's eval (ActorCritic::ActInference). The
// normalizer is part of the graph when the actor's observations are normalized: Sub(mean),
// Mul(1 / sqrt(var + eps)), Clip(-clip, clip), with the float32 values hmloco uses. Then one Gemm
// (weights as stored, transB = 1) per layer and the activation between layers. `metadata` goes to
// the model's metadata_props (e.g. the observation layout and the control law, so the file says
// what its input and output mean).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "policy/actor_critic.h"

namespace hmloco::onnx {

// Throws std::invalid_argument for an activation ONNX has no operator for here.
std::string ActorToOnnx(const ActorCritic& policy,
                        const std::vector<std::pair<std::string, std::string>>& metadata);

}  // namespace hmloco::onnx
