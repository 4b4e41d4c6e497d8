// Values from text (command-line flags, --set, settings files) with one-line messages that
// say what is wrong: "'abc' is not an integer", "5000 is outside 1..1024", "'nan' is not a
// finite number", "'x' is not one of a|b".
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace penumbra {

// Each returns the value, or nullopt with the problem in *problem. Integers are plain decimal
// (-?(0|[1-9][0-9]*)), numbers decimal with an optional fraction and exponent ("-0.25", ".5",
// "1e-3"): no '+', spaces, hex, leading zeros in integers, inf or nan.
std::optional<long long> parseInteger(const std::string& v, long long lo, long long hi, std::string* problem);
std::optional<double> parseNumber(const std::string& v, double lo, double hi, std::string* problem);
// true|on|1|yes and false|off|0|no.
std::optional<bool> parseBoolean(const std::string& v, std::string* problem);
// The index of v in names.
std::optional<int> parseChoice(const std::string& v, const std::vector<std::string>& names, std::string* problem);

// "lo..hi" as the messages write ranges.
std::string rangeText(double lo, double hi);

}  // namespace penumbra
