// <limit>: a valid one lands in the Model with its evaluated bounds; bad ones are refused with the
// reader's usual message at the element's line (a table of edits of the base case).
#include <gtest/gtest.h>

#include "case_test_support.hpp"

namespace seiche::case_test {
namespace {

/// The base case with `limits` (whole lines) added before </case>, which is on line 24: the first
/// limit is on line 24.
std::string with_limits(const std::string& limits) {
  return edited(base_case(), {{"</case>\n", limits + "</case>\n"}});
}

TEST(CaseReaderLimit, ValidLimitsLandInTheModelWithTheirValues) {
  const ReadResult result =
      read_text(with_limits("  <limit field=\"v\" max=\"L/20\"/>\n"
                            "  <limit field=\"b\" min=\"-dx\" max=\"2*L\"/>\n"
                            "  <limit field=\"x\" min=\"0.5\"/>\n"));
  ASSERT_TRUE(result.model.has_value()) << result.diagnostics.format_all();
  const std::vector<FieldLimit>& limits = result.model->limits;
  ASSERT_EQ(limits.size(), 3u);
  EXPECT_EQ(limits[0].field, "v");
  EXPECT_FALSE(limits[0].min.has_value());
  ASSERT_TRUE(limits[0].max.has_value());
  EXPECT_EQ(*limits[0].max, 100.0 / 20.0);
  EXPECT_EQ(limits[0].where.line, 24);
  EXPECT_EQ(limits[1].field, "b");
  ASSERT_TRUE(limits[1].min && limits[1].max);
  EXPECT_EQ(*limits[1].min, -10.0);
  EXPECT_EQ(*limits[1].max, 200.0);
  EXPECT_EQ(limits[1].where.line, 25);
  EXPECT_EQ(limits[2].field, "x");
  EXPECT_EQ(*limits[2].min, 0.5);
  EXPECT_FALSE(limits[2].max.has_value());
}

TEST(CaseReaderLimit, SetOverridesReachTheBound) {
  CaseOverrides overrides{{{"L", "40"}}};
  const ReadResult result =
      read_text(with_limits("  <limit field=\"v\" max=\"L/20\"/>\n"), overrides);
  ASSERT_TRUE(result.model.has_value()) << result.diagnostics.format_all();
  ASSERT_EQ(result.model->limits.size(), 1u);
  EXPECT_EQ(*result.model->limits[0].max, 2.0);
}

TEST(CaseReaderLimit, ACaseWithoutLimitsHasNone) {
  const ReadResult result = read_text(base_case());
  ASSERT_TRUE(result.model.has_value());
  EXPECT_TRUE(result.model->limits.empty());
}

struct BadLimit {
  const char* name;
  std::string limits;    ///< lines added before </case> (line 24)
  const char* fragment;  ///< must appear in the first error's message
  int column;            ///< the caret's column (0: the message names the line only)
};

const std::vector<BadLimit>& bad_limits() {
  static const std::vector<BadLimit> table = {
      {"UnknownFieldSuggestsName", "  <limit field=\"vv\" max=\"1\"/>\n",
       "unknown field 'vv' in attribute 'field' of <limit>; did you mean 'v'? (fields: 'x', 'b' or "
       "'v')",
       17},
      {"MissingField", "  <limit max=\"1\"/>\n", "<limit> needs attribute 'field'", 0},
      {"NeitherMinNorMax", "  <limit field=\"b\"/>\n",
       "<limit> needs attribute 'min' or 'max' (or both)", 0},
      {"MinEqualToMax", "  <limit field=\"b\" min=\"2\" max=\"2\"/>\n",
       "attribute 'min' of <limit> is 2, not below its 'max' 2", 25},
      {"MinAboveMax", "  <limit field=\"b\" min=\"L\" max=\"dx\"/>\n",
       "attribute 'min' of <limit> is 100, not below its 'max' 10", 25},
      {"NonFiniteMax", "  <limit field=\"b\" max=\"1/(L-L)\"/>\n",
       "attribute 'max' of <limit>: the value is not finite (inf;", 25},
      {"NonFiniteMin", "  <limit field=\"b\" min=\"sqrt(-dx)\"/>\n",
       "attribute 'min' of <limit>: the value is not finite (nan;", 25},
      {"UnknownNameInBound", "  <limit field=\"v\" max=\"speed_limit\"/>\n",
       "attribute 'max' of <limit>: unknown name 'speed_limit'", 25},
      {"NegativeMaxOfVectorNorm", "  <limit field=\"v\" max=\"-1\"/>\n",
       "attribute 'max' of <limit> is -1, but 'v' is a vector: the limit bounds its norm", 25},
      {"UnknownAttributeListsAllowed", "  <limit field=\"b\" maxx=\"1\"/>\n",
       "unknown attribute 'maxx' of <limit>; did you mean 'max'? (allowed: 'field', 'min' or "
       "'max')",
       0},
  };
  return table;
}

/// Names a row in gtest's messages (instead of the bytes of the struct).
void PrintTo(const BadLimit& row, std::ostream* out) {
  *out << row.name;
}

class BadLimitTest : public ::testing::TestWithParam<BadLimit> {};

TEST_P(BadLimitTest, IsRefusedWithMessageLineAndColumn) {
  const BadLimit& bad = GetParam();
  const ReadResult result = read_text(with_limits(bad.limits));
  EXPECT_FALSE(result.model.has_value());
  ASSERT_TRUE(result.diagnostics.has_errors());
  const Diagnostic& first = result.diagnostics.all().front();
  EXPECT_NE(first.message.find(bad.fragment), std::string::npos)
      << "expected: " << bad.fragment << "\ngot:\n"
      << result.diagnostics.format_all();
  EXPECT_EQ(first.where.line, 24) << result.diagnostics.format_all();
  if (bad.column > 0) {
    EXPECT_EQ(first.where.column, bad.column) << result.diagnostics.format_all();
  }
}

INSTANTIATE_TEST_SUITE_P(CaseReaderLimit, BadLimitTest, ::testing::ValuesIn(bad_limits()),
                         [](const ::testing::TestParamInfo<BadLimit>& info) {
                           return std::string(info.param.name);
                         });

}  // namespace
}  // namespace seiche::case_test
