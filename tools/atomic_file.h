#pragma once
// Output files are written whole or not at all: the content goes to a
// temporary file ".NAME.tmp.PID" in the same directory, is flushed and
// fsync'ed, and is renamed over the target (rename(2) is atomic on POSIX file
// systems). An interrupted run leaves the previous file, or none, or a
// complete new one; never a half-written one. The temporary is removed on
// every failure and when an AtomicFile is destroyed uncommitted (an exception,
// a stop on SIGINT); it is registered with tools/interrupt.h so that even a
// second Ctrl-C (immediate exit) removes it.
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace tools {

/// One output being written: open() creates the temporary, write() appends,
/// commit() flushes, fsyncs and renames it over the target.
class AtomicFile {
 public:
  /// Creates the temporary beside `path`. Throws std::runtime_error naming the
  /// path and the reason (directory missing, permission).
  explicit AtomicFile(std::string path);
  ~AtomicFile();  ///< removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends bytes (buffered). Throws std::runtime_error on a write error (disk full).
  void write(std::string_view bytes);
  /// Flushes, fsyncs, closes and renames. Throws std::runtime_error naming the
  /// path and the reason; the temporary is removed and the target untouched.
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temporary_path() const { return tmp_; }

 private:
  void discard() noexcept;
  std::string path_, tmp_;
  std::FILE* f_ = nullptr;
  bool committed_ = false;
};

/// AtomicFile with the whole content at once. Throws as AtomicFile.
void write_file_atomically(const std::string& path, const std::string& content);

/// Refuses (std::runtime_error naming both) an output that is one of the
/// inputs (same file by std::filesystem::equivalent, so links and other
/// spellings count) or that two outputs name the same file. Missing files are
/// compared by absolute, normalized path.
void check_outputs_spare_inputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

}  // namespace tools
