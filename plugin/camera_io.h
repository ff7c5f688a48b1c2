#pragma once
// Camera images to files: PNG bytes (for tools/atomic_file.h) and a video
// (MJPG in AVI by OpenCV's own encoder, so no external codec is needed). The
// video file is removed unless finish() closed it complete: write it at a
// staging path and put it in place after finish() (the CLI: tools/staged_file.h),
// so that an interrupted run leaves no half-written video.
#include <opencv2/core.hpp>

#include <memory>
#include <string>

namespace plugin {

/// PNG of a CV_8UC3 (BGR) or CV_8UC1 image. Throws std::runtime_error when OpenCV cannot encode it.
std::string encode_png(const cv::Mat& image);

class VideoFile {
 public:
  /// Opens `path` (ending in .avi: OpenCV picks the container by it) for MJPG
  /// at fps (> 0) frames per second of `size`. Throws std::invalid_argument for
  /// fps <= 0 or an empty size, and std::runtime_error naming the path when
  /// OpenCV cannot open it.
  VideoFile(const std::string& path, double fps, cv::Size size);
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;
  /// Removes the file unless finish() closed it.
  ~VideoFile();

  /// Appends one frame (CV_8UC3 of the size given). Throws std::invalid_argument for another size or type.
  void write(const cv::Mat& frame);
  /// Closes the file, complete.
  void finish();
  long frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  cv::Size size_;
  long frames_ = 0;
  bool done_ = false;
};

}  // namespace plugin
