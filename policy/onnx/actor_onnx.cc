#include "policy/onnx/actor_onnx.h"

#include <Eigen/Core>
#include <stdexcept>

#include "policy/nn/linear.h"
#include "policy/nn/mlp.h"
#include "policy/onnx/protobuf_writer.h"

namespace hmloco::onnx {
namespace {

// Field numbers of onnx.proto (ONNX 1.12).
namespace model { enum { kIrVersion = 1, kProducerName = 2, kProducerVersion = 3, kDocString = 6,
                         kGraph = 7, kOpsetImport = 8, kMetadataProps = 14 }; }
namespace graph { enum { kNode = 1, kName = 2, kInitializer = 5, kInput = 11, kOutput = 12 }; }
namespace node { enum { kInput = 1, kOutput = 2, kName = 3, kOpType = 4, kAttribute = 5 }; }
namespace attribute { enum { kName = 1, kF = 2, kI = 3, kType = 20, kTypeFloat = 1, kTypeInt = 2 }; }
namespace tensor { enum { kDims = 1, kDataType = 2, kName = 8, kRawData = 9, kFloat = 1 }; }
constexpr int kIrVersion7 = 7;  // ONNX 1.8+, the IR of opset 13
constexpr int kOpset = 13;

// A float32 tensor from a column-major Eigen matrix, written row-major as ONNX stores it.
ProtoWriter Tensor(const std::string& name, const Eigen::MatrixXf& m, bool as_vector) {
  ProtoWriter t;
  if (as_vector) {
    t.Int(tensor::kDims, m.size());
  } else {
    t.Int(tensor::kDims, m.rows()).Int(tensor::kDims, m.cols());
  }
  t.Int(tensor::kDataType, tensor::kFloat).Bytes(tensor::kName, name);
  std::string raw;
  raw.reserve(4 * m.size());
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const float v = m(r, c);
      raw.append(reinterpret_cast<const char*>(&v), 4);
    }
  }
  t.Bytes(tensor::kRawData, raw);
  return t;
}

ProtoWriter Scalar(const std::string& name, float value) {
  ProtoWriter t;  // no dims: a 0-d tensor, as Clip's min / max are
  std::string raw(reinterpret_cast<const char*>(&value), 4);
  t.Int(tensor::kDataType, tensor::kFloat).Bytes(tensor::kName, name).Bytes(tensor::kRawData, raw);
  return t;
}

ProtoWriter Node(const std::string& op, const std::vector<std::string>& inputs,
                 const std::string& output, const std::vector<ProtoWriter>& attributes = {}) {
  ProtoWriter n;
  for (const std::string& in : inputs) n.Bytes(node::kInput, in);
  n.Bytes(node::kOutput, output).Bytes(node::kName, output).Bytes(node::kOpType, op);
  for (const ProtoWriter& a : attributes) n.Message(node::kAttribute, a);
  return n;
}

ProtoWriter IntAttribute(const std::string& name, int64_t value) {
  ProtoWriter a;
  a.Bytes(attribute::kName, name).Int(attribute::kI, value).Int(attribute::kType,
                                                                attribute::kTypeInt);
  return a;
}

ProtoWriter FloatAttribute(const std::string& name, float value) {
  ProtoWriter a;
  a.Bytes(attribute::kName, name).Float(attribute::kF, value).Int(attribute::kType,
                                                                  attribute::kTypeFloat);
  return a;
}

// A (batch x dim) float32 input or output; batch is symbolic.
ProtoWriter Value(const std::string& name, int dim) {
  ProtoWriter batch, width, shape, tensor_type, type, value;
  batch.Bytes(2, "batch");  // Dimension.dim_param
  width.Int(1, dim);        // Dimension.dim_value
  shape.Message(1, batch).Message(1, width);                   // TensorShapeProto.dim
  tensor_type.Int(1, tensor::kFloat).Message(2, shape);        // TypeProto.Tensor
  type.Message(1, tensor_type);                                // TypeProto.tensor_type
  value.Bytes(1, name).Message(2, type);                       // ValueInfoProto
  return value;
}

}  // namespace

std::string ActorToOnnx(const ActorCritic& policy,
                        const std::vector<std::pair<std::string, std::string>>& metadata) {
  const nn::Mlp& actor = policy.actor();
  const std::string& activation = actor.activation();
  const char* op = activation == "elu"    ? "Elu"
                   : activation == "relu" ? "Relu"
                   : activation == "tanh" ? "Tanh"
                   : activation == "identity" ? ""
                                              : nullptr;
  if (op == nullptr) throw std::invalid_argument("ONNX export: activation '" + activation + "'");

  ProtoWriter g;
  g.Bytes(graph::kName, "hmloco_actor");
  std::string x = "obs";
  if (const ObservationNormalizer* n = policy.actor_normalizer()) {
    // Exactly ObservationNormalizer::Normalize's float arithmetic.
    const Eigen::MatrixXf mean = n->mean().cast<float>();
    const Eigen::MatrixXf inv_std = (n->var().array() + n->epsilon()).rsqrt().cast<float>().matrix();
    g.Message(graph::kInitializer, Tensor("normalizer.mean", mean, true));
    g.Message(graph::kInitializer, Tensor("normalizer.inv_std", inv_std, true));
    g.Message(graph::kInitializer, Scalar("normalizer.clip_min", -static_cast<float>(n->clip())));
    g.Message(graph::kInitializer, Scalar("normalizer.clip_max", static_cast<float>(n->clip())));
    g.Message(graph::kNode, Node("Sub", {x, "normalizer.mean"}, "obs_centered"));
    g.Message(graph::kNode, Node("Mul", {"obs_centered", "normalizer.inv_std"}, "obs_scaled"));
    g.Message(graph::kNode, Node("Clip", {"obs_scaled", "normalizer.clip_min",
                                          "normalizer.clip_max"}, "obs_normalized"));
    x = "obs_normalized";
  }
  const std::vector<nn::Linear*>& layers = actor.linear_layers();
  for (size_t k = 0; k < layers.size(); ++k) {
    const std::string w = "actor." + std::to_string(2 * k) + ".weight";
    const std::string b = "actor." + std::to_string(2 * k) + ".bias";
    g.Message(graph::kInitializer, Tensor(w, layers[k]->weight(), false));
    g.Message(graph::kInitializer, Tensor(b, layers[k]->bias(), true));
    const bool last = k + 1 == layers.size();
    const std::string y = last ? "actions" : "linear" + std::to_string(k);
    g.Message(graph::kNode, Node("Gemm", {x, w, b}, y, {IntAttribute("transB", 1)}));
    x = y;
    if (!last && op[0] != '\0') {
      const std::string a = "hidden" + std::to_string(k);
      std::vector<ProtoWriter> attrs;
      if (activation == "elu") attrs.push_back(FloatAttribute("alpha", 1.0f));
      g.Message(graph::kNode, Node(op, {x}, a, attrs));
      x = a;
    }
  }
  g.Message(graph::kInput, Value("obs", actor.in_dim()));
  g.Message(graph::kOutput, Value("actions", actor.out_dim()));

  ProtoWriter opset;
  opset.Bytes(1, "").Int(2, kOpset);
  ProtoWriter m;
  m.Int(model::kIrVersion, kIrVersion7)
      .Bytes(model::kProducerName, "hmloco")
      .Bytes(model::kDocString,
             "The actor of a hmloco policy: obs (batch x actor_obs_dim, after the terms' "
             "scales) -> actions (batch x action_dim), the raw network output (no clip); the "
             "PD target is default_pos + action_scale * actions.")
      .Message(model::kGraph, g)
      .Message(model::kOpsetImport, opset);
  for (const auto& [key, value] : metadata) {
    ProtoWriter entry;
    entry.Bytes(1, key).Bytes(2, value);
    m.Message(model::kMetadataProps, entry);
  }
  return m.str();
}

}  // namespace hmloco::onnx
