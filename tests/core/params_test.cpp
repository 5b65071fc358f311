#include "core/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace orogen {
namespace {

const std::vector<ParamSpec>& schema() {
  static const std::vector<ParamSpec> s = {
      intParam("octaves", "Octaves", 1, 16, 6, "Number of octaves"),
      floatParam("gain", "Gain", 0.0, 1.0, 0.5, "", "Amplitude ratio"),
      boolParam("tile", "Tileable", false, "Seamless"),
      enumParam("mode", "Mode", {"replace", "add"}, 1, "Blend"),
  };
  return s;
}

TEST(Params, DefaultsComeFromTheSchema) {
  ParamSet p(schema());
  EXPECT_EQ(p.getInt("octaves"), 6);
  EXPECT_FLOAT_EQ(p.getFloat("gain"), 0.5f);
  EXPECT_FALSE(p.getBool("tile"));
  EXPECT_EQ(p.getInt("mode"), 1);
}

TEST(Params, OutOfRangeNamesParameterValueAndRange) {
  ParamSet p(schema());
  auto st = p.set("octaves", 20);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().describe(),
            "parameter 'octaves': value 20 is out of range: must be an integer between 1 and 16");
  EXPECT_EQ(st.error().exitCode(), 2);
  EXPECT_EQ(p.getInt("octaves"), 6) << "a rejected value must not be stored";
}

TEST(Params, RejectsNaNInfAndFractionsForInts) {
  ParamSet p(schema());
  EXPECT_FALSE(p.set("gain", std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(p.set("gain", std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(p.set("octaves", 2.5));
  EXPECT_FALSE(p.setFromText("gain", "nan"));
  EXPECT_FALSE(p.setFromText("gain", "0.5x"));
  EXPECT_FALSE(p.setFromText("gain", ""));
}

TEST(Params, UnknownKeyListsKnownKeys) {
  ParamSet p(schema());
  auto st = p.set("octave", 3);
  ASSERT_FALSE(st);
  EXPECT_NE(st.error().message().find("known: octaves, gain, tile, mode"), std::string::npos)
      << st.error().describe();
}

// A read of a key the schema lacks is a programmer error: it must stop in every build (Release had only an
// assert, then read values_[-1]) and say which key and which keys exist.
void expectUnknownKeyThrows(const std::function<void()>& read, const std::string& what) {
  try {
    read();
    ADD_FAILURE() << what << ": an unknown key did not throw";
  } catch (const std::logic_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'octave'"), std::string::npos) << m;
    EXPECT_NE(m.find("known: octaves, gain, tile, mode"), std::string::npos) << m;
  }
}

TEST(Params, ReadingAnUnknownKeyThrowsInEveryBuild) {
  ParamSet p(schema());
  expectUnknownKeyThrows([&] { (void)p.get("octave"); }, "get");
  expectUnknownKeyThrows([&] { (void)p.getInt("octave"); }, "getInt");
  expectUnknownKeyThrows([&] { (void)p.getFloat("octave"); }, "getFloat");
  expectUnknownKeyThrows([&] { (void)p.getBool("octave"); }, "getBool");
  expectUnknownKeyThrows([&] { (void)p.getText("octave"); }, "getText");
  expectUnknownKeyThrows([&] { (void)p.format("octave"); }, "format");
  expectUnknownKeyThrows([&] { p.resetToDefault("octave"); }, "resetToDefault");
  EXPECT_THROW((void)p.format(std::size_t(4)), std::logic_error);
  // An empty set (a node without parameters) has no keys at all.
  const ParamSet none;
  EXPECT_THROW((void)none.get("octaves"), std::logic_error);
  EXPECT_EQ(p.getInt("octaves"), 6) << "known keys still read";
}

TEST(Params, ParsesTextForEveryType) {
  ParamSet p(schema());
  ASSERT_TRUE(p.setFromText("octaves", "8"));
  ASSERT_TRUE(p.setFromText("gain", "0.25"));
  ASSERT_TRUE(p.setFromText("tile", "true"));
  ASSERT_TRUE(p.setFromText("mode", "replace"));
  EXPECT_EQ(p.getInt("octaves"), 8);
  EXPECT_DOUBLE_EQ(p.get("gain"), 0.25);
  EXPECT_TRUE(p.getBool("tile"));
  EXPECT_EQ(p.getInt("mode"), 0);
  auto bad = p.setFromText("mode", "blend");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message().find("one of: replace, add"), std::string::npos);
}

TEST(Params, FormatRoundTripsExactly) {
  const auto& s = schema();
  for (double v : {0.1, 1.0 / 3.0, 0.0, 1.0, 0.123456789012345}) {
    const std::string text = formatParamValue(s[1], v);
    auto back = parseParamValue(s[1], text);
    ASSERT_TRUE(back) << text;
    EXPECT_EQ(*back, v) << text;
  }
  EXPECT_EQ(formatParamValue(s[0], 8), "8");
  EXPECT_EQ(formatParamValue(s[2], 1), "true");
  EXPECT_EQ(formatParamValue(s[3], 0), "replace");
}

}  // namespace
}  // namespace orogen
