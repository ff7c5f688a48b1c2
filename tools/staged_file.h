#pragma once
// An output that another library writes by path (OpenCV's video encoder takes
// a file name, not a stream), put in place with AtomicFile's rules
// (tools/atomic_file.h): the writer writes the staging file; commit() renames
// it over the final target of `path`'s links (the link stays a link), or, for
// a device or FIFO (/dev/null), copies its bytes into the node in place, which
// a rename would destroy. Until commit() the target is untouched; an exception
// or an interrupt leaves no staging file behind.
#include <string>

namespace tools {

class StagedFile {
 public:
  /// Chooses the staging path: "<target dir>/.<name>.tmp.<pid><suffix>" beside
  /// the target, or in the temporary directory for a device or FIFO. `suffix`
  /// keeps what a writer reads from the name (".avi": OpenCV picks the
  /// container by it). Registers it for the second signal's cleanup
  /// (tools/interrupt.h). Throws as final_target.
  StagedFile(std::string path, const std::string& suffix);
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile();  ///< removes the staging file unless committed

  const std::string& staging_path() const { return staging_; }

  /// The writer has closed the staging file: put it at the target. Throws
  /// std::runtime_error naming the path (and the link's target) and the
  /// reason; the staging file is removed and the target untouched (a device
  /// may hold part of the bytes, as with a shell's '>').
  void commit();

 private:
  void discard() noexcept;
  std::string path_, target_, staging_;
  bool in_place_ = false, committed_ = false;
};

}  // namespace tools
