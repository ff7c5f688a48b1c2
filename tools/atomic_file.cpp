#include "tools/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "tools/interrupt.h"

namespace tools {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  const std::filesystem::path target(path_);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string tmp_name = ".";  // built piecewise: "literal" + std::string trips GCC 12's -Wrestrict (PR 105651)
  tmp_name += target.filename().string();
  tmp_name += ".tmp.";
  tmp_name += std::to_string(::getpid());
  tmp_ = (dir / tmp_name).string();
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error("cannot write '" + path_ + "': " + std::strerror(errno));
  set_pending_temporary(tmp_.c_str());
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (f_ != nullptr) std::fclose(f_);
  f_ = nullptr;
  std::remove(tmp_.c_str());
  set_pending_temporary(nullptr);
}

void AtomicFile::write(std::string_view bytes) {
  if (f_ == nullptr) throw std::logic_error("AtomicFile::write after commit: '" + path_ + "'");
  if (std::fwrite(bytes.data(), 1, bytes.size(), f_) != bytes.size()) {
    const std::string why = std::strerror(errno);
    discard();
    throw std::runtime_error("cannot write '" + path_ + "': " + why);
  }
}

void AtomicFile::commit() {
  if (f_ == nullptr) throw std::logic_error("AtomicFile::commit twice: '" + path_ + "'");
  const bool flushed = std::fflush(f_) == 0 && ::fsync(::fileno(f_)) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!flushed || !closed) {
    const std::string why = std::strerror(flushed ? errno : flush_errno);
    discard();
    throw std::runtime_error("cannot write '" + path_ + "': " + why);
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    discard();
    throw std::runtime_error("cannot replace '" + path_ + "': " + why);
  }
  committed_ = true;
  set_pending_temporary(nullptr);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.write(content);
  f.commit();
}

void check_outputs_spare_inputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  const auto same = [](const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::equivalent(a, b, ec)) return true;
    return fs::absolute(a).lexically_normal() == fs::absolute(b).lexically_normal();
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    for (const std::string& in : inputs) {
      if (same(in, outputs[i])) {
        throw std::runtime_error("refusing to overwrite the input '" + in + "' with the output '" + outputs[i] + "'");
      }
    }
    for (size_t j = 0; j < i; ++j) {
      if (same(outputs[j], outputs[i])) {
        throw std::runtime_error("two outputs name the same file: '" + outputs[j] + "' and '" + outputs[i] + "'");
      }
    }
  }
}

}  // namespace tools
