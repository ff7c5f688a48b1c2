#pragma once
// Splitting option values such as "theta:delta_e" or "phi_deg=0:90:15,theta_deg=-30:30:15".
#include <string>
#include <vector>

namespace tools {

/// The parts of s between separators, empty parts kept ("a::b" -> {"a", "", "b"}; "" -> {""}).
inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts(1);
  for (char c : s) {
    if (c == sep) {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  return parts;
}

}  // namespace tools
