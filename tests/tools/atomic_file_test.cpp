// tools/atomic_file.h on what is not a plain file: a symbolic link (or a chain
// of them) is followed and its target replaced whole, the link staying a link;
// a device or a FIFO is written in place, never renamed over (as root the old
// code turned /dev/null into a regular file); a write error of a device
// (/dev/full: ENOSPC) is an error naming the path. Regular files keep the
// temporary + rename (tests/tools/interrupt_cli_test.cpp,
// AtomicFileReplacesWholeOrNotAtAll, covers the whole-or-nothing part).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_files.h"
#include "tools/atomic_file.h"

namespace {

namespace fs = std::filesystem;

using test_files::names_in;
using test_files::read;
using test_files::write;

// The Linux device numbers of /dev/null and /dev/full (Documentation/admin-guide/devices.txt: major 1, "mem").
constexpr unsigned kMemMajor = 1, kNullMinor = 3, kFullMinor = 7;

/// The message of the std::runtime_error that `write` throws, or "" if it throws none.
template <class F>
std::string error_of(F write) {
  try {
    write();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

/// Everything a non-blocking reader of a FIFO holds once its writer closed it
/// (the bytes, then end of file), or what it holds so far if it is still open.
std::string drain(int fd) {
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) got.append(buf, static_cast<size_t>(n));
  return got;
}

class AtomicFileTest : public test_files::TempDirTest {
 protected:
  AtomicFileTest() : TempDirTest("aerobullet-atomic-file-test") {}

  /// A character device like /dev/null (minor 3) or /dev/full (minor 7) of our
  /// own in `dir`, so that a regression replaces it and not the system's: true
  /// if one could be made (root) and opened (the file system is not "nodev").
  bool make_private_device(const fs::path& p, unsigned minor) {
    if (::mknod(p.c_str(), S_IFCHR | 0666, makedev(kMemMajor, minor)) != 0) return false;
    const int fd = ::open(p.c_str(), O_WRONLY);
    if (fd < 0) return false;
    ::close(fd);
    return true;
  }

  /// Whether a test may write to the system's `device`: only once our own copy
  /// of it stayed a device (the code writes devices in place), or when this
  /// process could not replace it anyway (no write permission on /dev).
  static bool system_device_is_safe(bool private_device_survived) {
    return private_device_survived || ::access("/dev", W_OK) != 0;
  }
};

// A link to a file: the target gets the content, the link stays the same link,
// and the temporary is made beside the target (the directory a rename onto it needs).
TEST_F(AtomicFileTest, ThroughASymlinkTheLinkStaysAndTheTargetIsReplaced) {
  fs::create_directory(dir / "data");
  write(dir / "data" / "run.csv", "old\n");
  fs::create_symlink("data/run.csv", dir / "link.csv");
  {
    tools::AtomicFile f(path("link.csv"));
    EXPECT_EQ(f.target_path(), (dir / "data" / "run.csv").string());
    EXPECT_EQ(fs::path(f.temporary_path()).parent_path(), dir / "data");
    f.write("new\n");
    f.commit();
  }
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(fs::read_symlink(dir / "link.csv"), "data/run.csv");
  EXPECT_EQ(read(dir / "data" / "run.csv"), "new\n");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"data", "link.csv"}));
  EXPECT_EQ(names_in(dir / "data"), (std::vector<std::string>{"run.csv"}));  // no temporary left
}

// a -> b -> c.csv (b absolute, a relative): both links stay, c.csv is replaced.
TEST_F(AtomicFileTest, ThroughATwoLinkChainOnlyTheLastTargetChanges) {
  write(dir / "c.csv", "old\n");
  fs::create_symlink(dir / "c.csv", dir / "b");
  fs::create_symlink("b", dir / "a");
  tools::write_file_atomically(path("a"), "new\n");
  EXPECT_TRUE(fs::is_symlink(dir / "a"));
  EXPECT_TRUE(fs::is_symlink(dir / "b"));
  EXPECT_EQ(fs::read_symlink(dir / "a"), "b");
  EXPECT_EQ(read(dir / "c.csv"), "new\n");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a", "b", "c.csv"}));
}

// A dangling link names the file to create: it is created, the link stays.
TEST_F(AtomicFileTest, ADanglingLinkCreatesItsTarget) {
  fs::create_symlink("fresh.csv", dir / "link.csv");
  tools::write_file_atomically(path("link.csv"), "new\n");
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(read(dir / "fresh.csv"), "new\n");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"fresh.csv", "link.csv"}));
}

// Two dangling links to one missing file are one output (the writer would
// write both into it): refused, as two paths naming one file are. An output
// into a folder that does not exist is refused before any work.
TEST_F(AtomicFileTest, TwoOutputsReachingOneFileThroughDanglingLinksAreRefused) {
  fs::create_symlink("nothere.csv", dir / "d1");
  fs::create_symlink("nothere.csv", dir / "d2");
  const std::string err = error_of([&] { tools::check_outputs_spare_inputs({path("d1"), path("d2")}, {}); });
  EXPECT_NE(err.find("two outputs name the same file"), std::string::npos) << err;
  const std::string missing = error_of([&] { tools::check_outputs_spare_inputs({path("no/x.csv")}, {}); });
  EXPECT_NE(missing.find("does not exist; nothing was run"), std::string::npos) << missing;
  EXPECT_NO_THROW(tools::check_outputs_spare_inputs({path("d1"), path("other.csv")}, {}));
}

// A dangling link into a missing directory fails naming the link and its target; nothing is created.
TEST_F(AtomicFileTest, ADanglingLinkIntoAMissingDirectoryFailsNamingBoth) {
  fs::create_symlink("gone/run.csv", dir / "link.csv");
  const std::string err = error_of([&] { tools::write_file_atomically(path("link.csv"), "new\n"); });
  // The reason is strerror(ENOENT): open(2) of the temporary in the missing directory.
  EXPECT_EQ(err, "cannot write '" + path("link.csv") + "' (a link to '" + path("gone/run.csv") +
                     "'): " + std::strerror(ENOENT));
  EXPECT_TRUE(fs::is_symlink(dir / "link.csv"));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"link.csv"}));
}

// a -> b -> a never ends: an error (ELOOP, as the kernel says), not an endless loop.
TEST_F(AtomicFileTest, ALoopOfLinksFails) {
  fs::create_symlink("b", dir / "a");
  fs::create_symlink("a", dir / "b");
  const std::string err = error_of([&] { tools::write_file_atomically(path("a"), "new\n"); });
  EXPECT_EQ(err.rfind("cannot write '" + path("a") + "': " + std::strerror(ELOOP), 0), 0u) << err;
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"a", "b"}));
}

// A FIFO gets the bytes through itself and stays a FIFO. The reader opens
// first, non-blocking, so that the writer's open does not wait and the test
// cannot hang; a rename over the FIFO would leave the reader with nothing.
TEST_F(AtomicFileTest, AFifoIsWrittenInPlaceAndStaysAFifo) {
  ASSERT_EQ(::mkfifo(path("pipe").c_str(), 0600), 0) << std::strerror(errno);
  const int reader = ::open(path("pipe").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0) << std::strerror(errno);
  const std::string content = "t_s,alt_m\n0,1000\n";  // well under a pipe's buffer: the write cannot block
  {
    tools::AtomicFile f(path("pipe"));
    EXPECT_EQ(f.temporary_path(), "");  // in place: no temporary
    f.write(content);
    f.commit();
  }
  EXPECT_EQ(drain(reader), content);
  ::close(reader);
  EXPECT_TRUE(fs::is_fifo(dir / "pipe"));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"pipe"}));
}

// A character device stays one: first a private copy of /dev/null (a
// regression replaces that one, and the ASSERT stops before the real one),
// then /dev/null itself.
TEST_F(AtomicFileTest, ACharacterDeviceStaysADevice) {
  const bool have_private = make_private_device(dir / "null", kNullMinor);
  if (have_private) {
    tools::write_file_atomically(path("null"), "discarded\n");
    ASSERT_TRUE(fs::is_character_file(dir / "null"));
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"null"}));  // no temporary beside it
  }
  if (!system_device_is_safe(have_private)) GTEST_SKIP() << "cannot make a private device and could replace /dev/null";
  ASSERT_TRUE(fs::is_character_file("/dev/null"));
  tools::write_file_atomically("/dev/null", "discarded\n");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// /dev/full answers every write with ENOSPC: an error naming the path, both
// when it shows at commit (a few bytes, still buffered) and at write (1 MiB,
// more than the stdio buffer), and the device stays a device.
TEST_F(AtomicFileTest, DevFullIsAnErrorNamingThePath) {
  const auto expect_enospc = [](const std::string& p) {
    const std::string expected = "cannot write '" + p + "': " + std::strerror(ENOSPC);
    EXPECT_EQ(error_of([&] { tools::write_file_atomically(p, "x\n"); }), expected);
    EXPECT_EQ(error_of([&] { tools::write_file_atomically(p, std::string(1 << 20, 'x')); }), expected);
  };
  const bool have_private = make_private_device(dir / "full", kFullMinor);
  if (have_private) {
    expect_enospc(path("full"));
    ASSERT_TRUE(fs::is_character_file(dir / "full"));
    EXPECT_EQ(names_in(dir), (std::vector<std::string>{"full"}));
  }
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this system";
  if (!system_device_is_safe(have_private)) GTEST_SKIP() << "cannot make a private device and could replace /dev/full";
  expect_enospc("/dev/full");
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

// A socket cannot be opened as a file: refused, and it stays a socket.
TEST_F(AtomicFileTest, ASocketIsRefused) {
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(s, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const std::string p = path("sock");
  ASSERT_LT(p.size(), sizeof addr.sun_path);
  std::strcpy(addr.sun_path, p.c_str());
  ASSERT_EQ(::bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0) << std::strerror(errno);
  const std::string err = error_of([&] { tools::write_file_atomically(p, "x\n"); });
  ::close(s);
  EXPECT_EQ(err, "cannot write '" + p + "': it is a socket, which cannot be opened as a file; give the path of a file");
  EXPECT_TRUE(fs::is_socket(p));
}

// A regular file is still replaced by a rename (a new inode), not written in
// place: a hard link to the old file keeps the old content.
TEST_F(AtomicFileTest, ARegularFileIsStillReplacedByRename) {
  write(dir / "run.csv", "old\n");
  fs::create_hard_link(dir / "run.csv", dir / "old.csv");
  tools::write_file_atomically(path("run.csv"), "new\n");
  EXPECT_EQ(read(dir / "run.csv"), "new\n");
  EXPECT_EQ(read(dir / "old.csv"), "old\n");
  EXPECT_EQ(fs::hard_link_count(dir / "run.csv"), 1u);
}

// A directory stays an error, as before: rename(2) onto it fails (EISDIR) and
// no temporary is left.
TEST_F(AtomicFileTest, ADirectoryIsStillAnError) {
  fs::create_directory(dir / "out");
  const std::string err = error_of([&] { tools::write_file_atomically(path("out"), "x\n"); });
  EXPECT_EQ(err, "cannot replace '" + path("out") + "': " + std::strerror(EISDIR));
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"out"}));
  EXPECT_TRUE(fs::is_empty(dir / "out"));
}

}  // namespace
