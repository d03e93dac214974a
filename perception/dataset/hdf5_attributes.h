// Scalar HDF5 attributes of the perception dataset files (create or overwrite; read with a
// message naming the file and attribute).
#pragma once

#include <H5Cpp.h>

#include <cstdint>
#include <string>

namespace hmloco {

void WriteIntAttribute(H5::H5Object& object, const std::string& name, int64_t value);
void WriteDoubleAttribute(H5::H5Object& object, const std::string& name, double value);
void WriteStringAttribute(H5::H5Object& object, const std::string& name, const std::string& value);

bool HasAttribute(const H5::H5Object& object, const std::string& name);
// Throw std::runtime_error("<file>: missing attribute '<name>'") when absent.
int64_t ReadIntAttribute(const H5::H5Object& object, const std::string& name,
                         const std::string& file);
double ReadDoubleAttribute(const H5::H5Object& object, const std::string& name,
                           const std::string& file);
std::string ReadStringAttribute(const H5::H5Object& object, const std::string& name,
                                const std::string& file);

}  // namespace hmloco
