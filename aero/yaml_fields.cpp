#include "aero/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <utility>

namespace aero {

namespace {
std::string format_message(const std::string& file, int line, const std::string& field, const std::string& reason,
                           const std::string& fix) {
  std::string s = file;
  if (line > 0) {  // appended piecewise: "literal" + std::string trips GCC 12's -Wrestrict (PR 105651)
    s += ':';
    s += std::to_string(line);
  }
  s += ": ";
  if (!field.empty()) s += "field '" + field + "': ";
  s += reason;
  if (!fix.empty()) s += "; fix: " + fix;
  return s;
}
}  // namespace

LoadError::LoadError(std::string file, int line, std::string field, std::string reason, std::string fix)
    : std::runtime_error(format_message(file, line, field, reason, fix)),
      file_(std::move(file)),
      field_(std::move(field)),
      reason_(std::move(reason)),
      fix_(std::move(fix)),
      line_(line) {}

}  // namespace aero

namespace aero::yaml_fields {

namespace {
constexpr double kMaxMagnitude = 1e16;  // see read_number
}  // namespace

int line_of(const YAML::Mark& m) { return m.is_null() ? 0 : m.line + 1; }

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::size_t edit_distance(const std::string& a0, const std::string& b0) {
  const std::string a = lower(a0), b = lower(b0);
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string alt_names(const Alts& alts) {
  std::vector<std::string> v;
  for (const auto& a : alts) v.emplace_back(a.key);
  return join(v);
}

std::string describe_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "nothing (empty value)";
    case YAML::NodeType::Scalar: {
      // Quoted as written, but one line of sensible length: control bytes
      // (binary junk, a NUL) as \xNN, and at most 60 bytes.
      std::string s;
      for (const char ch : n.Scalar()) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7f) {
          static const char* const kHex = "0123456789abcdef";
          s += "\\x";
          s += kHex[c >> 4];
          s += kHex[c & 15];
        } else {
          s += ch;
        }
        if (s.size() >= 60) {
          s += "...";
          break;
        }
      }
      return "'" + s + "'";
    }
    default: return "an undefined value";
  }
}

std::string closest(const std::string& word, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(word, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  if (!best.empty() && best_d <= std::max<std::size_t>(3, best.size() / 2)) return best;
  return {};
}

std::vector<std::string> keys_of(std::initializer_list<const Alts*> groups, std::vector<std::string> extra) {
  std::vector<std::string> k;
  for (const Alts* g : groups) {
    for (const auto& a : *g) k.emplace_back(a.key);
  }
  for (auto& e : extra) k.push_back(std::move(e));
  return k;
}

namespace {

constexpr const char* kCoreTagPrefix = "tag:yaml.org,2002:";

/// "tag:yaml.org,2002:str" -> "!!str"; other tags as written.
std::string short_tag(const std::string& tag) {
  const std::string prefix = kCoreTagPrefix;
  return tag.rfind(prefix, 0) == 0 ? "!!" + tag.substr(prefix.size()) : tag;
}

/// A plain scalar without a tag ("?", yaml-cpp's mark for a tag to resolve), or
/// one with an explicit core tag of `kinds` ("!!float 3"). "!!str 17642" is
/// text by the file's own word, not a number. Quoted scalars ("!") are checked
/// before, with their own message.
bool untagged_or(const YAML::Node& v, std::initializer_list<const char*> kinds) {
  const std::string& tag = v.Tag();
  if (tag.empty() || tag == "?") return true;
  for (const char* k : kinds)
    if (tag == std::string(kCoreTagPrefix) + k) return true;
  return false;
}

}  // namespace

double read_number(const Reader& r, const YAML::Node& v, const YAML::Mark& key_mark, const std::string& f,
                   const std::string& what) {
  if (v.IsNull()) r.fail(key_mark, f, "has no value", "write " + what + " as a number after the colon");
  if (!v.IsScalar()) {
    r.fail(v.Mark(), f, "must be a number, got " + describe_kind(v), "give " + what + " as one plain number");
  }
  if (v.Tag() == "!") {
    r.fail(v.Mark(), f, "must be a number, got the quoted text \"" + v.Scalar() + "\"",
           "remove the quotes around the number");
  }
  if (!untagged_or(v, {"int", "float"})) {
    r.fail(v.Mark(), f, "must be a number, got '" + v.Scalar() + "' tagged " + short_tag(v.Tag()),
           "remove the tag and give " + what + " as a plain number");
  }
  double x = 0.0;
  if (!YAML::convert<double>::decode(v, x)) {
    // A number whose magnitude a double cannot hold (1e400) is not "not a number".
    const std::string& text = v.Scalar();
    char* end = nullptr;
    errno = 0;
    const double y = std::strtod(text.c_str(), &end);
    if (!text.empty() && end == text.c_str() + text.size() && errno == ERANGE && std::abs(y) > 1.0) {
      r.fail(v.Mark(), f, "is out of the range of a double (|x| > 1.8e308, got " + text + ")",
             "give " + what + " as a finite number of sensible size");
    }
    r.fail(v.Mark(), f, "must be a number, got '" + v.Scalar() + "'", "give " + what + " as a plain number");
  }
  if (!std::isfinite(x)) {
    r.fail(v.Mark(), f, "must be a finite number (got " + v.Scalar() + ")", "give " + what + " as a finite number");
  }
  // No input of these files is physically that large (the largest legitimate
  // one is a random seed, <= 2^53 = 9.0e15); such a value is a typo or a unit
  // error and would overflow the physics (m g, I w^2, q S) into inf.
  if (std::abs(x) > kMaxMagnitude) {
    r.fail(v.Mark(), f, "is implausibly large (|x| > 1e16, got " + v.Scalar() + ")",
           "check the value and its unit; give " + what + " as a number of sensible size");
  }
  return x;
}

// ---- Section --------------------------------------------------------------------------------------

Section::Section(const Reader& r, const YAML::Node& node, std::string path, const YAML::Mark& mark,
                 const std::vector<std::string>& known, const std::string& what,
                 const std::vector<std::string>& suggest)
    : r_(r), path_(std::move(path)), mark_(mark) {
  if (!node.IsMap()) {
    r_.fail(node.IsNull() ? mark : node.Mark(), path_, "must be a mapping of " + what + ", got " + describe_kind(node),
            path_.empty() ? r_.root_fix() : "write it as 'key: value' lines indented under '" + path_ + ":'");
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node k = it->first;  // a copy: it-> returns a proxy temporary
    if (!k.IsScalar()) r_.fail(k.Mark(), path_, "has a key that is not a plain name", "use plain names as keys");
    Entry e{k.Scalar(), k, it->second};
    for (const auto& prior : entries_) {
      if (prior.key == e.key) {
        r_.fail(k.Mark(), field(e.key),
                "appears twice (first on line " + std::to_string(line_of(prior.key_node.Mark())) + ")",
                "keep exactly one of them");
      }
    }
    if (std::find(known.begin(), known.end(), e.key) == known.end()) {
      std::string fix = "known fields here: " + join(known);
      const std::string best = closest(e.key, suggest.empty() ? known : suggest);
      if (!best.empty()) fix = "did you mean '" + best + "'? (" + fix + ")";
      r_.fail(k.Mark(), field(e.key), "unknown field", fix);
    }
    entries_.push_back(std::move(e));
  }
}

const Section::Entry* Section::find(const std::string& key) const {
  for (const auto& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

YAML::Mark Section::key_mark(const std::string& key) const {
  const Entry* e = find(key);
  return e ? e->key_node.Mark() : mark_;
}

void Section::only(const std::vector<std::string>& allowed, const std::string& context) const {
  for (const auto& e : entries_) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    std::string fix = "remove it; " + context + " takes " + join(allowed);
    const std::string best = closest(e.key, allowed);
    if (!best.empty() && best != e.key) fix = "did you mean '" + best + "'? (" + fix + ")";
    r_.fail(e.key_node.Mark(), field(e.key), "does not apply to " + context, fix);
  }
}

std::optional<Section> Section::sub(const std::string& key, const std::vector<std::string>& known,
                                    const std::string& what, bool required) const {
  const Entry* e = find(key);
  if (!e) {
    if (required) {
      r_.fail(mark_, field(key), "missing (required section: " + what + ")",
              "add a '" + key + ":' section with " + join(known));
    }
    return std::nullopt;
  }
  return Section(r_, e->value, field(key), e->key_node.Mark(), known, what);
}

std::string Section::string(const std::string& key, bool required, const std::string& fix) const {
  const Entry* e = find(key);
  if (!e) {
    if (required) r_.fail(mark_, field(key), "missing (required)", fix);
    return {};
  }
  if (!e->value.IsScalar()) {
    r_.fail(e->value.IsNull() ? e->key_node.Mark() : e->value.Mark(), field(key),
            "must be a text, got " + describe_kind(e->value), "write it as plain text after the colon");
  }
  if (e->value.Scalar().empty()) r_.fail(e->value.Mark(), field(key), "must not be empty", fix);
  return e->value.Scalar();
}

Quantity Section::quantity(const Alts& alts, bool required, double default_si, const std::string& what) const {
  Quantity q;
  q.si = default_si;
  q.field = field(alts.front().key);
  const Entry* used = nullptr;
  double to_si = 1.0;
  for (const auto& a : alts) {
    const Entry* e = find(a.key);
    if (!e) continue;
    if (used) {
      const Entry* second = line_of(e->key_node.Mark()) >= line_of(used->key_node.Mark()) ? e : used;
      const Entry* first = second == e ? used : e;
      r_.fail(second->key_node.Mark(), field(second->key),
              "gives the same quantity as '" + field(first->key) + "' (line " +
                  std::to_string(line_of(first->key_node.Mark())) + ")",
              "keep exactly one of " + alt_names(alts));
    }
    used = e;
    to_si = a.to_si;
  }
  if (!used) {
    if (required) {
      r_.fail(mark_, q.field, "missing (required)",
              "add '" + std::string(alts.front().key) + ": <value>', " + what +
                  (alts.size() > 1 ? " (or use one of " + alt_names(alts) + ")" : std::string()));
    }
    return q;
  }
  q.key = used->key;
  q.field = field(used->key);
  q.mark = used->value.IsNull() ? used->key_node.Mark() : used->value.Mark();
  q.to_si = to_si;
  q.present = true;
  const double x = read_number(r_, used->value, used->key_node.Mark(), field(used->key), what);
  q.text = used->value.Scalar();
  q.si = to_si == kMachMarker ? x : x * to_si;
  return q;
}

long long Section::integer(const std::string& key, bool required, long long default_value, long long min,
                           long long max, const std::string& what) const {
  const Quantity q = quantity({{key.c_str(), 1.0}}, required, 0.0, what);
  if (!q.present) return default_value;
  if (q.si != std::floor(q.si)) fail_at(r_, q, "must be a whole number", "give " + what + " as a whole number");
  if (q.si < static_cast<double>(min) || q.si > static_cast<double>(max)) {
    fail_at(r_, q, "must lie between " + std::to_string(min) + " and " + std::to_string(max),
            "give " + what + " in that range");
  }
  return static_cast<long long>(q.si);
}

bool Section::boolean(const std::string& key, bool default_value, const std::string& what) const {
  const Entry* e = find(key);
  if (!e) return default_value;
  const YAML::Node& v = e->value;
  const std::string fix = "write " + key + ": true or " + key + ": false (" + what + ")";
  if (v.IsNull()) r_.fail(e->key_node.Mark(), field(key), "has no value", fix);
  if (!v.IsScalar()) r_.fail(v.Mark(), field(key), "must be true or false, got " + describe_kind(v), fix);
  bool b = false;
  if (v.Tag() == "!" || !untagged_or(v, {"bool"}) || !YAML::convert<bool>::decode(v, b)) {
    r_.fail(v.Mark(), field(key), "must be true or false, got '" + v.Scalar() + "'", fix);
  }
  return b;
}

std::string Section::choice(const std::string& key, const std::vector<std::string>& options,
                            const std::string& default_value, const std::string& what) const {
  const Entry* e = find(key);
  const std::string use = "use one of " + join(options);
  if (!e) {
    if (default_value.empty()) {
      r_.fail(mark_, field(key), "missing (required: " + what + ")", "add '" + key + ": <value>'; " + use);
    }
    return default_value;
  }
  const YAML::Node& v = e->value;
  if (v.IsNull()) r_.fail(e->key_node.Mark(), field(key), "has no value", use);
  if (!v.IsScalar()) r_.fail(v.Mark(), field(key), "must be one name (" + what + "), got " + describe_kind(v), use);
  std::string s = v.Scalar();  // not const: returned (moved) below
  if (std::find(options.begin(), options.end(), s) != options.end()) return s;
  const std::string best = closest(s, options);
  r_.fail(v.Mark(), field(key), "unknown " + what + " '" + s + "'",
          use + (best.empty() ? std::string() : " (did you mean '" + best + "'?)"));
}

std::optional<List> Section::list(const std::string& key, bool required, const std::string& what,
                                  const std::string& fix) const {
  const Entry* e = find(key);
  if (!e) {
    if (required) r_.fail(mark_, field(key), "missing (required: " + what + ")", fix);
    return std::nullopt;
  }
  if (!e->value.IsSequence()) {
    r_.fail(e->value.IsNull() ? e->key_node.Mark() : e->value.Mark(), field(key),
            "must be a list of " + what + ", got " + describe_kind(e->value),
            "write the entries as '- ...' lines under '" + key + ":' or as [a, b]");
  }
  return List{field(key), e->value, e->key_node.Mark()};
}

[[noreturn]] void fail_at(const Reader& r, const Quantity& q, const std::string& reason, const std::string& fix) {
  r.fail(q.mark, q.field, reason + (q.present ? " (got " + q.text + ")" : std::string()), fix);
}

void require_positive(const Reader& r, const Quantity& q, const std::string& fix) {
  if (!(q.si > 0.0)) fail_at(r, q, "must be > 0", fix);
}

}  // namespace aero::yaml_fields
