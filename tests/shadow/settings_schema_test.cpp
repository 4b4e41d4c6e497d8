// Tests for shadow/settings_schema: every row checks, sets and reads back its own values, a
// change invalidates the precompute exactly for the rows that say so, and the README's flag
// table is the one the table prints.
#include "shadow/settings_schema.h"

#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.h"

namespace penumbra::shadow {

namespace {

// A valid value of `spec` other than its value in `s`.
std::string otherValue(const SettingSpec& spec, const ShadowSettings& s) {
  const std::string now = spec.get(s);
  switch (spec.kind) {
    case SettingSpec::Kind::kInteger: {
      const std::string lo = std::to_string(static_cast<long long>(spec.lo));
      return now == lo ? std::to_string(static_cast<long long>(spec.lo) + 1) : lo;
    }
    case SettingSpec::Kind::kNumber: return now == "0.5" ? "0.25" : "0.5";
    case SettingSpec::Kind::kBoolean: return now == "true" ? "false" : "true";
    case SettingSpec::Kind::kChoice: return spec.choices[0] == now ? spec.choices[1] : spec.choices[0];
  }
  return "";
}

}  // namespace

TEST(SettingsSchema, EveryRowTakesItsOwnValuesAndRefusesOthers) {
  const ShadowSettings defaults;
  ASSERT_GE(shadowSettingSpecs().size(), 14u);
  for (const SettingSpec& spec : shadowSettingSpecs()) {
    EXPECT_EQ(checkSetting(spec, spec.get(defaults)), "") << spec.name;  // the default is valid
    ShadowSettings s;
    const std::string v = otherValue(spec, s);
    setShadowSetting(s, spec.name, v);
    EXPECT_EQ(spec.get(s), v) << spec.name;  // read back as set
    EXPECT_NE(spec.get(s), spec.get(defaults)) << spec.name;
    // Out of range or not a name: refused with the setting's name, nothing changed.
    const std::string bad = spec.kind == SettingSpec::Kind::kInteger || spec.kind == SettingSpec::Kind::kNumber
                                ? std::to_string(static_cast<long long>(spec.hi) + 1)
                                : "bogus";
    ShadowSettings t;
    try {
      setShadowSetting(t, spec.name, bad);
      ADD_FAILURE() << spec.name << " took " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(std::string(spec.name) + ": ", 0), 0u) << e.what();
    }
    EXPECT_EQ(spec.get(t), spec.get(defaults)) << spec.name;
  }
  ShadowSettings u;
  EXPECT_THROW(setShadowSetting(u, "no-such-setting", "1"), InputError);
}

TEST(SettingsSchema, APrecomputeRowsChangeInvalidatesAndACpuRowsDoesNot) {
  int precompute = 0, cpu = 0;
  for (const SettingSpec& spec : shadowSettingSpecs()) {
    ShadowSettings a, b;
    setShadowSetting(b, spec.name, otherValue(spec, a));
    EXPECT_EQ(precomputeSettingsDiffer(a, b), spec.precompute) << spec.name;
    (spec.precompute ? precompute : cpu)++;
  }
  EXPECT_GE(cpu, 5);  // light cells, depth images and their size, tracer, coherence
  EXPECT_GE(precompute, 9);
  ShadowSettings a, b;
  b.lightModes[1] = scene::ShadowMode::kHard;
  EXPECT_TRUE(precomputeSettingsDiffer(a, b));
}

// The per-light rows: every value of every row set, read back and (for a precompute row)
// invalidating, on light 3 only; their keys and command-line arguments checked.
TEST(SettingsSchema, PerLightRowsRoundTripAndInvalidatePerLight) {
  ASSERT_FALSE(lightSettingSpecs().empty());
  for (const LightSettingSpec& spec : lightSettingSpecs()) {
    ASSERT_EQ(spec.value.kind, SettingSpec::Kind::kChoice) << spec.value.name;  // the kind these rows use
    const ShadowSettings defaults;
    const std::string def = spec.get(defaults, 3);
    for (const std::string& v : spec.value.choices) {
      ShadowSettings s;
      const std::string key = "light.3." + std::string(spec.value.name);
      std::optional<LightSettingKey> k = parseLightSettingKey(key);
      ASSERT_TRUE(k) << key;
      EXPECT_EQ(k->light, 3);
      EXPECT_EQ(k->spec, &spec);
      setLightSetting(s, 3, spec, v);
      EXPECT_EQ(spec.get(s, 3), v);
      EXPECT_EQ(spec.get(s, 2), def) << "light 2 changed with light 3";
      EXPECT_EQ(precomputeSettingsDiffer(defaults, s), spec.value.precompute && v != def) << key << "=" << v;
      EXPECT_EQ(lightsWithSettings(s), v == def ? std::vector<int>{} : std::vector<int>{3}) << key << "=" << v;
      ShadowSettings c;
      applyLightSettingArgument(c, spec, "3=" + v);
      EXPECT_EQ(spec.get(c, 3), v);
    }
    ShadowSettings s;
    EXPECT_THROW(setLightSetting(s, 3, spec, "no-such-value"), InputError);
    for (const char* arg : {"3", "=hard", "x=hard", "-1=hard", "3=no-such-value", "99999999=hard"})
      EXPECT_THROW(applyLightSettingArgument(s, spec, arg), InputError) << arg;
  }
  for (const char* key : {"light.x.mode", "light..mode", "light.3", "light.3.nothing", "lights.3.mode", "light.99999999.mode"})
    EXPECT_FALSE(parseLightSettingKey(key)) << key;
}

// A command line's per-light flags: each light once per row; a second value for the same light
// is refused (not last-wins), other lights and "+3" / "03" spellings of an index are not the same.
TEST(SettingsSchema, OneLightsRowGivenTwiceOnOneCommandLineIsRefused) {
  for (const LightSettingSpec& spec : lightSettingSpecs()) {
    const std::string name = spec.value.name, v = spec.value.choices.front(), w = spec.value.choices.back();
    ShadowSettings s;
    applyLightSettingArguments(s, {{name, "0=" + v}, {name, "1=" + w}, {name, "2=" + v}});
    EXPECT_EQ(spec.get(s, 0), v);
    EXPECT_EQ(spec.get(s, 1), w);
    for (const auto& twice : {std::vector<std::pair<std::string, std::string>>{{name, "1=" + v}, {name, "1=" + w}},
                              {{name, "1=" + v}, {name, "0=" + v}, {name, "1=" + v}}}) {
      ShadowSettings t;
      try {
        applyLightSettingArguments(t, twice);
        ADD_FAILURE() << name << ": light 1 given twice was accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("light 1's " + name + " is given twice"), std::string::npos) << e.what();
      }
    }
    for (const char* index : {"+1", "01", " 1"}) {
      ShadowSettings t;
      EXPECT_THROW(applyLightSettingArguments(t, {{name, "1=" + v}, {name, std::string(index) + "=" + v}}), InputError)
          << index << ": an index is plain decimal";
    }
  }
}

TEST(SettingsSchema, TheReadmesFlagTableIsTheTables) {
  std::ifstream in(std::string(PENUMBRA_SOURCE_DIR) + "/README.md");
  std::stringstream readme;
  readme << in.rdbuf();
  EXPECT_NE(readme.str().find(settingsMarkdown()), std::string::npos)
      << "README.md's shadow flag table is out of date; `penumbra flags` prints it:\n"
      << settingsMarkdown();
}

}  // namespace penumbra::shadow
