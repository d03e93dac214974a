// HDF5 attributes of the EDS configuration (eds_config.h), shared by the autoencoder and the
// EDS model files. A modality is written as attributes of one object: name, raw_channels,
// raw_height, raw_width, downsample, circular_width (0/1), input_offset, input_scale,
// conv_channels ("16,32,32,32"), latent_dim, activation.
#pragma once

#include <H5Cpp.h>

#include <string>

#include "perception/eds/eds_config.h"

namespace hmloco::eds {

inline constexpr const char* kAutoencoderFormat = "hmloco-eds-autoencoder";
inline constexpr const char* kEdsModelFormat = "hmloco-eds-model";
inline constexpr int kEdsFormatVersion = 1;

void WriteModalityAttributes(H5::H5Object& object, const ModalityConfig& config);
// Throws std::runtime_error naming `source` for a missing attribute or an invalid value.
ModalityConfig ReadModalityAttributes(const H5::H5Object& object, const std::string& source);

// Checks the root attribute `format` and `format_version` (<= kEdsFormatVersion).
void CheckFormat(const H5::H5Object& root, const std::string& format, const std::string& source);
void WriteFormat(H5::H5Object& root, const std::string& format);

// Opens `file` read-only, throwing std::runtime_error naming it when it is missing or not HDF5.
H5::H5File OpenForRead(const std::string& file);

}  // namespace hmloco::eds
