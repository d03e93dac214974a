#include "policy/nn/optimizer_io.h"

#include <stdexcept>

#include "policy/nn/hdf5_io.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

void SaveOptimizerState(H5::Group& group, Adam& optimizer) {
  SaveTensors(group, optimizer.StateTensors());
  WriteStringAttribute(group, "optimizer", optimizer.Name());
  WriteIntAttribute(group, "step", optimizer.step_count());
  WriteDoubleAttribute(group, "lr", optimizer.learning_rate());
  WriteIntAttribute(group, "format_version", kParameterFormatVersion);
}

void LoadOptimizerState(const H5::Group& group, Adam& optimizer, const std::string& source) {
  const std::string kind = ReadStringAttribute(group, "optimizer", source);
  if (kind != optimizer.Name()) {
    throw std::runtime_error(source + ": group '" + group.getObjName() + "' holds " + kind +
                             " state, the optimizer is " + optimizer.Name());
  }
  const int64_t step = ReadIntAttribute(group, "step", source);
  const double lr = ReadDoubleAttribute(group, "lr", source);
  LoadTensors(group, optimizer.StateTensors(), source, /*allow_extra=*/false);
  optimizer.set_step_count(step);
  optimizer.set_learning_rate(lr);
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
