// The shared field reader/writer of common/config: number formatting that reads back exactly,
// range descriptions, path resolution, and the messages every loader relies on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "config/yaml_fields.h"
#include "options_equal.h"

namespace gbc::config_yaml {
namespace {

TEST(YamlFields, FormatNumberIsShortestAndExact) {
  EXPECT_EQ(format_number(0.5), "0.5");
  EXPECT_EQ(format_number(1.0), "1");
  EXPECT_EQ(format_number(2000.0), "2000");
  EXPECT_EQ(format_number(1000000.0), "1000000");
  EXPECT_EQ(format_number(-250.0), "-250");
  EXPECT_EQ(format_number(1e20), "1e+20");
  EXPECT_EQ(format_number(2e-4), "0.0002");
  EXPECT_EQ(format_number(1e-9), "1e-09");
  EXPECT_EQ(format_number(2.0 / 3.0), "0.6666666666666666");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), ".inf");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-.inf");
  for (const double v : {0.1, 2.0 / 3.0, M_PI, 1e-300, 123456789.125, -7.25e22, 2000.0, 9.99e16, 1e16}) {
    EXPECT_EQ(YAML::Load(format_number(v)).as<double>(), v) << format_number(v);
  }
}

TEST(YamlFields, RangesDescribeThemselves) {
  EXPECT_EQ(NumberRange::finite().describe(), "a finite number");
  EXPECT_EQ(NumberRange::at_least(0.0).describe(), "a finite number >= 0");
  EXPECT_EQ(NumberRange::above(0.0).describe(), "a finite number > 0");
  EXPECT_EQ(NumberRange::between(0.0, true, 1.0, false).describe(), "a number in (0, 1]");
  EXPECT_EQ(NumberRange::between(0.0, false, 1.0, true).describe(), "a number in [0, 1)");
  EXPECT_TRUE(NumberRange::not_nan().contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(NumberRange::not_nan().contains(std::nan("")));
  EXPECT_FALSE(NumberRange::at_least(0.0).contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(NumberRange::between(0.0, true, 1.0, false).contains(0.0));
  EXPECT_TRUE(NumberRange::between(0.0, true, 1.0, false).contains(1.0));
}

TEST(YamlFields, RelativePathsResolveAgainstTheBaseDirectory) {
  EXPECT_EQ(resolve_path("hands/dlr4.yaml", "/etc/gbc"), "/etc/gbc/hands/dlr4.yaml");
  EXPECT_EQ(resolve_path("../hands/dlr4.yaml", "/etc/gbc"), "/etc/hands/dlr4.yaml");
  EXPECT_EQ(resolve_path("/abs/dlr4.yaml", "/etc/gbc"), "/abs/dlr4.yaml");
  EXPECT_EQ(resolve_path("dlr4.yaml", ""), "dlr4.yaml");
}

TEST(YamlFields, ReaderChecksTypesRangesAndKeys) {
  const YAML::Node node = YAML::Load("{a: 1.5, n: 7, flag: yes, seed: 4294967296, extra: 0}");
  FieldReader reader(node, "section");
  double a = 0.0;
  int n = 0;
  bool flag = false;
  std::uint32_t seed = 0;
  reader.number("a", a, NumberRange::finite());
  reader.integer("n", n, 0, 10);
  reader.boolean("flag", flag);
  EXPECT_EQ(a, 1.5);
  EXPECT_EQ(n, 7);
  EXPECT_TRUE(flag);
  EXPECT_EQ(test::invalid_argument_message([&] { reader.integer("seed", seed); }),
            "section.seed must be an integer in [0, 4294967295], got 4294967296");
  EXPECT_EQ(test::invalid_argument_message([&] { reader.finish(); }),
            "unknown key 'extra' in section section; valid keys: a, n, flag, seed");
  EXPECT_EQ(test::invalid_argument_message([&] { reader.integer("a", n, 0, 10); }),
            "section.a must be an integer in [0, 10], got 1.5");
  EXPECT_EQ(test::invalid_argument_message([] { FieldReader(YAML::Load("[1, 2]"), ""); }),
            "the document must be a map of `key: value` options, got [1, 2]");
}

TEST(YamlFields, WriterWritesWhatTheReaderReads) {
  FieldWriter writer(YAML::Node(YAML::NodeType::Map));
  writer.number("x", 2.0 / 3.0, NumberRange::finite());
  writer.number_or_auto("l", 0.0, true, NumberRange::finite());
  writer.integer("seed", std::uint64_t{18446744073709551615ULL});
  auto sub = writer.child("sub");
  sub.boolean("b", false);
  YAML::Emitter out;
  out << writer.node();
  const YAML::Node back = YAML::Load(out.c_str());
  FieldReader reader(back, "");
  double x = 0.0, l = 1.0;
  bool is_auto = false, b = true;
  std::uint64_t seed = 0;
  reader.number("x", x, NumberRange::finite());
  reader.number_or_auto("l", l, is_auto, NumberRange::finite());
  reader.integer("seed", seed);
  auto sub_reader = reader.child("sub");
  sub_reader.boolean("b", b);
  sub_reader.finish();
  reader.finish();
  EXPECT_EQ(x, 2.0 / 3.0);
  EXPECT_TRUE(is_auto);
  EXPECT_EQ(l, 1.0);
  EXPECT_EQ(seed, 18446744073709551615ULL);
  EXPECT_FALSE(b);
}

}  // namespace
}  // namespace gbc::config_yaml
