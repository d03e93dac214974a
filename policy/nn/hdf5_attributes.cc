#include "policy/nn/hdf5_attributes.h"

#include <stdexcept>

namespace hmloco {
namespace {

H5::Attribute ReplaceAttribute(H5::H5Object& object, const std::string& name,
                               const H5::DataType& type) {
  if (object.attrExists(name)) object.removeAttr(name);
  return object.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
}

H5::Attribute OpenAttribute(const H5::H5Object& object, const std::string& name,
                            const std::string& source, H5T_class_t type_class) {
  if (!object.attrExists(name)) {
    throw std::runtime_error(source + ": " + "missing attribute '" + name + "' on '" + object.getObjName() + "'");
  }
  H5::Attribute attr = object.openAttribute(name);
  if (attr.getTypeClass() != type_class) {
    throw std::runtime_error(source + ": " + "attribute '" + name + "' on '" + object.getObjName() + "' has the wrong type");
  }
  return attr;
}

}  // namespace

bool HasAttribute(const H5::H5Object& object, const std::string& name) {
  return object.attrExists(name);
}

void WriteStringAttribute(H5::H5Object& object, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  ReplaceAttribute(object, name, type).write(type, value);
}

void WriteDoubleAttribute(H5::H5Object& object, const std::string& name, double value) {
  ReplaceAttribute(object, name, H5::PredType::IEEE_F64LE)
      .write(H5::PredType::NATIVE_DOUBLE, &value);
}

void WriteIntAttribute(H5::H5Object& object, const std::string& name, int64_t value) {
  ReplaceAttribute(object, name, H5::PredType::STD_I64LE).write(H5::PredType::NATIVE_INT64, &value);
}

std::string ReadStringAttribute(const H5::H5Object& object, const std::string& name,
                                const std::string& source) {
  H5::Attribute attr = OpenAttribute(object, name, source, H5T_STRING);
  std::string value;
  attr.read(attr.getStrType(), value);
  return value;
}

double ReadDoubleAttribute(const H5::H5Object& object, const std::string& name,
                           const std::string& source) {
  if (object.attrExists(name) && object.openAttribute(name).getTypeClass() == H5T_INTEGER) {
    return static_cast<double>(ReadIntAttribute(object, name, source));
  }
  double value = 0;
  OpenAttribute(object, name, source, H5T_FLOAT).read(H5::PredType::NATIVE_DOUBLE, &value);
  return value;
}

int64_t ReadIntAttribute(const H5::H5Object& object, const std::string& name,
                         const std::string& source) {
  int64_t value = 0;
  OpenAttribute(object, name, source, H5T_INTEGER).read(H5::PredType::NATIVE_INT64, &value);
  return value;
}

}  // namespace hmloco
