// HDF5 I/O of network parameters and of the small named arrays and attributes that checkpoints
// hold (optimizer state, normalizer statistics, config text).
//
// Layout, readable with h5py: a module's parameters are datasets in one group (the caller picks
// the group, e.g. "actor"), each named after the parameter path ("0.weight", "0.bias", ...),
// plus the group attributes `format_version` (int, kParameterFormatVersion) and `module_type`
// (TypeName()). A parameter is stored in PyTorch's shape (Param::torch_shape) with its elements
// in HDF5's row-major order, so h5py reads a Linear weight as (out, in), a bias as (out,) and a
// convolution weight as (C_out, C_in, k, k), each as torch's state_dict holds it; a convolution
// weight carries its kernel_size / stride / padding / circular_width as integer attributes.
// format_version 1 stored every parameter in its matrix shape (a bias (out, 1), a convolution
// weight (C_out, C_in*k*k)), which still loads. Other matrices (optimizer state) are 2-D
// (rows, cols); vectors are 1-D. Data are written in the writer's Scalar
// (float32 from hmloco_nn_f32, float64 from hmloco_nn_f64); any float dataset is converted on
// read, so both builds read both.
//
// Read errors throw std::runtime_error naming `source` (the file name, passed by the caller),
// the dataset path and, for shapes, the expected and found shape. Every float read is checked:
// a NaN or Inf is an error naming the dataset and the element.
#pragma once

#include <H5Cpp.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "policy/nn/hdf5_attributes.h"
#include "policy/nn/module.h"
#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

// 1: every parameter in its matrix shape. 2: PyTorch shapes and convolution settings.
inline constexpr int kParameterFormatVersion = 2;

using NamedTensor = std::pair<std::string, Matrix*>;

// Writes module.Parameters() values and the format attributes into group (overwriting
// datasets of the same name).
void SaveParameters(H5::Group& group, Module& module);
// Reads every parameter of module from group. Throws if the format version is missing or newer,
// a dataset is missing, a shape differs, or the group holds a dataset that is not a parameter.
void LoadParameters(const H5::Group& group, Module& module, const std::string& source);

// Parameters without the group's format attributes (e.g. a GRU held by a larger model): each
// dataset in the Param's torch shape with its settings as integer attributes.
void SaveParameterTensors(H5::Group& group, const std::vector<Param>& params);
// Reads them back (every dataset must be one of params). A dataset may hold the torch shape or,
// as format_version 1 wrote it, the matrix shape (a bias (out, 1), a convolution weight
// (C_out, C_in*k*k)): the elements are the same. A recorded setting that differs from the
// layer's (another stride, say) is an error naming the dataset.
void LoadParameterTensors(const H5::Group& group, const std::vector<Param>& params,
                          const std::string& source);
// One parameter dataset into *dst (shaped as p.value), with the checks above.
void ReadParamInto(const H5::Group& group, const Param& p, const std::string& source,
                   Matrix* dst);

// Any named matrices (e.g. Adam::StateTensors()), in their matrix shapes, without format
// attributes. With
// allow_extra = false a dataset in group that is not in `tensors` is an error.
void SaveTensors(H5::Group& group, const std::vector<NamedTensor>& tensors);
void LoadTensors(const H5::Group& group, const std::vector<NamedTensor>& tensors,
                 const std::string& source, bool allow_extra = false);

// Single datasets. Writing replaces a dataset of the same name.
void WriteMatrix(H5::Group& group, const std::string& name, const Eigen::MatrixXf& m);
void WriteMatrix(H5::Group& group, const std::string& name, const Eigen::MatrixXd& m);
void WriteVector(H5::Group& group, const std::string& name, const Eigen::VectorXf& v);
void WriteVector(H5::Group& group, const std::string& name, const Eigen::VectorXd& v);
// Expressions (blocks, products, casts) are evaluated in their own scalar type first.
template <typename Derived>
void WriteMatrix(H5::Group& group, const std::string& name, const Eigen::MatrixBase<Derived>& m) {
  WriteMatrix(group, name,
              Eigen::Matrix<typename Derived::Scalar, Eigen::Dynamic, Eigen::Dynamic>(m));
}
template <typename Derived>
void WriteVector(H5::Group& group, const std::string& name, const Eigen::MatrixBase<Derived>& v) {
  WriteVector(group, name, Eigen::Matrix<typename Derived::Scalar, Eigen::Dynamic, 1>(v));
}
// Reads a 2-D dataset (any shape) / a 1-D dataset, converting to T (float or double).
template <typename T = Scalar>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> ReadMatrix(const H5::Group& group,
                                                            const std::string& name,
                                                            const std::string& source);
template <typename T = Scalar>
Eigen::Matrix<T, Eigen::Dynamic, 1> ReadVector(const H5::Group& group, const std::string& name,
                                               const std::string& source);
// Reads a 2-D dataset into *dst, whose current shape is the expected one.
void ReadMatrixInto(const H5::Group& group, const std::string& name, const std::string& source,
                    Matrix* dst);

// The scalar attribute helpers (policy/nn/hdf5_attributes.h), also under this namespace.
using ::hmloco::HasAttribute;
using ::hmloco::ReadDoubleAttribute;
using ::hmloco::ReadIntAttribute;
using ::hmloco::ReadStringAttribute;
using ::hmloco::WriteDoubleAttribute;
using ::hmloco::WriteIntAttribute;
using ::hmloco::WriteStringAttribute;

// Opens group `name` under parent, creating it when absent.
H5::Group OpenOrCreateGroup(H5::Group& parent, const std::string& name);

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
