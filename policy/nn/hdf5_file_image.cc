#include "policy/nn/hdf5_file_image.h"
#include "policy/nn/hdf5_error.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace hmloco::nn {
inline namespace HMLOCO_NN_NAMESPACE {
namespace {

// Writes every byte to `fd`; 0 or the errno of the failed write.
int WriteAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return 0;
}

// The file's bytes, built by `fill` in an in-memory HDF5 file.
std::vector<char> BuildImage(const std::string& path,
                             const std::function<void(H5::H5File&)>& fill) {
  H5::FileAccPropList access;
  access.setCore(1 << 20, false);  // grows by 1 MiB; no backing store: nothing touches the disk
  // The name only tells HDF5's open files apart.
  static std::atomic<int> counter{0};
  const std::string name = path + ".in-memory-" + std::to_string(counter++);
  H5::H5File file(name, H5F_ACC_TRUNC, H5::FileCreatPropList::DEFAULT, access);
  fill(file);
  file.flush(H5F_SCOPE_GLOBAL);
  const ssize_t size = H5Fget_file_image(file.getId(), nullptr, 0);
  if (size < 0) throw H5::FileIException("H5Fget_file_image", "cannot size the file image");
  std::vector<char> image(static_cast<size_t>(size));
  if (H5Fget_file_image(file.getId(), image.data(), image.size()) != size) {
    throw H5::FileIException("H5Fget_file_image", "cannot copy the file image");
  }
  return image;
}

}  // namespace

void WriteHdf5FileAtomically(const std::string& path, const std::string& what,
                             const std::function<void(H5::H5File&)>& fill) {
  CaptureHdf5Errors();
  const std::string prefix = path + ": cannot write " + what + " (";
  std::vector<char> image;
  try {
    image = BuildImage(path, fill);
  } catch (const H5::Exception& e) {
    throw std::runtime_error(prefix + Hdf5FailureText(e) + ")");
  }
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(prefix + tmp + ": " + std::strerror(errno) + ")");
  int error = WriteAll(fd, image.data(), image.size());
  if (error == 0 && ::fsync(fd) != 0) error = errno;  // the bytes on disk before the rename
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(prefix + std::strerror(error) + ")");
  }
}

}  // namespace HMLOCO_NN_NAMESPACE
}  // namespace hmloco::nn
