#pragma once
// Output files are written whole or not at all: the content goes to a
// temporary file ".NAME.tmp.PID" in the same directory, is flushed and
// fsync'ed, and is renamed over the target (rename(2) is atomic on POSIX file
// systems). An interrupted run leaves the previous file, or none, or a
// complete new one; never a half-written one. The temporary is removed on
// every failure and when an AtomicFile is destroyed uncommitted (an exception,
// a stop on SIGINT); it is registered with tools/interrupt.h so that even a
// second Ctrl-C (immediate exit) removes it.
//
// What is renamed over is the file the path finally names: a symbolic link (or
// a chain of them, even a dangling last one) is followed and the temporary goes
// beside its target, so the link stays a link and the target is replaced whole.
// A target that is not a regular file (a character or block device such as
// /dev/null, a FIFO) cannot be replaced without destroying it (as root, rename
// would turn /dev/null into a plain file), so it is opened as it is and written
// in place, like a shell's '>': no temporary, and an interrupted run leaves in
// it what was written so far. A FIFO's open waits for a reader. A socket is
// refused: open(2) cannot open one.
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace tools {

/// One output being written: the constructor creates the temporary (or opens a
/// device or FIFO), write() appends, commit() flushes, fsyncs and renames the
/// temporary over the target (a device or FIFO: flushes and closes it).
class AtomicFile {
 public:
  /// Creates the temporary beside the file `path` names (links followed).
  /// Throws std::runtime_error naming the path (and the link's target) and the
  /// reason (directory missing, permission, a loop of links, a socket).
  explicit AtomicFile(std::string path);
  ~AtomicFile();  ///< removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends bytes (buffered). Throws std::runtime_error on a write error (disk
  /// full; /dev/full).
  void write(std::string_view bytes);
  /// Flushes, fsyncs, closes and renames. Throws std::runtime_error naming the
  /// path and the reason; the temporary is removed and the target untouched.
  void commit();

  const std::string& path() const { return path_; }
  /// The file written: path() with its symbolic links followed (path() itself
  /// when it is no link).
  const std::string& target_path() const { return target_; }
  /// Empty when the target is written in place (a device, a FIFO).
  const std::string& temporary_path() const { return tmp_; }

 private:
  bool open_in_place();
  void open_temporary();
  void flush_and_close();
  void discard() noexcept;
  [[noreturn]] void fail(const std::string& what, const std::string& why) const;
  std::string path_, target_, tmp_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
};

/// The file a write to `path` reaches: each symbolic link of a chain followed
/// (a relative target relative to its link's directory), the last one even when
/// it dangles. Throws std::runtime_error for a loop of links or an unreadable link.
std::string final_target(const std::string& path);

/// True when `path` (links followed) is a character or block device or a FIFO:
/// a file that a rename over it would destroy rather than replace.
bool is_device_or_fifo(const std::string& path);

/// AtomicFile with the whole content at once. Throws as AtomicFile.
void write_file_atomically(const std::string& path, const std::string& content);

/// Refuses (std::runtime_error naming both) an output that is one of the
/// inputs (same file by std::filesystem::equivalent, so links and other
/// spellings count) or that two outputs name the same file. Missing files are
/// compared by absolute, normalized path.
void check_outputs_spare_inputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

}  // namespace tools
