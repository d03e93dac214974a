#include "policy/nn/hdf5_error.h"

#include <cstring>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {
namespace {

// The OS reason of the latest HDF5 failure that carried one; HDF5 is used from one thread.
std::string& LastOsReason() {
  static std::string reason;
  return reason;
}

// The file drivers describe a failed system call as "..., errno = 28, error message = 'No
// space left on device', ...": keep the quoted text.
herr_t KeepOsReason(unsigned, const H5E_error2_t* error, void*) {
  static const char kMarker[] = "error message = '";
  const char* found = error->desc ? std::strstr(error->desc, kMarker) : nullptr;
  if (!found) return 0;
  found += sizeof(kMarker) - 1;
  const char* end = std::strchr(found, '\'');
  LastOsReason() = end ? std::string(found, end) : std::string(found);
  return 0;
}

herr_t OnHdf5Failure(hid_t stack, void*) {
  H5Ewalk2(stack, H5E_WALK_DOWNWARD, KeepOsReason, nullptr);
  return 0;
}

}  // namespace

void CaptureHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, OnHdf5Failure, nullptr); }

std::string Hdf5FailureText(const H5::Exception& e) {
  std::string text = e.getDetailMsg();
  if (!LastOsReason().empty()) text += ": " + LastOsReason();
  LastOsReason().clear();
  return text;
}

namespace {
bool abandoned_file = false;
}  // namespace

void NoteAbandonedHdf5File() { abandoned_file = true; }
bool Hdf5FileAbandoned() { return abandoned_file; }

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
