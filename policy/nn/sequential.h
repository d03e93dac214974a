// A chain of modules. Parameter names are prefixed with the child's index, as in PyTorch's
// nn.Sequential: "0.weight", "0.bias", "2.weight", ...
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "policy/nn/module.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

class Sequential : public Module {
 public:
  Sequential() = default;

  // Appends a module and returns it.
  Module& Add(std::unique_ptr<Module> module);
  template <typename T, typename... Args>
  T& Emplace(Args&&... args) {
    auto module = std::make_unique<T>(std::forward<Args>(args)...);
    T& ref = *module;
    Add(std::move(module));
    return ref;
  }

  // An empty Sequential returns its argument.
  const Matrix& Forward(const Matrix& x) override;
  const Matrix& Backward(const Matrix& grad_out) override;
  std::vector<Param> Parameters() override;
  std::string TypeName() const override { return "Sequential"; }

  int size() const { return static_cast<int>(modules_.size()); }
  Module& at(int i) { return *modules_.at(i); }
  const Module& at(int i) const { return *modules_.at(i); }

 private:
  std::vector<std::unique_ptr<Module>> modules_;
};

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
