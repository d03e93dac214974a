#include "app/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hmloco::app {

std::string TemporaryPathFor(const std::string& path) { return path + ".tmp"; }

void CommitTemporary(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename " + tmp + " over it (" + std::strerror(e) +
                             ")");
  }
}

PendingFile::PendingFile(std::string path)
    : path_(std::move(path)), tmp_(TemporaryPathFor(path_)) {}

PendingFile::~PendingFile() {
  if (!committed_) std::remove(tmp_.c_str());
}

void PendingFile::Commit() {
  CommitTemporary(tmp_, path_);
  committed_ = true;
}

void CopyFileAtomically(const std::string& from, const std::string& to) {
  const std::string tmp = TemporaryPathFor(to);
  std::error_code ec;
  std::filesystem::copy_file(from, tmp, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(to + ": cannot copy " + from + " (" + ec.message() + ")");
  }
  CommitTemporary(tmp, to);
}

void WriteTextAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = TemporaryPathFor(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write (" +
                             std::strerror(written ? errno : write_errno) + ")");
  }
  CommitTemporary(tmp, path);
}

}  // namespace hmloco::app
