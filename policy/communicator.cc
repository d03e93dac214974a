#include "policy/communicator.h"

#include <algorithm>

namespace hmloco {

Communicator& SingleProcessCommunicator() {
  static SingleProcess single;
  return single;
}

void AverageGradients(Communicator& comm, const std::vector<nn::Param>& params,
                      std::vector<float>* scratch) {
  if (!comm.distributed()) return;
  size_t total = 0;
  for (const nn::Param& p : params) total += static_cast<size_t>(p.grad->size());
  scratch->resize(total);
  float* out = scratch->data();
  for (const nn::Param& p : params) {
    std::copy(p.grad->data(), p.grad->data() + p.grad->size(), out);
    out += p.grad->size();
  }
  comm.Sum(scratch->data(), static_cast<int>(total));
  const float inv = 1.0f / static_cast<float>(comm.size());
  const float* in = scratch->data();
  for (const nn::Param& p : params) {
    for (Eigen::Index i = 0; i < p.grad->size(); ++i) p.grad->data()[i] = in[i] * inv;
    in += p.grad->size();
  }
}

void BroadcastParameterValues(Communicator& comm, const std::vector<nn::Param>& params) {
  if (!comm.distributed()) return;
  for (const nn::Param& p : params) comm.Broadcast(p.value->data(), static_cast<int>(p.value->size()));
}

}  // namespace hmloco
