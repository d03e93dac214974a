#include "app/video/video_writer.h"

#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hmloco::app {
namespace {

namespace fs = std::filesystem;

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Writes all bytes with SIGPIPE blocked on this thread, so an ffmpeg that has exited gives
// EPIPE here instead of killing the process. Returns false on a failed write.
bool WriteAll(int fd, const unsigned char* data, size_t size) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  if (!ok && errno == EPIPE) {
    const timespec no_wait = {0, 0};
    sigtimedwait(&pipe_set, nullptr, &no_wait);  // drop the pending SIGPIPE before unblocking
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

}  // namespace

std::string VideoWriter::FindExecutable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) {
    return access(name.c_str(), X_OK) == 0 && !fs::is_directory(name) ? name : "";
  }
  const char* path_env = std::getenv("PATH");
  std::stringstream dirs(path_env ? path_env : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    std::error_code ec;
    if (access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate, ec)) {
      return candidate;
    }
  }
  return "";
}

std::string VideoWriter::RequireFfmpeg(const std::string& name) {
  const std::string ffmpeg = FindExecutable(name);
  if (ffmpeg.empty()) {
    throw std::runtime_error("ffmpeg not found: '" + name + "' is not an executable" +
                             (name.find('/') == std::string::npos ? " on PATH" : "") +
                             "; install FFmpeg (apt-get install ffmpeg) or name the binary's "
                             "path (--ffmpeg)");
  }
  return ffmpeg;
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps,
                         const VideoOptions& options)
    : path_(path),
      tmp_path_(path + ".tmp.mp4"),
      log_path_(path + ".tmp.log"),
      width_(width),
      height_(height) {
  if (width <= 0 || height <= 0 || !(fps > 0.0)) {
    std::ostringstream s;
    s << "video " << path << ": size and frame rate must be positive, got " << width << " x "
      << height << " at " << fps << " fps";
    throw std::invalid_argument(s.str());
  }
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent)) {
    throw std::runtime_error("video " + path + ": directory " + parent.string() +
                             " does not exist");
  }
  const std::string ffmpeg = RequireFfmpeg(options.ffmpeg);
  std::ostringstream cmd;
  cmd << ShellQuote(ffmpeg) << " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgb24 -s "
      << width << "x" << height << " -r " << fps << " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2'"
      << " -c:v libx264 -preset " << ShellQuote(options.preset) << " -crf " << options.crf
      << " -pix_fmt yuv420p -movflags +faststart -f mp4 " << ShellQuote(tmp_path_) << " 2> "
      << ShellQuote(log_path_);
  pipe_ = popen(cmd.str().c_str(), "we");
  if (pipe_ == nullptr) {
    throw std::runtime_error("video " + path + ": cannot start " + ffmpeg + ": " +
                             std::strerror(errno));
  }
}

VideoWriter::~VideoWriter() {
  if (pipe_ != nullptr) {
    StopFfmpeg();
    RemoveTemporaries();
  }
}

void VideoWriter::Write(const unsigned char* rgb) {
  if (pipe_ == nullptr) throw std::runtime_error("video " + path_ + ": Write after Close");
  const size_t bytes = static_cast<size_t>(width_) * height_ * 3;
  if (!WriteAll(fileno(pipe_), rgb, bytes)) {
    const int error = errno;
    const int status = StopFfmpeg();
    const std::string log = FfmpegLog();
    RemoveTemporaries();
    throw std::runtime_error("video " + path_ + ": ffmpeg stopped after " +
                             std::to_string(frames_) + " frames (" + std::strerror(error) +
                             ", exit status " + std::to_string(status) + "): " + log);
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (pipe_ == nullptr) return;
  const int status = StopFfmpeg();
  if (frames_ == 0) {
    RemoveTemporaries();
    throw std::runtime_error("video " + path_ + ": no frames were written");
  }
  if (status != 0) {
    const std::string log = FfmpegLog();
    RemoveTemporaries();
    throw std::runtime_error("video " + path_ + ": ffmpeg failed (exit status " +
                             std::to_string(status) + "): " + log);
  }
  std::error_code ec;
  fs::rename(tmp_path_, path_, ec);
  if (ec) {
    RemoveTemporaries();
    throw std::runtime_error("video " + path_ + ": cannot rename " + tmp_path_ + ": " +
                             ec.message());
  }
  fs::remove(log_path_, ec);
}

int VideoWriter::StopFfmpeg() {
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::string VideoWriter::FfmpegLog() const {
  std::ifstream in(log_path_);
  std::stringstream s;
  s << in.rdbuf();
  std::string log = s.str();
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r')) log.pop_back();
  return log.empty() ? "(no message)" : log;
}

void VideoWriter::RemoveTemporaries() const {
  std::error_code ec;
  fs::remove(tmp_path_, ec);
  fs::remove(log_path_, ec);
}

}  // namespace hmloco::app
