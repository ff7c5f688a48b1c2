#pragma once
// Validators of the CLI's numeric options. CLI11's PositiveNumber and
// NonNegativeNumber let "nan" through (NaN compares false both ways) and
// report a failure as a range up to 1.797...e308 printed in full; these take
// finite decimal numbers only and say so.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace tools {

enum class Sign { Any, NonNegative, Positive };

/// A finite decimal number of the given sign. Hexadecimal ("0x10"), "nan",
/// "inf", an empty value and text after the number are refused.
inline CLI::Validator finite_number(Sign sign) {
  return CLI::Validator(
      [sign](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || text.find_first_of("xX") != std::string::npos) {
          return "'" + text + "' is not a decimal number";
        }
        if (!std::isfinite(x)) return "must be a finite number, got '" + text + "'";
        if (sign == Sign::Positive && !(x > 0.0)) return "must be > 0, got " + text;
        if (sign == Sign::NonNegative && x < 0.0) return "must be >= 0, got " + text;
        return {};
      },
      sign == Sign::Any ? "FINITE" : sign == Sign::Positive ? "FINITE > 0" : "FINITE >= 0");
}

inline const CLI::Validator kFiniteNumber = finite_number(Sign::Any);
inline const CLI::Validator kPositiveNumber = finite_number(Sign::Positive);
inline const CLI::Validator kNonNegativeNumber = finite_number(Sign::NonNegative);

}  // namespace tools
