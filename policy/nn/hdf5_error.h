// HDF5's failures as people read them. A failed write surfaces as "H5Dwrite failed"; the reason
// a user can act on ("No space left on device", "File too large") sits deeper in HDF5's error
// stack, where the file driver put errno's text. The handler installed here keeps that text
// from the latest failure that had one, so a catch site can report it next to the message.
#pragma once

#include <H5Cpp.h>

#include <string>

#include "policy/nn/tensor.h"

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {

// Replaces HDF5's printing of its error stack (H5::Exception::dontPrint's job) with the capture
// above; idempotent, call before any HDF5 work that can fail.
void CaptureHdf5Errors();

// "H5Dwrite failed: File too large": the exception's message and, when HDF5 saw one, the OS
// reason of the failure (consumed: the next call reports only a newer one).
std::string Hdf5FailureText(const H5::Exception& e);

// A file whose H5Fclose failed (its metadata could not reach a full disk) must never be closed
// again: HDF5 1.10 crashes on a second H5Fclose of it and on its own at-exit teardown, which
// closes every file still open. Writers leak such a file's objects and note it here; main then
// ends the process with std::_Exit, after its message, instead of running that teardown.
void NoteAbandonedHdf5File();
bool Hdf5FileAbandoned();

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
