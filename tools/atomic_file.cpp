#include "tools/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "tools/interrupt.h"

namespace tools {

namespace {

namespace fs = std::filesystem;

// Linux's own limit (SYMLOOP_MAX, MAXSYMLINKS) on the links followed for one path.
constexpr int kMaxSymlinkHops = 40;

/// A file that a rename over it would destroy rather than replace: a device or
/// a FIFO. Missing files, regular files and directories are not: they keep the
/// temporary and rename (a directory fails there, as it always did).
bool is_device_or_fifo(const fs::file_status& s) {
  return fs::is_character_file(s) || fs::is_block_file(s) || fs::is_fifo(s);
}

/// fsync(2). A FIFO or a character device such as /dev/null has
/// nothing to sync: Linux answers EINVAL or EROFS ("does not support
/// synchronization"), which is no failure of the write when written in place.
bool synced(int fd, bool in_place) {
  if (::fsync(fd) == 0) return true;
  return in_place && (errno == EINVAL || errno == EROFS);
}

/// The writer's own first step, tried before the run: a temporary file made
/// (and removed) beside the final target, which is where the output's
/// temporary goes. A device or FIFO is written in place and needs no probe;
/// a folder cannot be replaced by a file.
void probe_writable(const std::string& output) {
  const std::string target = final_target(output);
  std::error_code ec;
  const fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) {
    throw std::runtime_error("cannot write '" + output + "': it is a folder; give the path of a file; nothing was run");
  }
  if (is_device_or_fifo(st)) return;
  std::string probe = (fs::absolute(target).parent_path() / ".aerobullet-probe-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    throw std::runtime_error("cannot write '" + output + "': cannot create a file in its folder '" +
                             fs::absolute(target).parent_path().string() + "': " + std::strerror(errno) +
                             "; nothing was run");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

// Only the last component needs following: rename(2) replaces the last
// component of its target, and follows the links among the directories before
// it itself.
std::string final_target(const std::string& path) {
  fs::path p(path);
  for (int hop = 0; hop <= kMaxSymlinkHops; ++hop) {
    std::error_code ec;
    // An error here (a directory missing, no permission) is left to the
    // open, which reports it as it did before links were followed.
    if (!fs::is_symlink(fs::symlink_status(p, ec))) return p.string();
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) {
      throw std::runtime_error("cannot write '" + path + "': cannot read the link '" + p.string() + "': " +
                               ec.message());
    }
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  throw std::runtime_error("cannot write '" + path + "': " + std::strerror(ELOOP) +
                           " (a loop of links?); give the path of a file");
}

bool is_device_or_fifo(const std::string& path) {
  std::error_code ec;
  return is_device_or_fifo(fs::status(path, ec));
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), target_(path_) {
  std::error_code ec;
  // First as the kernel resolves it: /dev/stdout on a pipe ends at a /proc
  // link ("pipe:[N]") that names no path, but stat(2) reaches the FIFO.
  if (is_device_or_fifo(fs::status(path_, ec)) && open_in_place()) return;
  target_ = final_target(path_);
  const fs::file_status s = fs::status(target_, ec);  // an error (missing, no permission) is the open's to report
  if (fs::is_socket(s)) {
    fail("cannot write", "it is a socket, which cannot be opened as a file; give the path of a file");
  }
  if (is_device_or_fifo(s) && open_in_place()) return;
  open_temporary();
}

/// Opens a device or FIFO as it is: O_WRONLY alone, no O_CREAT nor O_TRUNC,
/// which would create or cut a file instead of writing into the node. False
/// when the open found a regular file after all (it replaced the node since
/// the check): that one takes the temporary and rename.
bool AtomicFile::open_in_place() {
  const int fd = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) fail("cannot write", std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    ::close(fd);
    return false;
  }
  f_ = ::fdopen(fd, "wb");  // fdopen's "w" neither truncates nor creates: the fd is taken as it is
  if (f_ == nullptr) {
    const int why = errno;
    ::close(fd);
    fail("cannot write", std::strerror(why));
  }
  return true;
}

void AtomicFile::open_temporary() {
  const fs::path target(target_);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : ".";
  std::string tmp_name = ".";  // built piecewise: "literal" + std::string trips GCC 12's -Wrestrict (PR 105651)
  tmp_name += target.filename().string();
  tmp_name += ".tmp.";
  tmp_name += std::to_string(::getpid());
  tmp_ = (dir / tmp_name).string();
  f_ = std::fopen(tmp_.c_str(), "wb");
  if (f_ == nullptr) {
    const std::string why = std::strerror(errno);
    tmp_.clear();  // nothing was created: there is nothing to remove
    fail("cannot write", why);
  }
  set_pending_temporary(tmp_.c_str());
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

void AtomicFile::discard() noexcept {
  if (f_ != nullptr) std::fclose(f_);
  f_ = nullptr;
  if (tmp_.empty()) return;  // written in place (or never opened): there is no temporary, and none is registered
  std::remove(tmp_.c_str());
  set_pending_temporary(nullptr);
}

/// "cannot write 'PATH': WHY", with " (a link to 'TARGET')" after the path
/// when the two differ, so that a failure through a link names the file that failed.
void AtomicFile::fail(const std::string& what, const std::string& why) const {
  std::string where = "'" + path_ + "'";
  if (target_ != path_) where += " (a link to '" + target_ + "')";
  throw std::runtime_error(what + " " + where + ": " + why);
}

void AtomicFile::write(std::string_view bytes) {
  if (f_ == nullptr) throw std::logic_error("AtomicFile::write after commit: '" + path_ + "'");
  if (std::fwrite(bytes.data(), 1, bytes.size(), f_) != bytes.size()) {
    const std::string why = std::strerror(errno);
    discard();
    fail("cannot write", why);
  }
}

/// Flushes, fsyncs and closes; on a failure (disk full, /dev/full) removes the
/// temporary and throws, so that commit() renames only complete content.
void AtomicFile::flush_and_close() {
  const bool flushed = std::fflush(f_) == 0 && synced(::fileno(f_), tmp_.empty());
  const int flush_errno = errno;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!flushed || !closed) {
    const std::string why = std::strerror(flushed ? errno : flush_errno);
    discard();
    fail("cannot write", why);
  }
}

void AtomicFile::commit() {
  if (f_ == nullptr) throw std::logic_error("AtomicFile::commit twice: '" + path_ + "'");
  flush_and_close();
  if (!tmp_.empty() && std::rename(tmp_.c_str(), target_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    discard();
    fail("cannot replace", why);
  }
  committed_ = true;
  if (!tmp_.empty()) set_pending_temporary(nullptr);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.write(content);
  f.commit();
}

void check_outputs_spare_inputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  // Compared as the files the writer will reach: two dangling links to one
  // missing file are the same output (fs::equivalent fails for it).
  const auto same = [](const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::equivalent(a, b, ec)) return true;
    const auto resolved = [](const std::string& p) {
      try {
        return fs::absolute(final_target(p)).lexically_normal();
      } catch (const std::exception&) {  // a loop of links: the writer reports it
        return fs::absolute(p).lexically_normal();
      }
    };
    return resolved(a) == resolved(b);
  };
  for (const std::string& output : outputs) {  // before any work, not after it: a long run lost to a typo
    if (output.empty()) throw std::runtime_error("an output path is empty; nothing was run");
    const fs::path dir = fs::absolute(output).parent_path();
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      throw std::runtime_error("cannot write '" + output + "': its folder '" + dir.string() +
                               "' does not exist; nothing was run");
    }
    probe_writable(output);
  }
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
