#include "policy/nn/hdf5_io.h"

#include <cmath>
#include <set>
#include <stdexcept>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {
namespace {

template <typename T>
const H5::PredType& MemType();
template <>
const H5::PredType& MemType<float>() {
  return H5::PredType::NATIVE_FLOAT;
}
template <>
const H5::PredType& MemType<double>() {
  return H5::PredType::NATIVE_DOUBLE;
}
template <typename T>
const H5::PredType& FileType();
template <>
const H5::PredType& FileType<float>() {
  return H5::PredType::IEEE_F32LE;
}
template <>
const H5::PredType& FileType<double>() {
  return H5::PredType::IEEE_F64LE;
}

std::string ObjectPath(const H5::H5Object& object, const std::string& name) {
  std::string path = object.getObjName();
  if (path.empty() || path.back() != '/') path += '/';
  return path + name;
}

std::string ShapeText(const std::vector<hsize_t>& dims) {
  std::string s = "(";
  for (size_t i = 0; i < dims.size(); ++i) {
    if (i > 0) s += ", ";
    s += std::to_string(dims[i]);
  }
  if (dims.size() == 1) s += ",";
  return s + ")";
}

[[noreturn]] void Fail(const std::string& source, const std::string& message) {
  throw std::runtime_error(source + ": " + message);
}

template <typename T>
void WriteArray(H5::Group& group, const std::string& name, const T* row_major,
                const std::vector<hsize_t>& dims) {
  if (group.nameExists(name)) group.unlink(name);
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DataSet dataset = group.createDataSet(name, FileType<T>(), space);
  dataset.write(row_major, MemType<T>());
}

template <typename T>
void WriteMatrixT(H5::Group& group, const std::string& name,
                  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& m) {
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major = m;
  WriteArray<T>(group, name, row_major.data(),
                {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())});
}

// Opens dataset `name`, checks it holds floats, returns it and its dims.
H5::DataSet OpenFloatDataset(const H5::Group& group, const std::string& name,
                             const std::string& source, std::vector<hsize_t>* dims) {
  const std::string path = ObjectPath(group, name);
  if (!group.nameExists(name) || group.childObjType(name) != H5O_TYPE_DATASET) {
    Fail(source, "missing dataset '" + path + "'");
  }
  H5::DataSet dataset = group.openDataSet(name);
  if (dataset.getTypeClass() != H5T_FLOAT) {
    Fail(source, "dataset '" + path + "' does not hold floating-point values");
  }
  const H5::DataSpace space = dataset.getSpace();
  dims->assign(static_cast<size_t>(space.getSimpleExtentNdims()), 0);
  space.getSimpleExtentDims(dims->data());
  return dataset;
}

// A NaN or Inf in a model file (a corrupted file, or a training that diverged) would otherwise
// load silently and surface as NaN actions or losses far from its cause.
template <typename T>
void RequireFinite(const T* values, hsize_t count, hsize_t cols, const std::string& source,
                   const std::string& path) {
  for (hsize_t k = 0; k < count; ++k) {
    if (std::isfinite(values[k])) continue;
    const std::string where = cols > 0 ? "(" + std::to_string(k / cols) + ", " +
                                             std::to_string(k % cols) + ")"
                                       : "[" + std::to_string(k) + "]";
    Fail(source, "dataset '" + path + "' holds a non-finite value (" +
                     std::to_string(values[k]) + ") at " + where);
  }
}

template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> ReadRowMajor(const H5::DataSet& dataset,
                                                              hsize_t rows, hsize_t cols,
                                                              const std::string& source,
                                                              const std::string& path) {
  Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major(rows, cols);
  if (row_major.size() > 0) dataset.read(row_major.data(), MemType<T>());
  RequireFinite(row_major.data(), rows * cols, cols, source, path);
  return row_major;
}


}  // namespace

void WriteMatrix(H5::Group& group, const std::string& name, const Eigen::MatrixXf& m) {
  WriteMatrixT<float>(group, name, m);
}
void WriteMatrix(H5::Group& group, const std::string& name, const Eigen::MatrixXd& m) {
  WriteMatrixT<double>(group, name, m);
}
void WriteVector(H5::Group& group, const std::string& name, const Eigen::VectorXf& v) {
  WriteArray<float>(group, name, v.data(), {static_cast<hsize_t>(v.size())});
}
void WriteVector(H5::Group& group, const std::string& name, const Eigen::VectorXd& v) {
  WriteArray<double>(group, name, v.data(), {static_cast<hsize_t>(v.size())});
}

template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic> ReadMatrix(const H5::Group& group,
                                                            const std::string& name,
                                                            const std::string& source) {
  std::vector<hsize_t> dims;
  const H5::DataSet dataset = OpenFloatDataset(group, name, source, &dims);
  if (dims.size() != 2) {
    Fail(source, "dataset '" + ObjectPath(group, name) + "' has shape " + ShapeText(dims) +
                     ", expected a 2-D matrix");
  }
  return ReadRowMajor<T>(dataset, dims[0], dims[1], source, ObjectPath(group, name));
}

template <typename T>
Eigen::Matrix<T, Eigen::Dynamic, 1> ReadVector(const H5::Group& group, const std::string& name,
                                               const std::string& source) {
  std::vector<hsize_t> dims;
  const H5::DataSet dataset = OpenFloatDataset(group, name, source, &dims);
  if (dims.size() != 1) {
    Fail(source, "dataset '" + ObjectPath(group, name) + "' has shape " + ShapeText(dims) +
                     ", expected a 1-D vector");
  }
  Eigen::Matrix<T, Eigen::Dynamic, 1> v(dims[0]);
  if (v.size() > 0) dataset.read(v.data(), MemType<T>());
  RequireFinite(v.data(), dims[0], 0, source, ObjectPath(group, name));
  return v;
}

template Eigen::MatrixXf ReadMatrix<float>(const H5::Group&, const std::string&,
                                           const std::string&);
template Eigen::MatrixXd ReadMatrix<double>(const H5::Group&, const std::string&,
                                            const std::string&);
template Eigen::VectorXf ReadVector<float>(const H5::Group&, const std::string&,
                                           const std::string&);
template Eigen::VectorXd ReadVector<double>(const H5::Group&, const std::string&,
                                            const std::string&);

void ReadMatrixInto(const H5::Group& group, const std::string& name, const std::string& source,
                    Matrix* dst) {
  ReadParamInto(group, {name, dst}, source, dst);
}

namespace {

std::vector<hsize_t> MatrixDims(const Matrix& m) {
  return {static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())};
}

// The shape a file stores p in: its torch shape when it has one, else the matrix's.
std::vector<hsize_t> FileDims(const Param& p) {
  if (p.torch_shape.empty()) return MatrixDims(*p.value);
  return {p.torch_shape.begin(), p.torch_shape.end()};
}

void CheckSettings(const H5::DataSet& dataset, const Param& p, const std::string& source,
                   const std::string& path) {
  for (const auto& [key, value] : p.settings) {
    if (!dataset.attrExists(key)) continue;  // format_version 1 recorded none
    const int64_t stored = ReadIntAttribute(dataset, key, source);
    if (stored != value) {
      Fail(source, "dataset '" + path + "' was written by a layer with " + key + " = " +
                       std::to_string(stored) + ", the model being loaded has " +
                       std::to_string(value));
    }
  }
}

// Names first (missing, then unexpected), shapes after: an architecture mismatch is reported
// as the missing layer rather than as the first differing shape. Everything is read into
// temporaries first, so a failure leaves the tensors unchanged.
void LoadParams(const H5::Group& group, const std::vector<Param>& params,
                const std::string& source, bool allow_extra) {
  std::set<std::string> expected;
  for (const Param& p : params) {
    expected.insert(p.name);
    if (!group.nameExists(p.name) || group.childObjType(p.name) != H5O_TYPE_DATASET) {
      Fail(source, "missing dataset '" + ObjectPath(group, p.name) + "'");
    }
  }
  if (!allow_extra) {
    for (hsize_t i = 0; i < group.getNumObjs(); ++i) {
      const std::string name = group.getObjnameByIdx(i);
      if (group.childObjType(name) == H5O_TYPE_DATASET && expected.count(name) == 0) {
        Fail(source, "unexpected dataset '" + ObjectPath(group, name) +
                         "' (not a tensor of the model being loaded)");
      }
    }
  }
  std::vector<Matrix> values;
  values.reserve(params.size());
  for (const Param& p : params) {
    values.push_back(Matrix(p.value->rows(), p.value->cols()));
    ReadParamInto(group, p, source, &values.back());
  }
  for (size_t i = 0; i < params.size(); ++i) *params[i].value = std::move(values[i]);
}

std::vector<Param> AsParams(const std::vector<NamedTensor>& tensors) {
  std::vector<Param> params;
  for (const auto& [name, m] : tensors) params.push_back({name, m, nullptr});
  return params;
}

}  // namespace

void ReadParamInto(const H5::Group& group, const Param& p, const std::string& source,
                   Matrix* dst) {
  std::vector<hsize_t> dims;
  const std::string path = ObjectPath(group, p.name);
  const H5::DataSet dataset = OpenFloatDataset(group, p.name, source, &dims);
  const std::vector<hsize_t> expected = FileDims(p);
  if (dims != expected && dims != MatrixDims(*dst)) {
    Fail(source, "dataset '" + path + "' has shape " + ShapeText(dims) + ", expected " +
                     ShapeText(expected));
  }
  CheckSettings(dataset, p, source, path);
  *dst = ReadRowMajor<Scalar>(dataset, dst->rows(), dst->cols(), source, path);
}

void SaveParameterTensors(H5::Group& group, const std::vector<Param>& params) {
  for (const Param& p : params) {
    const std::vector<hsize_t> dims = FileDims(p);
    hsize_t count = 1;
    for (hsize_t d : dims) count *= d;
    if (count != static_cast<hsize_t>(p.value->size())) {
      throw std::logic_error("parameter '" + p.name + "': torch shape " + ShapeText(dims) +
                             " does not hold its " + std::to_string(p.value->rows()) + " x " +
                             std::to_string(p.value->cols()) + " matrix");
    }
    const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major =
        *p.value;
    WriteArray<Scalar>(group, p.name, row_major.data(), dims);
    H5::DataSet dataset = group.openDataSet(p.name);
    for (const auto& [key, value] : p.settings) WriteIntAttribute(dataset, key, value);
  }
}

void LoadParameterTensors(const H5::Group& group, const std::vector<Param>& params,
                          const std::string& source) {
  LoadParams(group, params, source, /*allow_extra=*/false);
}

void SaveTensors(H5::Group& group, const std::vector<NamedTensor>& tensors) {
  for (const auto& [name, m] : tensors) WriteMatrix(group, name, *m);
}

void LoadTensors(const H5::Group& group, const std::vector<NamedTensor>& tensors,
                 const std::string& source, bool allow_extra) {
  LoadParams(group, AsParams(tensors), source, allow_extra);
}

void SaveParameters(H5::Group& group, Module& module) {
  SaveParameterTensors(group, module.Parameters());
  WriteIntAttribute(group, "format_version", kParameterFormatVersion);
  WriteStringAttribute(group, "module_type", module.TypeName());
}

void LoadParameters(const H5::Group& group, Module& module, const std::string& source) {
  const int64_t version = ReadIntAttribute(group, "format_version", source);
  if (version < 1 || version > kParameterFormatVersion) {
    Fail(source, "group '" + group.getObjName() + "' has format_version " +
                     std::to_string(version) + ", this build reads up to " +
                     std::to_string(kParameterFormatVersion));
  }
  LoadParams(group, module.Parameters(), source, /*allow_extra=*/false);
}

H5::Group OpenOrCreateGroup(H5::Group& parent, const std::string& name) {
  if (parent.nameExists(name)) return parent.openGroup(name);
  return parent.createGroup(name);
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
