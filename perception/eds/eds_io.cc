#include "perception/eds/eds_io.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "envs/config_error.h"
#include "policy/nn/hdf5_error.h"
#include "policy/nn/hdf5_io.h"

namespace hmloco::eds {
namespace {

std::string JoinInts(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i > 0) s += ',';
    s += std::to_string(v[i]);
  }
  return s;
}

std::vector<int> SplitInts(const std::string& s, const std::string& source) {
  std::vector<int> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      out.push_back(std::stoi(item));
    } catch (const std::exception&) {
      throw std::runtime_error(source + ": conv_channels '" + s + "' is not a list of integers");
    }
  }
  return out;
}

}  // namespace

void WriteModalityAttributes(H5::H5Object& object, const ModalityConfig& c) {
  nn::WriteStringAttribute(object, "name", c.name);
  nn::WriteIntAttribute(object, "raw_channels", c.raw_channels);
  nn::WriteIntAttribute(object, "raw_height", c.raw_height);
  nn::WriteIntAttribute(object, "raw_width", c.raw_width);
  nn::WriteIntAttribute(object, "downsample", c.downsample);
  nn::WriteIntAttribute(object, "circular_width", c.circular_width ? 1 : 0);
  nn::WriteDoubleAttribute(object, "input_offset", c.input_offset);
  nn::WriteDoubleAttribute(object, "input_scale", c.input_scale);
  nn::WriteStringAttribute(object, "conv_channels", JoinInts(c.conv_channels));
  nn::WriteIntAttribute(object, "latent_dim", c.latent_dim);
  nn::WriteStringAttribute(object, "activation", c.activation);
}

ModalityConfig ReadModalityAttributes(const H5::H5Object& object, const std::string& source) {
  ModalityConfig c;
  c.name = nn::ReadStringAttribute(object, "name", source);
  c.raw_channels = static_cast<int>(nn::ReadIntAttribute(object, "raw_channels", source));
  c.raw_height = static_cast<int>(nn::ReadIntAttribute(object, "raw_height", source));
  c.raw_width = static_cast<int>(nn::ReadIntAttribute(object, "raw_width", source));
  c.downsample = static_cast<int>(nn::ReadIntAttribute(object, "downsample", source));
  c.circular_width = nn::ReadIntAttribute(object, "circular_width", source) != 0;
  c.input_offset = nn::ReadDoubleAttribute(object, "input_offset", source);
  c.input_scale = nn::ReadDoubleAttribute(object, "input_scale", source);
  c.conv_channels = SplitInts(nn::ReadStringAttribute(object, "conv_channels", source), source);
  c.latent_dim = static_cast<int>(nn::ReadIntAttribute(object, "latent_dim", source));
  c.activation = nn::ReadStringAttribute(object, "activation", source);
  try {
    c.Validate("eds." + c.name);
  } catch (const ConfigError& e) {
    throw std::runtime_error(source + ": invalid architecture attributes: " + e.what());
  }
  return c;
}

void CheckFormat(const H5::H5Object& root, const std::string& format, const std::string& source) {
  if (!nn::HasAttribute(root, "format") ||
      nn::ReadStringAttribute(root, "format", source) != format) {
    throw std::runtime_error(source + ": not a " + format + " file (attribute 'format')");
  }
  const int64_t version = nn::ReadIntAttribute(root, "format_version", source);
  if (version > kEdsFormatVersion) {
    throw std::runtime_error(source + ": format_version " + std::to_string(version) +
                             " is newer than this build's " + std::to_string(kEdsFormatVersion));
  }
}

void WriteFormat(H5::H5Object& root, const std::string& format) {
  nn::WriteStringAttribute(root, "format", format);
  nn::WriteIntAttribute(root, "format_version", kEdsFormatVersion);
}

H5::H5File OpenForRead(const std::string& file) {
  if (!std::filesystem::exists(file)) throw std::runtime_error(file + ": no such file");
  try {
    nn::CaptureHdf5Errors();
    return H5::H5File(file, H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(file + ": cannot open as HDF5 (" + nn::Hdf5FailureText(e) + ")");
  }
}

}  // namespace hmloco::eds
