#include "tools/staged_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "tools/atomic_file.h"
#include "tools/interrupt.h"

namespace tools {

StagedFile::StagedFile(std::string path, const std::string& suffix) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  target_ = final_target(path_);
  in_place_ = is_device_or_fifo(path_);
  const fs::path target(target_);
  fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (in_place_) dir = fs::temp_directory_path();  // not beside /dev/null
  std::string name = ".";  // built piecewise: "literal" + std::string trips GCC 12's -Wrestrict (PR 105651)
  name += target.filename().string();
  name += ".tmp.";
  name += std::to_string(::getpid());
  name += suffix;
  staging_ = (dir / name).string();
  set_pending_temporary(staging_.c_str());
}

StagedFile::~StagedFile() {
  if (!committed_) discard();
}

void StagedFile::discard() noexcept {
  std::remove(staging_.c_str());
  set_pending_temporary(nullptr);
}

void StagedFile::commit() {
  if (committed_) throw std::logic_error("StagedFile::commit twice: '" + path_ + "'");
  std::string where = "'" + path_ + "'";
  if (target_ != path_) where += " (a link to '" + target_ + "')";
  if (in_place_) {
    std::ifstream in(staging_, std::ios::binary);
    if (!in) {
      const std::string why = std::strerror(errno);
      discard();
      throw std::runtime_error("cannot write " + where + ": cannot read back '" + staging_ + "': " + why);
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    discard();
    write_file_atomically(path_, bytes);  // in place: a device or FIFO
  } else if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    discard();
    throw std::runtime_error("cannot replace " + where + ": " + why);
  }
  committed_ = true;
  set_pending_temporary(nullptr);
}

}  // namespace tools
