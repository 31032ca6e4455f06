// <let>: named sub-expressions of a group (docs/expressions.md, "Named sub-expressions"): what
// they compile to, their scope, and the errors.
#include <gtest/gtest.h>

#include "case_test_support.hpp"
#include "seiche/expr/compiler.hpp"

namespace seiche::case_test {
namespace {

/// A 2D case whose group `body` holds `items`, and a second group that holds `second`.
std::string case_with_group(const std::string& items, const std::string& second = "") {
  return "<case dimension=\"2\">\n"                                        // 1
         "  <parameters><parameter name=\"k\">2</parameter></parameters>\n"  // 2
         "  <domain lower=\"0, 0\" upper=\"10, 10\"/>\n"                    // 3
         "  <fields>\n"                                                     // 4
         "    <field name=\"h\"/> <field name=\"q\"/> <field name=\"R\"/> <field name=\"V\"/>\n"  // 5
         "  </fields>\n"                                                    // 6
         "  <particles name=\"p\" spacing=\"1\"> <box lower=\"0, 0\" upper=\"10, 10\"/>\n"  // 7
         "    <initial field=\"R\">2</initial> <initial field=\"V\">1</initial>\n"  // 8
         "  </particles>\n"                                                 // 9
         "  <equations>\n"                                                  // 10
         "    <group name=\"body\" max_iterations=\"3\">\n"                 // 11
         + items +                                                          // 12...
         "      <until>1</until>\n"
         "    </group>\n"
         "    <group name=\"second\">\n" +
         (second.empty() ? "      <equation field=\"q\">h</equation>\n" : second) +
         "    </group>\n"
         "  </equations>\n"
         "  <integrator end_time=\"1\"><time_step>0.1</time_step></integrator>\n"
         "  <output fields=\"h, q\"/>\n"
         "</case>\n";
}

struct Compiled {
  std::optional<plan::Plan> plan;
  std::string messages;
};

Compiled compile(const std::string& text) {
  ReadResult read = read_text(text);
  Compiled result;
  if (read.model) result.plan = expr::compile_model(*read.model, read.diagnostics);
  result.messages = read.diagnostics.format_all();
  return result;
}

TEST(Let, CompilesToTheSameCodeAsItsTextWrittenAtEachUse) {
  const Compiled with_let = compile(case_with_group(
      "      <let name=\"s\">k*h + sum(V_j*(h_j - h_i)*W(R_i))</let>\n"
      "      <let name=\"s2\">s*s</let>\n"
      "      <equation field=\"q\">s2 + sum(V_j*(s_j - s_i)*W(R_i))</equation>\n"
      "      <equation field=\"h\">s + q</equation>\n"));
  const Compiled by_hand = compile(case_with_group(
      "      <equation field=\"q\">((k*h + sum(V_j*(h_j - h_i)*W(R_i)))*(k*h + sum(V_j*(h_j - h_i)*W(R_i))))"
      " + sum(V_j*((k*h_j) - (k*h_i))*W(R_i))</equation>\n"
      "      <equation field=\"h\">(k*h + sum(V_j*(h_j - h_i)*W(R_i))) + q</equation>\n"));
  // s_j inside a pair term cannot hold a pair sum: so the pair-term use above is of a let without one.
  EXPECT_FALSE(with_let.plan) << "s holds a sum(); s_j inside a pair term must be refused";
  EXPECT_NE(with_let.messages.find("error"), std::string::npos);

  const Compiled pointwise = compile(case_with_group(
      "      <let name=\"s\">k*h + sum(V_j*(h_j - h_i)*W(R_i))</let>\n"
      "      <let name=\"s2\">s*s</let>\n"
      "      <let name=\"u\">k*h</let>\n"
      "      <equation field=\"q\">s2 + sum(V_j*(u_j - u_i)*W(R_i))</equation>\n"
      "      <equation field=\"h\">s + q</equation>\n"));
  ASSERT_TRUE(pointwise.plan) << pointwise.messages;
  ASSERT_TRUE(by_hand.plan) << by_hand.messages;
  EXPECT_EQ(pointwise.plan->describe(), by_hand.plan->describe());
}

TEST(Let, IsNotVisibleBeforeItNorInAnotherGroup) {
  const Compiled before = compile(case_with_group(
      "      <equation field=\"q\">s</equation>\n"
      "      <let name=\"s\">k*h</let>\n"
      "      <equation field=\"h\">s</equation>\n"));
  EXPECT_FALSE(before.plan);
  EXPECT_NE(before.messages.find("test.xml:12: error: unknown name 's'"), std::string::npos) << before.messages;

  const Compiled elsewhere = compile(case_with_group(
      "      <let name=\"s\">k*h</let>\n"
      "      <equation field=\"h\">s</equation>\n",
      "      <equation field=\"q\">s</equation>\n"));
  EXPECT_FALSE(elsewhere.plan);
  EXPECT_NE(elsewhere.messages.find("unknown name 's'"), std::string::npos) << elsewhere.messages;
}

TEST(Let, TheUntilOfItsGroupMayUseIt) {
  std::string text = case_with_group("      <let name=\"change\">abs(h - q)</let>\n"
                                     "      <equation field=\"h\">q</equation>\n");
  text.replace(text.find("<until>1</until>"), 16, "<until>max_all(change) &lt; 1</until>");
  const Compiled compiled = compile(text);
  EXPECT_TRUE(compiled.plan) << compiled.messages;
}

TEST(Let, AnErrorInsideItPointsIntoItsText) {
  const Compiled compiled = compile(case_with_group(
      "      <let name=\"s\">k*hh</let>\n"
      "      <equation field=\"h\">s</equation>\n"));
  EXPECT_FALSE(compiled.plan);
  const auto [line, column] = position_of(case_with_group("      <let name=\"s\">k*hh</let>\n"), "hh");
  EXPECT_NE(compiled.messages.find("test.xml:" + std::to_string(line) + ": error: unknown name 'hh'; did you mean 'h'?"),
            std::string::npos) << compiled.messages;
  EXPECT_NE(compiled.messages.find("^ column " + std::to_string(column)), std::string::npos) << compiled.messages;
}

TEST(Let, ANameThatClashesIsRefused) {
  for (const char* name : {"k", "h", "x", "sum"}) {
    const ReadResult read = read_text(case_with_group(std::string("      <let name=\"") + name +
                                                      "\">1</let>\n      <equation field=\"h\">1</equation>\n"));
    EXPECT_FALSE(read.model) << name;
    EXPECT_NE(read.diagnostics.format_all().find("bad <let> name"), std::string::npos)
        << name << ": " << read.diagnostics.format_all();
  }
  const ReadResult twice = read_text(case_with_group("      <let name=\"s\">1</let>\n      <let name=\"s\">2</let>\n"
                                                     "      <equation field=\"h\">s</equation>\n"));
  EXPECT_FALSE(twice.model);
  EXPECT_NE(twice.diagnostics.format_all().find("already has a <let> 's'"), std::string::npos)
      << twice.diagnostics.format_all();
}

TEST(PreviousOfATensorField, IsATensor) {
  const std::string text =
      "<case dimension=\"2\">\n"
      "  <domain lower=\"0, 0\" upper=\"10, 10\"/>\n"
      "  <fields> <field name=\"T\" type=\"tensor\"/> <field name=\"h\"/> </fields>\n"
      "  <particles name=\"p\" spacing=\"1\"> <box lower=\"0, 0\" upper=\"10, 10\"/> </particles>\n"
      "  <equations>\n"
      "    <group name=\"iterate\" max_iterations=\"3\">\n"
      "      <equation field=\"T\">0.5*(T + outer(x, x))</equation>\n"
      "      <equation field=\"h\">trace(previous(T))</equation>\n"
      "      <until>max_all(norm(T - previous(T))) &lt; 1e-3</until>\n"
      "    </group>\n"
      "  </equations>\n"
      "  <integrator end_time=\"1\"><time_step>0.1</time_step></integrator>\n"
      "</case>\n";
  const Compiled compiled = compile(text);
  ASSERT_TRUE(compiled.plan) << compiled.messages;
  // The copy at the start of each iteration holds all four components.
  const std::string plan = compiled.plan->describe();
  bool all_stored = false;
  std::size_t line_start = 0;
  while (line_start < plan.size()) {
    const std::size_t line_end = std::min(plan.find('\n', line_start), plan.size());
    const std::string line = plan.substr(line_start, line_end - line_start);
    if (line.find("stores:") != std::string::npos)
      all_stored = all_stored || (line.find("previous_T.xx") != std::string::npos &&
                                  line.find("previous_T.yy") != std::string::npos);
    line_start = line_end + 1;
  }
  EXPECT_TRUE(all_stored) << plan;
}

}  // namespace
}  // namespace seiche::case_test
