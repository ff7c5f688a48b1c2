#pragma once
// Shared machinery of the YAML file loaders (aero/aircraft_loader.cpp,
// aero/scenario_loader.cpp, and tools/lqr_system.cpp, which links yaml-cpp
// itself). Not for public headers: it includes yaml-cpp, which the public
// loader headers do not.
//
// What a loader gets from here:
//  - Reader: the file name; fail() throws LoadError at a YAML mark.
//  - Section: one YAML mapping with its dotted path ("aircraft[0].initial.trim").
//    It rejects keys it does not know (suggesting the nearest known key by edit
//    distance) and keys that appear twice, and reads typed values from its keys:
//    quantity() takes one of several unit-suffixed alternatives (speed_m_s,
//    speed_kt, ...) and converts it to SI at load time; integer(), boolean(),
//    choice(), string(), list() and sub() the rest.
//  - parse_document(), read_text_file(): text -> one YAML document; a path ->
//    its text; both throw LoadError for malformed/missing input.
//  - read_mass_properties(): the mass/inertia keys shared by aircraft files and
//    scenario rigid bodies, with their physical checks.
//
// Every failure is an aero::LoadError "FILE:LINE: field 'a.b': reason; fix: ...".
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "aero/aircraft.h"
#include "aero/load_error.h"

namespace aero::yaml_fields {

// ---- units (exact definitions) ----------------------------------------------------------------
inline constexpr double kFt = 0.3048;                          // m
inline constexpr double kLbf = 4.4482216152605;                // N
inline constexpr double kG0 = 9.80665;                         // m/s^2
inline constexpr double kLbm = 0.45359237;                     // kg
inline constexpr double kSlug = kLbf / kFt;                    // kg  (lbf s^2 / ft)
inline constexpr double kSlugFt2 = kSlug * kFt * kFt;          // kg m^2
inline constexpr double kSlugFt3 = kSlug / (kFt * kFt * kFt);  // kg/m^3
inline constexpr double kKt = 1852.0 / 3600.0;                 // m/s
inline constexpr double kDeg = M_PI / 180.0;                   // rad
inline constexpr double kPerDeg = 180.0 / M_PI;                // (1/deg) -> (1/rad)
/// Alt::to_si marker: the value is a Mach number; Section::quantity returns it
/// unscaled and the caller multiplies by the speed of sound.
inline constexpr double kMachMarker = -1.0;

/// One spelling of a quantity: its key and the factor to SI.
struct Alt {
  const char* key;
  double to_si;  ///< SI value = file value * to_si (kMachMarker: see above)
};
using Alts = std::vector<Alt>;

/// A number read from the file, with where it came from.
struct Quantity {
  double si = 0.0;
  std::string key;    ///< the alternative used (empty: default)
  std::string field;  ///< dotted path of that key
  std::string text;   ///< as written
  YAML::Mark mark;    ///< of the value
  double to_si = 1.0;
  bool present = false;
};

int line_of(const YAML::Mark& m);  ///< 1-based; 0 for a null mark
std::string lower(std::string s);
std::size_t edit_distance(const std::string& a, const std::string& b);  ///< case-insensitive Levenshtein
std::string join(const std::vector<std::string>& v);                    ///< "a, b, c"
std::string alt_names(const Alts& alts);
std::string describe_kind(const YAML::Node& n);  ///< "a mapping", "a list", "'text'", ...
/// The entry of `known` nearest to `word` when it is close enough to suggest
/// (edit distance <= max(3, length / 2)), else "".
std::string closest(const std::string& word, const std::vector<std::string>& known);
/// All keys of the alternative groups, then `extra`.
std::vector<std::string> keys_of(std::initializer_list<const Alts*> groups, std::vector<std::string> extra = {});

class Reader {
 public:
  /// `root_fix`: the fix offered when the whole document is not a mapping.
  Reader(std::string file, std::string root_fix) : file_(std::move(file)), root_fix_(std::move(root_fix)) {}
  const std::string& file() const { return file_; }
  const std::string& root_fix() const { return root_fix_; }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& field, const std::string& reason,
                         const std::string& fix) const {
    throw LoadError(file_, line_of(mark), field, reason, fix);
  }

 private:
  std::string file_, root_fix_;
};

/// A number from a scalar node: rejects empty values, non-scalars, quoted
/// text, non-numbers, numbers beyond a double's range (1e400), NaN/inf, and
/// |x| > 1e16 (no input of these files is that large; a typo or unit error
/// that would overflow the physics). `key_mark` locates an empty value.
double read_number(const Reader& r, const YAML::Node& v, const YAML::Mark& key_mark, const std::string& field,
                   const std::string& what);

/// A YAML sequence under a key, with its dotted path.
struct List {
  std::string path;  ///< e.g. "aircraft"
  YAML::Node node;   ///< the sequence
  YAML::Mark mark;   ///< of the key
  std::size_t size() const { return node.size(); }
  std::string field(std::size_t i) const { return path + "[" + std::to_string(i) + "]"; }
  YAML::Node at(std::size_t i) const { return node[i]; }
  YAML::Mark mark_of(std::size_t i) const { return node[i].Mark(); }
};

/// One YAML mapping with its dotted path; knows its keys, rejects unknown and duplicate ones.
/// Holds a reference to the Reader, which must outlive it.
class Section {
 public:
  struct Entry {
    std::string key;
    YAML::Node key_node, value;
  };

  /// Throws when `node` is not a mapping (fix: r.root_fix() for the root, path empty),
  /// has a non-scalar or duplicate key, or a key not in `known`. An unknown key
  /// gets the nearest of `suggest` suggested (empty: of `known`), e.g. only the
  /// keys that fit the entry's already-known kind.
  Section(const Reader& r, const YAML::Node& node, std::string path, const YAML::Mark& mark,
          const std::vector<std::string>& known, const std::string& what,
          const std::vector<std::string>& suggest = {});

  std::string field(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }
  const Reader& reader() const { return r_; }
  const std::vector<Entry>& entries() const { return entries_; }

  const Entry* find(const std::string& key) const;
  bool has(const std::string& key) const { return find(key) != nullptr; }
  /// Mark of a key (the section's own mark when absent).
  YAML::Mark key_mark(const std::string& key) const;

  /// Fails on the first present key that is not in `allowed`, saying it does
  /// not apply to `context` (e.g. "type step") and listing what does.
  void only(const std::vector<std::string>& allowed, const std::string& context) const;

  /// A sub-mapping; nullopt when absent (and not required).
  std::optional<Section> sub(const std::string& key, const std::vector<std::string>& known, const std::string& what,
                             bool required) const;

  /// A non-empty plain text; "" when absent and not required.
  std::string string(const std::string& key, bool required, const std::string& fix) const;

  /// Exactly one of the alternatives (or none: default / required error), converted to SI.
  /// `what` describes the quantity for the fix hints.
  Quantity quantity(const Alts& alts, bool required, double default_si, const std::string& what) const;

  /// A whole number in [min, max]; `default_value` when absent and not required.
  long long integer(const std::string& key, bool required, long long default_value, long long min, long long max,
                    const std::string& what) const;

  /// true/false (also yes/no, on/off); `default_value` when absent.
  bool boolean(const std::string& key, bool default_value, const std::string& what) const;

  /// One of `options` (exact spelling); `default_value` when absent (required when it is empty).
  /// An unknown value fails with the nearest option suggested.
  std::string choice(const std::string& key, const std::vector<std::string>& options,
                     const std::string& default_value, const std::string& what) const;

  /// A YAML list under `key`; nullopt when absent and not required. Fails when
  /// the value is not a list (an empty value is not a list).
  std::optional<List> list(const std::string& key, bool required, const std::string& what,
                           const std::string& fix) const;

 private:
  const Reader& r_;
  std::string path_;
  YAML::Mark mark_;
  std::vector<Entry> entries_;
};

[[noreturn]] void fail_at(const Reader& r, const Quantity& q, const std::string& reason, const std::string& fix);
void require_positive(const Reader& r, const Quantity& q, const std::string& fix);

/// Parses `text` as exactly one YAML document. Fails for malformed YAML,
/// an empty text (fix: `empty_fix`) and more than one document (fix: `multi_fix`).
YAML::Node parse_document(const Reader& r, const std::string& text, const std::string& empty_fix,
                          const std::string& multi_fix);

/// The whole content of the file at `path` (symbolic links followed). Fails (no
/// line) when it is missing, a directory ("is a directory, not <kind>"), not a
/// regular file ("not a regular file (a character device)": /dev/zero, a FIFO),
/// larger than 64 MiB ("too large for <kind>": checked before reading, and the
/// read stops there), or unreadable.
std::string read_text_file(const std::string& path, const std::string& kind);

// ---- mass properties (aircraft files' "mass:" section, scenario rigid bodies) ------------------

/// mass_kg | mass_slug | mass_lbm | weight_N | weight_lb, Ixx/Iyy/Izz/Ixz _kg_m2 | _slug_ft2.
const std::vector<std::string>& mass_property_keys();

/// Reads the mass keys of `s` (mass and Ixx, Iyy, Izz required, Ixz default 0)
/// and checks mass > 0, I > 0, the triangle inequalities of a rigid body
/// (each moment <= the sum of the other two) and Ixx Izz - Ixz^2 > 0.
/// `body` names the object in the fix hints ("aircraft", "rigid body").
MassProperties read_mass_properties(const Section& s, const std::string& body);

}  // namespace aero::yaml_fields
