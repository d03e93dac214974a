// Whole-or-nothing HDF5 files for the small models (checkpoints, exports, autoencoders, EDS
// models): the file is built in memory (HDF5's core driver, no backing store), and its bytes are
// written to PATH.tmp, flushed to disk and renamed over PATH. A full disk or a write limit is
// then an ordinary failed write with the OS reason ("No space left on device"), the previous
// PATH stays whole, and no HDF5 file id is ever left half-closed (with a file on disk, a failed
// H5Fclose leaves one behind and HDF5 crashes on it at exit).
#pragma once

#include <H5Cpp.h>

#include <functional>
#include <string>

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

// Runs `fill` on an empty in-memory file, then writes it to `path` as above. Throws
// std::runtime_error "PATH: cannot write WHAT (reason)", reason being HDF5's message when `fill`
// fails and the OS reason when the disk does; nothing is left at PATH.tmp.
void WriteHdf5FileAtomically(const std::string& path, const std::string& what,
                             const std::function<void(H5::H5File&)>& fill);

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
