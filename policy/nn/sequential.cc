#include "policy/nn/sequential.h"

#include <stdexcept>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

Module& Sequential::Add(std::unique_ptr<Module> module) {
  if (!module) throw std::invalid_argument("Sequential::Add: null module");
  modules_.push_back(std::move(module));
  return *modules_.back();
}

const Matrix& Sequential::Forward(const Matrix& x) {
  const Matrix* h = &x;
  for (auto& module : modules_) h = &module->Forward(*h);
  return *h;
}

const Matrix& Sequential::Backward(const Matrix& grad_out) {
  const Matrix* g = &grad_out;
  for (auto it = modules_.rbegin(); it != modules_.rend(); ++it) g = &(*it)->Backward(*g);
  return *g;
}

std::vector<Param> Sequential::Parameters() {
  std::vector<Param> params;
  for (size_t i = 0; i < modules_.size(); ++i) {
    for (Param& p : modules_[i]->Parameters()) {
      p.name = std::to_string(i) + "." + p.name;
      params.push_back(std::move(p));
    }
  }
  return params;
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
