#include "perception/dataset/hdf5_attributes.h"

#include <stdexcept>

namespace hmloco {
namespace {

H5::Attribute Recreate(H5::H5Object& object, const std::string& name, const H5::DataType& type) {
  if (object.attrExists(name)) object.removeAttr(name);
  return object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
}

H5::Attribute Open(const H5::H5Object& object, const std::string& name, const std::string& file) {
  if (!object.attrExists(name)) {
    throw std::runtime_error(file + ": missing attribute '" + name + "'");
  }
  return object.openAttribute(name);
}

}  // namespace

void WriteIntAttribute(H5::H5Object& object, const std::string& name, int64_t value) {
  Recreate(object, name, H5::PredType::STD_I64LE).write(H5::PredType::NATIVE_INT64, &value);
}

void WriteDoubleAttribute(H5::H5Object& object, const std::string& name, double value) {
  Recreate(object, name, H5::PredType::IEEE_F64LE).write(H5::PredType::NATIVE_DOUBLE, &value);
}

void WriteStringAttribute(H5::H5Object& object, const std::string& name,
                          const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  Recreate(object, name, type).write(type, value);
}

bool HasAttribute(const H5::H5Object& object, const std::string& name) {
  return object.attrExists(name);
}

int64_t ReadIntAttribute(const H5::H5Object& object, const std::string& name,
                         const std::string& file) {
  int64_t v = 0;
  Open(object, name, file).read(H5::PredType::NATIVE_INT64, &v);
  return v;
}

double ReadDoubleAttribute(const H5::H5Object& object, const std::string& name,
                           const std::string& file) {
  double v = 0;
  Open(object, name, file).read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

std::string ReadStringAttribute(const H5::H5Object& object, const std::string& name,
                                const std::string& file) {
  H5::Attribute a = Open(object, name, file);
  std::string v;
  a.read(a.getStrType(), v);
  return v;
}

}  // namespace hmloco
