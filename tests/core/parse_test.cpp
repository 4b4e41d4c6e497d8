// core/parse: the one grammar for numbers in flags, --set, settings files and tiles.
#include "core/parse.h"

#include <gtest/gtest.h>

namespace penumbra {
namespace {

std::string integerProblem(const std::string& v) {
  std::string problem;
  EXPECT_FALSE(parseInteger(v, -100, 100, &problem)) << v;
  return problem;
}

std::string numberProblem(const std::string& v) {
  std::string problem;
  EXPECT_FALSE(parseNumber(v, -100, 100, &problem)) << v;
  return problem;
}

TEST(Parse, IntegersArePlainDecimal) {
  std::string problem;
  for (const auto& [text, value] : {std::pair{"0", 0}, {"7", 7}, {"-12", -12}, {"100", 100}, {"-0", 0}})
    EXPECT_EQ(parseInteger(text, -100, 100, &problem), value) << text << ": " << problem;
  // strtoll reads every one of these; none is how a file or message writes an integer.
  for (const char* text : {"+1", "01", "00", " 5", "5 ", "0x10", "1e2", "1.0", "", "-", "--1", "1/2"})
    EXPECT_NE(integerProblem(text).find("is not an integer"), std::string::npos) << text;
  EXPECT_EQ(integerProblem("101"), "101 is outside -100..100");
  EXPECT_EQ(integerProblem("99999999999999999999"), "'99999999999999999999' is not an integer");
}

TEST(Parse, NumbersAreDecimalWithAnOptionalFractionAndExponent) {
  std::string problem;
  for (const auto& [text, value] : {std::pair{"5", 5.0}, {"-0.25", -0.25}, {".5", 0.5}, {"5.", 5.0}, {"1e-3", 1e-3},
                                    {"2.5E+1", 25.0}, {"007", 7.0}})
    EXPECT_EQ(parseNumber(text, -100, 100, &problem), value) << text << ": " << problem;
  for (const char* text : {"0x10", "0x1p3", "+1", " 1", "1 ", "1e", "1e+", ".", "-", "", "e5", "1.2.3"})
    EXPECT_NE(numberProblem(text).find("is not a number"), std::string::npos) << text;
  for (const char* text : {"nan", "inf", "-infinity", "1e999"})
    EXPECT_NE(numberProblem(text).find("is not a finite number"), std::string::npos) << text;
  EXPECT_EQ(numberProblem("100.5"), "100.5 is outside -100..100");
}

}  // namespace
}  // namespace penumbra
