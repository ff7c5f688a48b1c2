#include "plugin/camera_io.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace plugin {

std::string encode_png(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (image.empty() || !cv::imencode(".png", image, bytes)) {
    throw std::runtime_error("cannot encode the camera image as PNG");
  }
  return std::string(bytes.begin(), bytes.end());
}

struct VideoFile::Impl {
  cv::VideoWriter writer;
};

VideoFile::VideoFile(const std::string& path, double fps, cv::Size size) : impl_(std::make_unique<Impl>()), path_(path), size_(size) {
  if (!(fps > 0.0) || size.width <= 0 || size.height <= 0) {
    throw std::invalid_argument("video '" + path + "': needs fps > 0 and a non-empty frame size");
  }
  impl_->writer.open(path_, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size, true);
  if (!impl_->writer.isOpened()) throw std::runtime_error("cannot write the video '" + path + "'");
}

VideoFile::~VideoFile() {
  if (!done_) {
    impl_->writer.release();
    std::remove(path_.c_str());
  }
}

void VideoFile::write(const cv::Mat& frame) {
  if (frame.size() != size_ || frame.type() != CV_8UC3) {
    throw std::invalid_argument("video '" + path_ + "': frame of another size or type than the first");
  }
  impl_->writer.write(frame);
  ++frames_;
}

void VideoFile::finish() {
  impl_->writer.release();
  done_ = true;
}

}  // namespace plugin
