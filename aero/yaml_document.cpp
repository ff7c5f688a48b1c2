// One YAML document from a file's text, and the text of a file, with the
// loaders' errors (aero/yaml_fields.h: parse_document, read_text_file).
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "aero/yaml_fields.h"

namespace aero::yaml_fields {

namespace {
/// Counts the documents of a YAML stream (at most two are asked for) and keeps
/// where each starts and where the second one's first node is.
class DocumentScan : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark first_start, second_start, second_node = YAML::Mark::null_mark();

  void OnDocumentStart(const YAML::Mark& m) override {
    ++documents;
    (documents == 1 ? first_start : second_start) = m;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) {
    if (documents == 2 && second_node.is_null()) second_node = m;
  }
};
}  // namespace

YAML::Node parse_document(const Reader& r, const std::string& text, const std::string& empty_fix,
                          const std::string& multi_fix) {
  // Not YAML::LoadAll: yaml-cpp 0.7 (Debian bookworm) loops forever, allocating,
  // on a document that starts with a ',' (the text "," alone hangs it; found by
  // tests/fuzz/scenario_loader_fuzz). Its parser returns the same empty document
  // again and again without consuming the token. So: count at most two documents
  // with an event handler (a second one that starts where the first did is that
  // stall), then build the first one with YAML::Load.
  DocumentScan scan;
  YAML::Node doc;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (scan.documents < 2 && parser.HandleNextDocument(scan)) {
    }
    if (scan.documents == 2 && scan.second_start.pos == scan.first_start.pos) {
      r.fail(scan.first_start, "", "malformed YAML: a ',' outside any [...] or {...}",
             "remove the ',' or put the list in brackets: [a, b]");
    }
    if (scan.documents >= 1) doc = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    r.fail(e.mark, "", "malformed YAML: " + e.msg, "fix the YAML syntax at this line (indentation, colons, brackets)");
  } catch (const YAML::Exception& e) {
    r.fail(e.mark, "", "cannot parse YAML: " + e.msg, "fix the YAML syntax");
  }
  if (scan.documents == 0 || (scan.documents == 1 && doc.IsNull())) {
    r.fail(YAML::Mark::null_mark(), "", "the file is empty", empty_fix);
  }
  if (scan.documents > 1 && doc.IsScalar()) {
    // "oops" on a line of its own above the keys: YAML reads that text as a
    // document of its own and the mapping below as a second one.
    r.fail(doc.Mark(), "", "holds the stray text '" + doc.Scalar() + "' before the first key",
           "delete it, or start the line with '#' to make it a comment");
  }
  if (scan.documents > 1) {
    r.fail(scan.second_node.is_null() ? scan.second_start : scan.second_node, "",
           "holds more than one YAML document ('---')", multi_fix);
  }
  return doc;
}

namespace {

// Aircraft, scenario and system files are a few kB (the largest shipped one,
// worlds/aircraft/f4c.yaml, is 2.6 kB). 64 MiB is far beyond any real one and
// still a bounded read: a path to /dev/zero, a disk image or a log fails at
// once instead of filling the memory.
constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{64} << 20;

/// What a file that is neither regular nor a directory is, for the message.
std::string kind_of_special_file(const std::filesystem::file_status& s) {
  namespace fs = std::filesystem;
  if (fs::is_character_file(s)) return "a character device";
  if (fs::is_block_file(s)) return "a block device";
  if (fs::is_fifo(s)) return "a FIFO (named pipe)";
  if (fs::is_socket(s)) return "a socket";
  return "an unknown kind of file";
}

/// `bytes` is "at least" when the read stopped at the cap (the file grew after its size was taken).
[[noreturn]] void fail_too_large(const std::string& path, const std::string& kind, const std::string& bytes) {
  throw LoadError(path, 0, "",
                  "too large for " + kind + ": " + bytes + " bytes (the limit is " +
                      std::to_string(kMaxTextFileBytes) + " bytes, 64 MiB)",
                  "give the path of a .yaml file (aircraft, scenario and system files are a few kB)");
}

/// The content of the open `in`, at most the cap: the read stops at cap + 1
/// bytes, so that a file growing while read is refused too, never read whole.
std::string read_bounded(std::ifstream& in, const std::string& path, const std::string& kind) {
  std::string text;
  std::array<char, 1 << 16> chunk{};
  while (in && text.size() <= kMaxTextFileBytes) {
    const std::uintmax_t room = kMaxTextFileBytes + 1 - text.size();
    in.read(chunk.data(), static_cast<std::streamsize>(std::min<std::uintmax_t>(chunk.size(), room)));
    text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw LoadError(path, 0, "", "error while reading the file", "check the file and its permissions");
  if (text.size() > kMaxTextFileBytes) fail_too_large(path, kind, "at least " + std::to_string(text.size()));
  return text;
}

}  // namespace

std::string read_text_file(const std::string& path, const std::string& kind) {
  std::error_code ec;
  const std::filesystem::path p(path);
  if (!std::filesystem::exists(p, ec)) {
    throw LoadError(path, 0, "", "file not found", "check the path (relative paths start at the working directory)");
  }
  if (std::filesystem::is_directory(p, ec)) {
    throw LoadError(path, 0, "", "is a directory, not " + kind, "give the path of a .yaml file");
  }
  // Before opening: opening a FIFO waits for a writer, and /dev/zero or
  // /dev/urandom never end. status() follows symbolic links, so a link to a
  // YAML file reads and a link to a device is refused.
  const std::filesystem::file_status st = std::filesystem::status(p, ec);
  if (!std::filesystem::is_regular_file(st)) {
    throw LoadError(path, 0, "", "not a regular file (" + kind_of_special_file(st) + ")",
                    "give the path of a .yaml file");
  }
  const std::uintmax_t size = std::filesystem::file_size(p, ec);
  if (!ec && size > kMaxTextFileBytes) fail_too_large(path, kind, std::to_string(size));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError(path, 0, "", "cannot open the file for reading", "check its permissions");
  return read_bounded(in, path, kind);
}

}  // namespace aero::yaml_fields
