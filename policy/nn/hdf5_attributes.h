// Scalar HDF5 attributes on a group, dataset or file: one set of helpers for every file hmloco
// writes (checkpoints, policies, datasets, EDS models). Writing replaces an attribute of that name;
// strings are variable-length UTF-8 (h5py returns str), so long texts such as a resolved config
// fit. Reading throws std::runtime_error naming `source` (the file) and the attribute when it is
// absent or of another type; a double may be read from an integer attribute.
#pragma once

#include <H5Cpp.h>

#include <cstdint>
#include <string>

namespace hmloco {

bool HasAttribute(const H5::H5Object& object, const std::string& name);
void WriteStringAttribute(H5::H5Object& object, const std::string& name, const std::string& value);
void WriteDoubleAttribute(H5::H5Object& object, const std::string& name, double value);
void WriteIntAttribute(H5::H5Object& object, const std::string& name, int64_t value);
std::string ReadStringAttribute(const H5::H5Object& object, const std::string& name,
                                const std::string& source);
double ReadDoubleAttribute(const H5::H5Object& object, const std::string& name,
                           const std::string& source);
int64_t ReadIntAttribute(const H5::H5Object& object, const std::string& name,
                         const std::string& source);

}  // namespace hmloco
