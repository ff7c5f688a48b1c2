// read_text_file (aero/yaml_document.cpp, declared in aero/yaml_fields.h) is
// bounded: a path that is not a regular file once its links are followed
// (/dev/zero, a FIFO) is refused before it is opened, and a regular file over
// the 64 MiB cap is refused by its size before it is read. The old reader read
// /dev/zero until the memory ran out (`aerobullet trim /dev/zero`: 11 GB RSS).
// The missing-file and directory messages are tested through the loaders
// (aircraft_loader_test.cpp, scenario_test.cpp) and the bad-input corpus.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>

#include "aero/load_error.h"
#include "aero/yaml_fields.h"
#include "test_paths.h"
#include "tests/tools/test_files.h"

namespace {

namespace fs = std::filesystem;
using aero::LoadError;
using aero::yaml_fields::read_text_file;

// The cap that aero/yaml_fields.h documents for read_text_file: 64 MiB.
constexpr std::uintmax_t kCapBytes = std::uintmax_t{64} << 20;

/// The LoadError that reading `path` throws; fails the test if there is none.
LoadError error_reading(const std::string& path) {
  try {
    read_text_file(path, "an aircraft file");
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << path << " was read";
  return LoadError(path, 0, "", "", "");
}

class ReadTextFile : public test_files::TempDirTest {
 protected:
  ReadTextFile() : TempDirTest("aerobullet-read-text-file") {}
};

// /dev/zero never ends: refused by its type, without reading. The old reader
// needed minutes and gigabytes before it failed; a refusal without a read takes
// microseconds, so half a second proves no whole read even on a loaded machine.
TEST_F(ReadTextFile, DevZeroIsRefusedAtOnce) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero on this system";
  const auto start = std::chrono::steady_clock::now();
  const LoadError e = error_reading("/dev/zero");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 0.5);
  EXPECT_EQ(std::string(e.what()),
            "/dev/zero: not a regular file (a character device); fix: give the path of a .yaml file");
  EXPECT_EQ(e.line(), 0);
}

// A link to /dev/urandom is refused too: links are followed before the check.
TEST_F(ReadTextFile, ALinkToADeviceIsRefused) {
  if (!fs::exists("/dev/urandom")) GTEST_SKIP() << "no /dev/urandom on this system";
  fs::create_symlink("/dev/urandom", dir / "plane.yaml");
  EXPECT_EQ(error_reading((dir / "plane.yaml").string()).reason(), "not a regular file (a character device)");
}

// A FIFO is refused without being opened (opening it would wait for a writer).
// The read runs in a task so that a regression fails here instead of hanging:
// after a second the test opens the FIFO for writing and closes it, which ends
// a blocked reader with end of file.
TEST_F(ReadTextFile, AFifoIsRefusedWithoutWaitingForAWriter) {
  const std::string fifo = (dir / "plane.yaml").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << std::strerror(errno);
  std::future<std::string> reason = std::async(std::launch::async, [&] {
    try {
      read_text_file(fifo, "an aircraft file");
    } catch (const LoadError& e) {
      return e.reason();
    }
    return std::string("(read)");
  });
  if (reason.wait_for(std::chrono::seconds(1)) != std::future_status::ready) {
    ADD_FAILURE() << "read_text_file waited on the FIFO";
    const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (writer >= 0) ::close(writer);
  }
  EXPECT_EQ(reason.get(), "not a regular file (a FIFO (named pipe))");
  EXPECT_TRUE(fs::is_fifo(fifo));
}

// One byte over the cap, sparse (no disk, no memory): refused by its size,
// which the message gives exactly (64 MiB + 1 = 67108865 bytes; no "at least":
// the size was taken before reading).
TEST_F(ReadTextFile, AFileOverTheCapIsRefusedNamingItsSize) {
  const fs::path big = dir / "big.yaml";
  std::ofstream(big).put('#');
  fs::resize_file(big, kCapBytes + 1);
  const LoadError e = error_reading(big.string());
  EXPECT_EQ(e.file(), big.string());
  EXPECT_EQ(e.reason(), "too large for an aircraft file: 67108865 bytes (the limit is 67108864 bytes, 64 MiB)");
  EXPECT_NE(e.fix().find("a few kB"), std::string::npos) << e.fix();
}

// The cap itself is allowed (the limit is "larger than", not "as large as"):
// a sparse file of exactly 64 MiB reads whole.
TEST_F(ReadTextFile, AFileAtTheCapIsRead) {
  const fs::path at_cap = dir / "at_cap.yaml";
  std::ofstream(at_cap).put('#');
  fs::resize_file(at_cap, kCapBytes);
  const std::string text = read_text_file(at_cap.string(), "an aircraft file");
  EXPECT_EQ(text.size(), kCapBytes);
  EXPECT_EQ(text.front(), '#');
}

// A link to a shipped aircraft file reads the same bytes as the file itself
// (compared with an independent std::ifstream read of worlds/aircraft/f4c.yaml).
TEST_F(ReadTextFile, ALinkToAYamlFileStillReads) {
  const std::string f4c = source_path("worlds/aircraft/f4c.yaml");
  std::ifstream in(f4c, std::ios::binary);
  std::ostringstream expected;
  expected << in.rdbuf();
  ASSERT_FALSE(expected.str().empty());
  fs::create_symlink(fs::absolute(f4c), dir / "plane.yaml");
  EXPECT_EQ(read_text_file((dir / "plane.yaml").string(), "an aircraft file"), expected.str());
}

}  // namespace
