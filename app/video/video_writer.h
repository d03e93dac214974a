// H.264 MP4 from raw RGB frames through the `ffmpeg` binary (a pipe: no FFmpeg headers or
// libraries needed). The video is written to PATH.tmp.mp4 and renamed to PATH by Close(), so a
// crash or an error never leaves a file at PATH that looks complete.
#pragma once

#include <cstdio>
#include <string>

namespace hmloco::app {

struct VideoOptions {
  std::string ffmpeg = "ffmpeg";    // a name searched on PATH, or a path
  int crf = 20;                     // x264 constant rate factor: lower is better, 18-28 typical
  std::string preset = "veryfast";  // x264 speed preset
};

class VideoWriter {
 public:
  // Starts ffmpeg. Throws std::runtime_error naming the ffmpeg it looked for when that is not
  // an executable, and std::invalid_argument for a non-positive size or frame rate. Odd sizes
  // are padded by one black row/column (yuv420p needs even sizes).
  VideoWriter(const std::string& path, int width, int height, double fps,
              const VideoOptions& options = VideoOptions());
  // Without Close(): stops ffmpeg and removes the temporary file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame, (height x width x 3) RGB bytes, top row first. Throws std::runtime_error with
  // ffmpeg's message when ffmpeg has exited.
  void Write(const unsigned char* rgb);
  // Finishes the file and renames it to path(). Throws std::runtime_error (leaving nothing at
  // path()) when no frame was written or ffmpeg failed.
  void Close();

  const std::string& path() const { return path_; }
  int frames() const { return frames_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // The ffmpeg executable `name` resolves to; throws std::runtime_error with the message the
  // constructor gives when there is none (lets a command fail before expensive work).
  static std::string RequireFfmpeg(const std::string& name);
  // The executable `name` resolves to (itself when it contains a '/', else the first match on
  // PATH), or "" when there is none.
  static std::string FindExecutable(const std::string& name);

 private:
  // Closes the pipe and waits for ffmpeg; returns its exit status (-1 if it did not run).
  int StopFfmpeg();
  std::string FfmpegLog() const;
  void RemoveTemporaries() const;

  std::string path_, tmp_path_, log_path_;
  int width_, height_;
  FILE* pipe_ = nullptr;
  int frames_ = 0;
};

}  // namespace hmloco::app
