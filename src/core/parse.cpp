// Text to values, with the messages every flag and setting shares.
#include "core/parse.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace penumbra {

std::string rangeText(double lo, double hi) {
  std::ostringstream o;
  o.precision(15);
  o << lo << ".." << hi;
  return o.str();
}

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Decimal as written in files and messages: -?(0|[1-9][0-9]*); no '+', spaces, hex or leading 0.
bool isDecimalInteger(const std::string& v) {
  size_t i = v.size() > 0 && v[0] == '-' ? 1 : 0;
  if (i == v.size() || (v[i] == '0' && i + 1 < v.size())) return false;
  for (; i < v.size(); ++i)
    if (!isDigit(v[i])) return false;
  return true;
}

// Decimal with an optional fraction and exponent: -?D*(.D*)?([eE][+-]?D+)? with a digit in the
// mantissa ("5", "-0.25", ".5", "1e-3"); no '+', spaces, hex, inf or nan (strtod takes them all).
bool isDecimalNumber(const std::string& v) {
  size_t i = v.size() > 0 && v[0] == '-' ? 1 : 0, digits = 0;
  for (; i < v.size() && isDigit(v[i]); ++i) ++digits;
  if (i < v.size() && v[i] == '.')
    for (++i; i < v.size() && isDigit(v[i]); ++i) ++digits;
  if (digits == 0) return false;
  if (i < v.size() && (v[i] == 'e' || v[i] == 'E')) {
    if (++i < v.size() && (v[i] == '+' || v[i] == '-')) ++i;
    if (i == v.size()) return false;
    for (; i < v.size(); ++i)
      if (!isDigit(v[i])) return false;
  }
  return i == v.size();
}

}  // namespace

std::optional<long long> parseInteger(const std::string& v, long long lo, long long hi, std::string* problem) {
  errno = 0;
  char* end = nullptr;
  long long x = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno == ERANGE) {
    *problem = "'" + v + "' is not an integer";
    return std::nullopt;
  }
  if (!isDecimalInteger(v)) {
    *problem = "'" + v + "' is not an integer in plain decimal (no '+', spaces or leading zeros)";
    return std::nullopt;
  }
  if (x < lo || x > hi) {
    *problem = v + " is outside " + rangeText(double(lo), double(hi));
    return std::nullopt;
  }
  return x;
}

std::optional<double> parseNumber(const std::string& v, double lo, double hi, std::string* problem) {
  errno = 0;
  char* end = nullptr;
  double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0') {
    *problem = "'" + v + "' is not a number";
    return std::nullopt;
  }
  if (!std::isfinite(x) || errno == ERANGE) {
    *problem = "'" + v + "' is not a finite number";
    return std::nullopt;
  }
  if (!isDecimalNumber(v)) {
    *problem = "'" + v + "' is not a number in plain decimal (no '+', spaces or hex)";
    return std::nullopt;
  }
  if (x < lo || x > hi) {
    *problem = v + " is outside " + rangeText(lo, hi);
    return std::nullopt;
  }
  return x;
}

std::optional<bool> parseBoolean(const std::string& v, std::string* problem) {
  if (v == "true" || v == "on" || v == "1" || v == "yes") return true;
  if (v == "false" || v == "off" || v == "0" || v == "no") return false;
  *problem = "'" + v + "' is not true|false";
  return std::nullopt;
}

std::optional<int> parseChoice(const std::string& v, const std::vector<std::string>& names, std::string* problem) {
  for (size_t i = 0; i < names.size(); ++i)
    if (v == names[i]) return static_cast<int>(i);
  std::string all;
  for (const std::string& n : names) all += (all.empty() ? "" : "|") + n;
  *problem = "'" + v + "' is not one of " + all;
  return std::nullopt;
}

}  // namespace penumbra
