// Bad input through the real binary, as a table (docs/errors.md): each row breaks a small valid
// case, and both `seiche run` and `seiche check` must exit 2 with the row's messages on stderr
// (`FILE:LINE: error: ...`, the caret's column where the error is inside a value), never crash,
// and write nothing: no output folder, no file of any kind.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "seiche_process.hpp"

namespace seiche::errors_test {
namespace {

/// A valid 1D case: 4 particles, one rate, a run of two steps. Line numbers matter to the table.
const std::string kBaseCase = R"(<?xml version="1.0"?>
<case dimension="1">
  <parameters>
    <parameter name="dx">0.25</parameter>
    <parameter name="L">1</parameter>
    <parameter name="k">2</parameter>
  </parameters>
  <domain lower="-L" upper="L"/>
  <fields>
    <field name="q"/>
    <field name="v" type="vector"/>
  </fields>
  <particles name="water" spacing="dx">
    <box lower="-L/2" upper="L/2"/>
    <initial field="q">1 + x.x</initial>
  </particles>
  <equations>
    <group name="decay">
      <rate field="q">-k * q</rate>
    </group>
  </equations>
  <integrator scheme="symplectic_euler" end_time="0.1">
    <time_step>0.05</time_step>
  </integrator>
  <output frames="1"/>
</case>
)";

using Edits = std::vector<std::pair<std::string, std::string>>;

struct BadInput {
  const char* name;
  Edits edits;                          ///< each: replace the first FIND by REPLACEMENT
  std::string arguments;                ///< after `CASE.xml` (e.g. --set ...)
  std::vector<std::string> fragments;   ///< each must appear on stderr
};

/// The base case with `edits` applied; an edit that finds nothing is a broken row.
std::string edited_case(const Edits& edits) {
  std::string text = kBaseCase;
  for (const auto& [find, replacement] : edits) {
    const std::size_t at = text.find(find);
    if (at == std::string::npos) {
      ADD_FAILURE() << "the base case has no '" << find << "'";
      continue;
    }
    text.replace(at, find.size(), replacement);
  }
  return text;
}

/// A row whose case is not an edit of the base case: the file is `text` as it is.
Edits whole_file(const std::string& text) { return {{kBaseCase, text}}; }

const std::string kParticles =
    "  <particles name=\"water\" spacing=\"dx\">\n    <box lower=\"-L/2\" upper=\"L/2\"/>\n"
    "    <initial field=\"q\">1 + x.x</initial>\n  </particles>\n";

const std::vector<BadInput>& bad_inputs() {
  static const std::vector<BadInput> table = {
      // Malformed XML. tinyxml2 reports a runaway attribute value where it ends, at the next quote.
      {"MalformedXmlUnclosedQuote", {{"upper=\"L\"/>", "upper=\"L/>"}}, "",
       {"bad.xml:10: error: malformed XML: a malformed attribute"}},
      {"MalformedXmlMismatchedEndTag", {{"  </fields>", "  </field>"}}, "",
       {"bad.xml:9: error: malformed XML: an element that is not closed, or closed by another name's end tag"}},
      {"MalformedXmlTruncatedFile", whole_file(kBaseCase.substr(0, kBaseCase.find("type=\"vector\""))), "",
       {"bad.xml:11: error: malformed XML: a malformed tag (XMLElement name=field)"}},
      {"MalformedXmlNotXmlAtAll", whole_file("PK\x03\x04 a zip archive, not a case"), "",
       {"bad.xml:1: error: malformed XML: malformed text"}},
      // (tinyxml2's generic XML_ERROR_PARSING today: only the position and the prefix are pinned.)
      {"MalformedXmlRootNeverClosed", {{"</case>", ""}}, "", {"bad.xml:2: error: malformed XML: "}},
      {"MalformedXmlEmptyFile", whole_file(""), "", {"bad.xml: error: malformed XML: the file is empty"}},
      // Unknown names: elements, attributes, names in expressions and parameters, --set names.
      {"UnknownElement", {{"<output frames", "<outptu frames"}}, "",
       {"bad.xml:25: error: unknown element <outptu> in <case>; did you mean <output>?"}},
      {"UnknownAttribute", {{"spacing=\"dx\"", "spcing=\"dx\""}}, "",
       {"bad.xml:13: error: unknown attribute 'spcing' of <particles>; did you mean 'spacing'?", "^ column 35"}},
      {"UnknownNameInExpression", {{"-k * q", "-kk * q"}}, "",
       {"bad.xml:19: error: unknown name 'kk'; did you mean 'k'?", "^ column 24"}},
      {"UnknownFunctionInExpression", {{"1 + x.x", "sinn(x.x)"}}, "",
       {"bad.xml:15: error: unknown function 'sinn'; did you mean 'sin'?", "^ column 24"}},
      {"UnknownFieldOfRate", {{"field=\"q\">-k", "field=\"qq\">-k"}}, "",
       {"bad.xml:19: error: unknown field 'qq' in attribute 'field' of <rate>; did you mean 'q'?"}},
      {"UnknownNameInParameter", {{">2<", ">LL*2<"}}, "",
       {"bad.xml:6: error: parameter 'k': unknown name 'LL'; did you mean 'L'?", "^ column 25"}},
      {"UnknownNameInSet", {}, "--set kk=3",
       {"command line: error: unknown parameter 'kk' in --set kk=3; did you mean 'k'?"}},
      // Type errors: scalar / vector mismatches, components, whole numbers, choices.
      {"VectorRateOfScalarField", {{"-k * q", "v"}}, "",
       {"bad.xml:19: error: the rate of 'q' is a vector, but 'q' is a scalar field"}},
      {"ScalarPlusVector", {{"-k * q", "q + v"}}, "",
       {"bad.xml:19: error: '+' between a scalar and a vector", "^ column 25"}},
      {"ScalarFunctionOfVector", {{"-k * q", "sin(v)"}}, "",
       {"bad.xml:19: error: 'sin' expects a scalar argument, got a vector", "^ column 27"}},
      {"VectorFunctionOfScalar", {{"-k * q", "norm(q)"}}, "",
       {"bad.xml:19: error: 'norm' expects a vector argument, got a scalar"}},
      {"ComponentBeyondDimension", {{"-k * q", "v.y"}}, "",
       {"bad.xml:19: error: component 'y' does not exist in 1D"}},
      {"FractionalInteger", {{"frames=\"1\"", "frames=\"1.5\""}}, "",
       {"bad.xml:25: error: attribute 'frames' of <output> must be a whole number, but it is 1.5"}},
      {"UnknownFieldType", {{"type=\"vector\"", "type=\"matrix\""}}, "",
       {"bad.xml:11: error: attribute 'type' of <field> is 'matrix' (allowed values: 'scalar', 'vector' or 'tensor')"}},
      // Circular parameter definitions.
      {"CircularParameters", {{">0.25<", ">L/4<"}, {">1<", ">8*dx<"}}, "",
       {"bad.xml:4: error: circular parameter references: 'dx' uses 'L', which uses 'dx'"}},
      {"CircularParametersThroughThree", {{">0.25<", ">k/8<"}, {">1<", ">4*dx<"}, {">2<", ">L*2<"}}, "",
       {"bad.xml:4: error: circular parameter references: 'dx' uses 'k', which uses 'L', which uses 'dx'"}},
      {"ParameterUsesItself", {{">0.25<", ">dx+1<"}}, "", {"bad.xml:4: error: parameter 'dx' uses itself"}},
      {"ParameterUsesOneDefinedLater", {{">0.25<", ">L/4<"}}, "",
       {"bad.xml:4: error: parameter 'dx' uses 'L', which is defined later (line 5)"}},
      // Division by zero (and other non-finite values) in parameters and numeric attributes.
      {"ParameterDivisionByZero", {{">2<", ">1/(L-1)<"}}, "",
       {"bad.xml:6: error: parameter 'k': the value is not finite (inf;", "^ column 25"}},
      {"ParameterZeroOverZero", {{">2<", ">0/0<"}}, "", {"bad.xml:6: error: parameter 'k': the value is not finite (nan;"}},
      {"ParameterLogOfZero", {{">2<", ">log(0)<"}}, "", {"bad.xml:6: error: parameter 'k': the value is not finite (inf;"}},
      {"AttributeDivisionByZero", {{"end_time=\"0.1\"", "end_time=\"1/(k-2)\""}}, "",
       {"bad.xml:22: error: attribute 'end_time' of <integrator>: the value is not finite (inf;", "^ column 51"}},
      {"SetDivisionByZero", {}, "--set k=1/0",
       {"command line:1: error: parameter 'k': the value is not finite (inf;"}},
      // A case's <limit>s (docs/case-format.md): a declared field and a finite bound, min < max.
      {"UnknownFieldOfLimit", {{"</case>", "  <limit field=\"qq\" max=\"1\"/>\n</case>"}}, "",
       {"bad.xml:26: error: unknown field 'qq' in attribute 'field' of <limit>; did you mean 'q'?", "^ column 17"}},
      {"LimitWithoutBound", {{"</case>", "  <limit field=\"q\"/>\n</case>"}}, "",
       {"bad.xml:26: error: <limit> needs attribute 'min' or 'max' (or both)"}},
      {"LimitMinNotBelowMax", {{"</case>", "  <limit field=\"q\" min=\"k\" max=\"1\"/>\n</case>"}}, "",
       {"bad.xml:26: error: attribute 'min' of <limit> is 2, not below its 'max' 1", "^ column 25"}},
      {"LimitDivisionByZero", {{"</case>", "  <limit field=\"v\" max=\"1/(k-2)\"/>\n</case>"}}, "",
       {"bad.xml:26: error: attribute 'max' of <limit>: the value is not finite (inf;", "^ column 25"}},
      // Input that would otherwise run and do something other than what it says.
      {"EllipseWallIn1D",
       {{"  <equations>\n",
         "  <boundaries>\n    <wall> <ellipse centre=\"0\" semi_axes=\"0.8\"/> </wall>\n  </boundaries>\n  <equations>\n"}},
       "", {"bad.xml:18: error: an <ellipse> wall needs a 2D case (this one is 1D); in 1D and 3D a wall is a <box>"}},
      {"TwoRatesForOneField", {{"      <rate field=\"q\">-k * q</rate>\n",
                                "      <rate field=\"q\">-k * q</rate>\n      <rate field=\"q\">q</rate>\n"}},
       "", {"bad.xml:20: error: a second <rate> for 'q' in group 'decay' (the first is on line 19); a group gives "
            "a field one rate: write their sum in one <rate>"}},
      {"EquationAfterTheRateOfItsField",
       {{"      <rate field=\"q\">-k * q</rate>\n",
         "      <rate field=\"q\">-k * q</rate>\n      <equation field=\"q\">max(q, 0)</equation>\n"}},
       "", {"bad.xml:20: error: an <equation> for 'q' after its <rate> (line 19) in group 'decay': the rate is "
            "applied after all the group's equations"}},
      {"EquationForAFieldHeunAdvances",
       {{"scheme=\"symplectic_euler\"", "scheme=\"heun\""},
        {"      <rate field=\"q\">-k * q</rate>\n",
         "      <equation field=\"q\">max(q, 0)</equation>\n      <rate field=\"q\">-k * q</rate>\n"}},
       "", {"bad.xml:19: error: an <equation> for 'q', which has a <rate> (line 20): scheme 'heun' ends the step "
            "with a combination of its stages' values, so the assignment would not be what 'q' becomes; use "
            "scheme 'symplectic_euler', or assign another field"}},
      {"SecondRootElement", {{"</case>\n", "</case>\n<case dimension=\"1\"/>\n"}}, "",
       {"bad.xml:27: error: a second root element <case> after </case>; a file holds one <case>"}},
      // Empty particle sets, and none at all.
      {"EmptyBox", {{"<box lower=\"-L/2\" upper=\"L/2\"/>", "<box lower=\"0.1\" upper=\"0.2\"/>"}}, "",
       {"bad.xml:13: error: particle set 'water' is empty: no point of its square lattice (spacing 0.25) lies "
        "inside its <box>"}},
      {"EmptyEllipse", {{"<box lower=\"-L/2\" upper=\"L/2\"/>", "<ellipse centre=\"0.5\" semi_axes=\"0.05\"/>"}}, "",
       {"bad.xml:13: error: particle set 'water' is empty: no point of its square lattice (spacing 0.25) lies "
        "inside its <ellipse>"}},
      {"ZeroSpacing", {}, "--set dx=0", {"bad.xml:13: error: attribute 'spacing' of <particles> is 0; it must be > 0"}},
      {"NoParticleSet", {{kParticles, ""}}, "", {"bad.xml:2: error: <case> needs at least one <particles>"}},
      // Too many particles for memory: refused by the reader, before anything is allocated.
      {"ParticleCountTooLargeForMemory", {}, "--set dx=1e-13",
       {"bad.xml:13: error: the case would make about 1e+13 particles, needing about ",
        "GB of memory is available; use a coarser spacing"}},
      {"ParticleCountJustTooLargeForMemory", {}, "--set dx=1e-9",
       {"bad.xml:13: error: the case would make about 1e+09 particles", "GB of memory is available"}},
  };
  return table;
}

/// Names a row in gtest's messages (instead of the bytes of the struct).
void PrintTo(const BadInput& row, std::ostream* out) { *out << row.name; }

class BadCaseCli : public ::testing::TestWithParam<BadInput> {};

void expect_refused(const BadInput& row, const std::string& command) {
  const std::string folder = scratch_folder(std::string(row.name) + "_" + command);
  write_file(folder + "/bad.xml", edited_case(row.edits));
  const Outcome outcome = run_seiche(folder, command + " bad.xml " + row.arguments);
  EXPECT_EQ(outcome.exit_code, 2) << command << "\n" << outcome.err;
  for (const std::string& fragment : row.fragments)
    EXPECT_NE(outcome.err.find(fragment), std::string::npos)
        << command << ": stderr lacks \"" << fragment << "\":\n" << outcome.err;
  EXPECT_EQ(outcome.err.find("internal error"), std::string::npos) << outcome.err;
  EXPECT_EQ(files_left(folder, {"bad.xml"}), std::vector<std::string>{}) << command;
}

TEST_P(BadCaseCli, RunExitsTwoWithTheMessageAndWritesNothing) { expect_refused(GetParam(), "run"); }

TEST_P(BadCaseCli, CheckExitsTwoWithTheMessage) { expect_refused(GetParam(), "check"); }

INSTANTIATE_TEST_SUITE_P(Rows, BadCaseCli, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

// The control: the unedited base case runs, exits 0 and writes its output, so the rows above
// fail for their edit, and the "nothing written" check would see files if there were any.
TEST(BadCaseCliControl, TheBaseCaseRunsAndWritesItsOutput) {
  const std::string folder = scratch_folder("control");
  write_file(folder + "/bad.xml", kBaseCase);
  const Outcome outcome = run_seiche(folder, "run bad.xml --quiet");
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_EQ(outcome.err, "");
  const std::vector<std::string> left = files_left(folder, {"bad.xml"});
  EXPECT_NE(std::find(left.begin(), left.end(), "out/bad/bad.pvd"), left.end());
  EXPECT_NE(std::find(left.begin(), left.end(), "out/bad/bad_000001.vtp"), left.end());
}

// "Before allocating": 1e9 particles (the box is 1 long, dx = 1e-9) would need 8 GB for their
// positions alone. The refusal must come from the estimate, so the process never grows anywhere
// near that (the largest resident size of any child process of this test stays under 1 GB, ASan's
// shadow memory included).
TEST(TooLargeForMemory, IsRefusedBeforeAnyParticleIsAllocated) {
  const std::string folder = scratch_folder("too_large_rss");
  write_file(folder + "/bad.xml", kBaseCase);
  const Outcome outcome = run_seiche(folder, "run bad.xml --set dx=1e-9");
  EXPECT_EQ(outcome.exit_code, 2) << outcome.err;
  rusage usage{};
  ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &usage), 0);
  const double peak_megabytes = static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB
  EXPECT_LT(peak_megabytes, 1024.0);
  EXPECT_EQ(files_left(folder, {"bad.xml"}), std::vector<std::string>{});
}

}  // namespace
}  // namespace seiche::errors_test
