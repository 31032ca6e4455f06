// Bad cases, as a table: each row edits the valid base case, and the reader must refuse it with
// the expected message at the expected line (the first error's line; 0 = the command line).
#include <gtest/gtest.h>

#include <filesystem>

#include "case_test_support.hpp"

namespace seiche::case_test {
namespace {

struct BadCase {
  const char* name;
  std::vector<std::pair<std::string, std::string>> edits;
  std::vector<std::pair<std::string, std::string>> overrides;
  const char* fragment;  ///< must appear in the first error's message
  int line;              ///< the first error's line
};

const std::string particles_line = "  <particles name=\"water\" spacing=\"dx\">\n";
const std::string box_line = "    <box lower=\"0, 0\" upper=\"L, L\"/>\n";
const std::string group_line = "    <group name=\"move\">\n";

const std::vector<BadCase>& bad_cases() {
  static const std::vector<BadCase> table = {
      // tinyxml2 reports where the runaway value ends: at the next quote, on line 8.
      {"MalformedXmlUnclosedQuote", {{"upper=\"L, L\"/>", "upper=\"L, L/>"}}, {}, "malformed XML: a malformed attribute", 8},
      // ...and an element left open at its start tag.
      {"MalformedXmlMismatchedEndTag", {{"  </fields>", "  </field>"}}, {},
       "malformed XML: an element that is not closed, or closed by another name's end tag (XMLElement name=fields)", 7},
      {"RootIsNotCase", {{"<case dimension", "<kase dimension"}, {"</case>", "</kase>"}}, {},
       "the root element must be <case>", 1},
      {"UnknownElementSuggestsName", {{"<output fields", "<outptu fields"}}, {},
       "unknown element <outptu> in <case>; did you mean <output>?", 23},
      {"UnknownElementListsAllowed", {{"<output fields", "<outptu fields"}}, {},
       "allowed: <parameters>, <raster>, <series>, <domain>", 23},
      {"UnknownAttributeSuggestsName", {{"spacing=\"dx\"", "spcing=\"dx\""}}, {},
       "unknown attribute 'spcing' of <particles>; did you mean 'spacing'?", 11},
      {"MissingRequiredAttribute", {{" upper=\"L, L\"/>\n  <fields>", "/>\n  <fields>"}}, {},
       "<domain> needs attribute 'upper'", 6},
      {"MissingRequiredElement", {{"    <time_step>0.1</time_step>\n", ""}}, {},
       "<integrator> needs a <time_step>", 20},
      {"MissingParticleSet", {{particles_line + box_line + "    <initial field=\"b\">1</initial>\n  </particles>\n", ""}},
       {}, "<case> needs at least one <particles>", 1},
      {"DuplicateElement",
       {{"  <domain lower=\"0, 0\" upper=\"L, L\"/>\n",
         "  <domain lower=\"0, 0\" upper=\"L, L\"/>\n  <domain lower=\"0, 0\" upper=\"L, L\"/>\n"}},
       {}, "duplicate <domain> in <case> (the first is on line 6)", 7},
      {"MalformedNumber", {{"spacing=\"dx\"", "spacing=\"1.2.3\""}}, {}, "malformed", 11},
      {"UnknownNameInAttributeSuggestsParameter", {{"spacing=\"dx\"", "spacing=\"dxx\""}}, {},
       "attribute 'spacing' of <particles>: unknown name 'dxx'; did you mean 'dx'?", 11},
      {"ParameterSyntaxError", {{">100</parameter>", ">100 +* 2</parameter>"}}, {},
       "parameter 'L': malformed expression", 4},
      {"ParameterAssignmentRefused", {{">100</parameter>", ">dx = 3</parameter>"}}, {},
       "malformed expression", 4},
      {"ParameterForwardReference", {{">10</parameter>", ">L/10</parameter>"}}, {},
       "parameter 'dx' uses 'L', which is defined later (line 4)", 3},
      {"ParameterCircularReference", {{">10</parameter>", ">L/10</parameter>"}, {">100</parameter>", ">10*dx</parameter>"}},
       {}, "circular parameter references: 'dx' uses 'L', which uses 'dx'", 3},
      {"ParameterUsesItself", {{">10</parameter>", ">dx + 1</parameter>"}}, {},
       "parameter 'dx' uses itself", 3},
      {"ParameterDivisionByZero", {{">10</parameter>", ">1/(2-2)</parameter>"}}, {},
       "parameter 'dx': the value is not finite (inf;", 3},
      {"ParameterOutsideDomainOfFunction", {{">10</parameter>", ">sqrt(-1)</parameter>"}}, {},
       "parameter 'dx': the value is not finite (nan;", 3},
      {"DuplicateParameter",
       {{"<parameter name=\"L\">100</parameter>\n",
         "<parameter name=\"L\">100</parameter>\n    <parameter name=\"dx\">5</parameter>\n"}},
       {}, "duplicate parameter 'dx' (the first is on line 3)", 5},
      {"ParameterNamedAfterBuiltIn", {{"name=\"L\">100", "name=\"t\">100"}, {"\"L, L\"/>\n  <fields>", "\"100, 100\"/>\n  <fields>"}},
       {}, "'t' is a built-in name", 4},
      {"ChoiceOutsideAllowedSet", {{"spacing=\"dx\"", "spacing=\"dx\" lattice=\"hex\""}}, {},
       "attribute 'lattice' of <particles> is 'hex' (allowed values: 'square' or 'hexagonal')", 11},
      {"UnknownKernelSuggestsName", {{"  <fields>\n", "  <sph kernel=\"wendland_c3\"/>\n  <fields>\n"}}, {},
       "did you mean 'wendland_c2'?", 7},
      {"DimensionOutsideAllowedSet", {{"dimension=\"2\"", "dimension=\"4\""}}, {},
       "(allowed values: '1', '2' or '3')", 1},
      {"VectorWithTooFewComponents", {{"upper=\"L, L\"/>\n  <fields>", "upper=\"L\"/>\n  <fields>"}}, {},
       "attribute 'upper' of <domain> has 1 component; a 2D case needs 2", 6},
      {"UnknownFieldInInitial", {{"<initial field=\"b\">", "<initial field=\"bb\">"}}, {},
       "unknown field 'bb' in attribute 'field' of <initial>; did you mean 'b'?", 13},
      {"UnknownFieldInRate", {{"<rate field=\"x\">", "<rate field=\"vv\">"}}, {},
       "unknown field 'vv' in attribute 'field' of <rate>; did you mean 'v'?", 17},
      {"UnknownFieldInOutput", {{"fields=\"b, v\"", "fields=\"b, w\""}}, {},
       "unknown field 'w' in attribute 'fields' of <output>", 23},
      {"InitialValueForReadOnlyId", {{"<initial field=\"b\">", "<initial field=\"id\">"}}, {},
       "'id' is read-only", 13},
      {"DuplicateField", {{"    <field name=\"b\"/>\n", "    <field name=\"b\"/>\n    <field name=\"b\"/>\n"}}, {},
       "duplicate field 'b' (the first is on line 8)", 9},
      {"FieldNamedLikeParameter", {{"<field name=\"b\"/>", "<field name=\"dx\"/>"}}, {},
       "field 'dx' has the name of a parameter", 8},
      {"FieldNamedAfterBuiltIn", {{"<field name=\"b\"/>", "<field name=\"x\"/>"}}, {},
       "bad field name: 'x' is a built-in name", 8},
      {"FieldNamedLikeSubscript", {{"<field name=\"b\"/>", "<field name=\"b_i\"/>"}}, {},
       "ends like a neighbour subscript", 8},
      {"EmptyParticleSet", {{box_line, "    <ellipse centre=\"50, 50\" semi_axes=\"1, 1\"/>\n"}}, {},
       "particle set 'water' is empty", 11},
      {"TooManyParticlesForMemory", {{"spacing=\"dx\"", "spacing=\"1e-7\""}}, {},
       "GB of memory is available", 11},
      {"RateInInitialise",
       {{"  <equations>\n", "  <initialise>\n    <group name=\"start\">\n      <rate field=\"b\">1</rate>\n    </group>\n  </initialise>\n  <equations>\n"}},
       {}, "<rate> in <initialise>", 17},
      {"UntilNeedsIterationCap", {{"      <rate field=\"x\">v</rate>\n", "      <rate field=\"x\">v</rate>\n      <until>1</until>\n"}},
       {}, "an iterated group needs max_iterations of 2 or more", 16},
      {"IterationCapNeedsUntil", {{group_line, "    <group name=\"move\" max_iterations=\"5\">\n"}}, {},
       "has max_iterations=\"5\" but no <until>", 16},
      {"GroupOverUnknownParticleSet", {{group_line, "    <group name=\"move\" particles=\"sand\">\n"}}, {},
       "unknown particle set 'sand' in attribute 'particles' of <group>", 16},
      {"JitterOutOfRange", {{"spacing=\"dx\"", "spacing=\"dx\" jitter=\"0.7\""}}, {},
       "attribute 'jitter' of <particles> is 0.7; it must be >= 0 and < 0.5", 11},
      {"ClearanceNeedsPolygon", {{"spacing=\"dx\"", "spacing=\"dx\" clearance=\"0.25*dx\""}}, {},
       "attribute 'clearance' of <particles> applies to a <polygon> shape only (set 'water' fills a <box>)", 11},
      {"NegativeClearance", {{"spacing=\"dx\"", "spacing=\"dx\" clearance=\"-1\""}}, {},
       "attribute 'clearance' of <particles> is -1; it must be >= 0", 11},
      {"NegativeSpacing", {{"spacing=\"dx\"", "spacing=\"-dx\""}}, {},
       "attribute 'spacing' of <particles> is -10; it must be > 0", 11},
      {"FramesNotWhole", {{"<output fields", "<output frames=\"2.5\" fields"}}, {},
       "attribute 'frames' of <output> must be a whole number", 23},
      {"UnknownOverrideSuggestsParameter", {}, {{"dxx", "5"}},
       "unknown parameter 'dxx' in --set dxx=5; did you mean 'dx'?", 0},
      {"EmptyExpression", {{"<time_step>0.1</time_step>", "<time_step>  </time_step>"}}, {},
       "<time_step> needs an expression", 21},
      {"TextWhereNoneBelongs", {{"upper=\"L, L\"/>\n  <fields>", "upper=\"L, L\">oops</domain>\n  <fields>"}}, {},
       "<domain> takes no text", 6},
      {"TwoShapes", {{box_line, box_line + "    <ellipse centre=\"50, 50\" semi_axes=\"10, 10\"/>\n"}}, {},
       "<particles> has more than one shape (<box> on line 12)", 13},
      {"NoShape", {{box_line, ""}}, {}, "<particles> needs one shape: <box>, <ellipse>, <polygon> or <region>", 11},
      {"ShapeOutsideDomain", {{box_line, "    <box lower=\"0, 0\" upper=\"2*L, L\"/>\n"}}, {},
       "reaches outside the <domain> along x", 12},
      {"BoxUpperBelowLower", {{box_line, "    <box lower=\"50, 0\" upper=\"10, L\"/>\n"}}, {},
       "<box> upper must exceed lower on every axis (axis x)", 12},
      {"PeriodicAxisBeyondDimension", {{"  <equations>\n", "  <boundaries>\n    <periodic axis=\"z\"/>\n  </boundaries>\n  <equations>\n"}},
       {}, "axis 'z' of <periodic> does not exist in a 2D case", 16},
      {"TwoBoundariesOnOneAxis",
       {{"  <equations>\n", "  <boundaries>\n    <periodic axis=\"x\"/>\n    <mirror axis=\"x\"/>\n  </boundaries>\n  <equations>\n"}},
       {}, "axis 'x' already has a boundary: <periodic> on line 16", 17},
      {"DiagnosticWithBuiltInName", {{"</case>", "  <diagnostic name=\"dt\">1</diagnostic>\n</case>"}}, {},
       "'dt' is a built-in column of diagnostics.csv", 24},
      {"DuplicateProbeName",
       {{"</case>", "  <probe name=\"p\" fields=\"b\" points=\"1, 1\"/>\n  <transect name=\"p\" fields=\"b\" from=\"0, 0\" to=\"1, 1\" points=\"3\"/>\n</case>"}},
       {}, "duplicate probe name 'p' (<probe> on line 24", 25},
      {"DuplicateTrackName",
       {{"</case>", "  <track name=\"t\" points=\"1, 1\"/>\n  <track name=\"t\" points=\"5, 5\"/>\n</case>"}},
       {}, "duplicate track name 't' (the first is on line 24; both would write track_t.pvd)", 25},
      {"TrackWithUnknownField", {{"</case>", "  <track name=\"t\" points=\"1, 1\" fields=\"bb\"/>\n</case>"}}, {},
       "did you mean 'b'?", 24},
      {"TrackEveryZeroSteps", {{"</case>", "  <track name=\"t\" points=\"1, 1\" every=\"0\"/>\n</case>"}}, {},
       "'every'", 24},
      {"PolygonWithTwoVertices", {{box_line, "    <polygon vertices=\"0, 0; 10, 0\"/>\n"}}, {},
       "<polygon> needs at least 3 vertices, it has 2", 12},
      // Polygons with holes (core/polygon_rings.hpp): each bad ring at its own element's line.
      {"PolygonCrossingItself", {{box_line, "    <polygon vertices=\"0, 0; L, L; L, 0; 0, L/2\"/>\n"}}, {},
       "the polygon's outer ring crosses itself: edges 1-2 and 3-4 meet at (33.33333333, 33.33333333) (a ring must be simple)", 12},
      {"PolygonFoldingBackOnItself", {{box_line, "    <polygon vertices=\"0, 0; L, 0; L, L; L, L/2\"/>\n"}}, {},
       "the polygon's outer ring crosses itself: edges 2-3 and 4-1 meet at (100, 50)", 12},
      {"PolygonWithRepeatedVertex", {{box_line, "    <polygon vertices=\"0, 0; L, 0; L, 0; L, L\"/>\n"}}, {},
       "the polygon's outer ring has the same point (100, 0) as vertices 2 and 3", 12},
      {"PolygonWithoutArea", {{box_line, "    <polygon vertices=\"0, 0; L/2, L/2; L, L\"/>\n"}}, {},
       "<polygon> encloses no area", 12},
      {"HoleWithTwoVertices",
       {{box_line, "    <polygon vertices=\"0, 0; L, 0; L, L; 0, L\">\n      <hole vertices=\"10, 10; 20, 20\"/>\n    </polygon>\n"}},
       {}, "<hole> needs at least 3 vertices, it has 2", 13},
      {"HoleWithoutArea",
       {{box_line, "    <polygon vertices=\"0, 0; L, 0; L, L; 0, L\">\n      <hole vertices=\"10, 10; 20, 20; 30, 30\"/>\n    </polygon>\n"}},
       {}, "<hole> encloses no area", 13},
      {"HoleCrossingItself",
       {{box_line, "    <polygon vertices=\"0, 0; L, 0; L, L; 0, L\">\n      <hole vertices=\"10, 10; 30, 30; 30, 10; 10, 20\"/>\n    </polygon>\n"}},
       {}, "hole 1 of the polygon crosses itself: edges 1-2 and 3-4 meet at (16.66666667, 16.66666667)", 13},
      {"HoleOutsideTheShoreline",
       {{box_line, "    <polygon vertices=\"0, 0; L/2, 0; L/2, L; 0, L\">\n      <hole vertices=\"60, 10; 70, 10; 70, 20\"/>\n    </polygon>\n"}},
       {}, "hole 1 of the polygon lies outside the outer ring (its vertex 1 (60, 10) is not inside it", 13},
      {"HoleCrossingTheShoreline",
       {{box_line, "    <polygon vertices=\"0, 0; L, 0; L, L; 0, L\">\n      <hole vertices=\"90, 40; 110, 40; 110, 60; 90, 60\"/>\n    </polygon>\n"}},
       {}, "hole 1 of the polygon crosses the outer ring: its edge 1-2 and the outer ring's edge 2-3 meet at (100, 40)", 13},
      {"HolesOverlapping",
       {{box_line, "    <polygon vertices=\"0, 0; L, 0; L, L; 0, L\">\n      <hole vertices=\"10, 10; 40, 10; 40, 40; 10, 40\"/>\n"
                   "      <hole vertices=\"30, 30; 60, 30; 60, 60; 30, 60\"/>\n    </polygon>\n"}},
       {}, "holes 1 and 2 of the polygon overlap: edge 3-4 of the one and edge 4-1 of the other meet at (30, 40)", 14},
      {"HoleInsideAHole",
       {{box_line, "    <polygon vertices=\"0, 0; L, 0; L, L; 0, L\">\n      <hole vertices=\"10, 10; 60, 10; 60, 60; 10, 60\"/>\n"
                   "      <hole vertices=\"20, 20; 30, 20; 30, 30\"/>\n    </polygon>\n"}},
       {}, "holes 1 and 2 of the polygon overlap: one lies inside the other", 14},
      {"PolygonWallIn3D",
       {{"dimension=\"2\"", "dimension=\"3\""},
        {"\"0, 0\" upper=\"L, L\"/>\n  <fields>", "\"0, 0, 0\" upper=\"L, L, L\"/>\n  <fields>"},
        {box_line, "    <box lower=\"0, 0, 0\" upper=\"L, L, L\"/>\n"},
        {"  <equations>\n", "  <boundaries>\n    <wall>\n      <polygon vertices=\"0, 0; 1, 0; 1, 1\"/>\n"
                             "    </wall>\n  </boundaries>\n  <equations>\n"}},
       {}, "<polygon> needs a 2D case (this one is 3D)", 17},
      {"PolygonWallCrossingItself",
       {{"  <equations>\n", "  <boundaries>\n    <wall>\n      <polygon vertices=\"0, 0; L, L; L, 0; 0, L/2\"/>\n"
                             "    </wall>\n  </boundaries>\n  <equations>\n"}},
       {}, "the polygon's outer ring crosses itself: edges 1-2 and 3-4 meet at (33.33333333, 33.33333333) (a ring must be simple)", 17},
      {"RegionWall",
       {{"  <equations>\n", "  <boundaries>\n    <wall>\n      <region>x.x &lt; 5</region>\n"
                             "    </wall>\n  </boundaries>\n  <equations>\n"}},
       {}, "unknown element <region> in <wall>", 17},
      {"PointWithWrongComponentCount", {{box_line, "    <polygon vertices=\"0, 0; 10; 10, 10\"/>\n"}}, {},
       "point 2 of attribute 'vertices' of <polygon> has 1 component", 12},
      {"HexagonalLatticeIn1D",
       {{"dimension=\"2\"", "dimension=\"1\""}, {"\"0, 0\" upper=\"L, L\"/>\n  <fields>", "\"0\" upper=\"L\"/>\n  <fields>"},
        {"spacing=\"dx\"", "spacing=\"dx\" lattice=\"hexagonal\""}, {box_line, "    <box lower=\"0\" upper=\"L\"/>\n"}},
       {}, "a hexagonal lattice needs a 2D case", 11},
      {"EllipseWallIn3D",
       {{"dimension=\"2\"", "dimension=\"3\""},
        {"\"0, 0\" upper=\"L, L\"/>\n  <fields>", "\"0, 0, 0\" upper=\"L, L, L\"/>\n  <fields>"},
        {box_line, "    <box lower=\"0, 0, 0\" upper=\"L, L, L\"/>\n"},
        {"  <equations>\n", "  <boundaries>\n    <wall>\n      <ellipse centre=\"50, 50, 50\" semi_axes=\"40, 40, 40\"/>\n"
                             "    </wall>\n  </boundaries>\n  <equations>\n"}},
       {}, "an <ellipse> wall needs a 2D case (this one is 3D)", 16},
      {"TwoRatesForOneFieldInAGroup", {{"      <rate field=\"x\">v</rate>\n", "      <rate field=\"x\">v</rate>\n      <rate field=\"x\">2*v</rate>\n"}},
       {}, "a second <rate> for 'x' in group 'move' (the first is on line 17)", 18},
      {"EquationAfterTheRateOfItsField",
       {{"      <rate field=\"x\">v</rate>\n", "      <rate field=\"x\">v</rate>\n      <equation field=\"x\">x</equation>\n"}},
       {}, "an <equation> for 'x' after its <rate> (line 17) in group 'move'", 18},
      {"SecondRootElement", {{"</case>\n", "</case>\n<case dimension=\"2\"/>\n"}}, {},
       "a second root element <case> after </case>", 25},
      {"OverrideWithBadExpression", {}, {{"dx", "1/0"}}, "parameter 'dx': the value is not finite (inf; a division by zero", 1},
  };
  return table;
}

class BadCaseTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadCaseTest, IsRefusedWithMessageAndLine) {
  const BadCase& bad = GetParam();
  const std::string text = edited(base_case(), bad.edits);
  ASSERT_EQ(text.find("EDIT NOT FOUND"), std::string::npos) << text;
  CaseOverrides overrides{bad.overrides};
  const ReadResult result = read_text(text, overrides);
  EXPECT_FALSE(result.model.has_value());
  ASSERT_TRUE(result.diagnostics.has_errors());
  const Diagnostic& first = result.diagnostics.all().front();
  EXPECT_NE(first.message.find(bad.fragment), std::string::npos)
      << "expected: " << bad.fragment << "\ngot:\n" << result.diagnostics.format_all();
  EXPECT_EQ(first.where.line, bad.line) << result.diagnostics.format_all();
  // Every message has the product's form: FILE:LINE: error: (or FILE: error: without a line).
  const std::string formatted = format(first);
  const std::string prefix = first.where.file + (first.where.line > 0 ? ":" + std::to_string(first.where.line) : "") + ": error: ";
  EXPECT_EQ(formatted.rfind(prefix, 0), 0u) << formatted;
}

INSTANTIATE_TEST_SUITE_P(CaseReader, BadCaseTest, ::testing::ValuesIn(bad_cases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(CaseReaderBaseCase, IsValid) {
  // The table's rows are edits of this case: it must read cleanly, or every row proves nothing.
  const ReadResult result = read_text(base_case());
  EXPECT_TRUE(result.model.has_value()) << result.diagnostics.format_all();
  EXPECT_FALSE(result.diagnostics.has_errors());
}

/// The one error of reading the case file at `path`.
std::string read_error(const std::string& path) {
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read_case(path, {}, diagnostics).has_value());
  EXPECT_EQ(diagnostics.error_count(), 1) << diagnostics.format_all();
  return diagnostics.format_all();
}

TEST(CaseReaderFile, AMissingFileOrAFolderGivesTheSystemsReason) {
  const std::filesystem::path folder = std::filesystem::path(SEICHE_BINARY_DIR) / "test_scratch" / "case_file_reasons";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder / "a_folder.xml");
  const std::string missing = (folder / "missing.xml").string();
  EXPECT_EQ(read_error(missing), missing + ": error: cannot read the case file: No such file or directory\n");
  const std::string directory = (folder / "a_folder.xml").string();
  EXPECT_EQ(read_error(directory), directory + ": error: cannot read the case file: Is a directory\n");
}

TEST(CaseReaderErrors, AreAllCollectedBeforeStopping) {
  // Three independent mistakes in one case: all three are reported.
  const std::string text = edited(base_case(), {{"spacing=\"dx\"", "spacing=\"dxx\""},
                                                {"<initial field=\"b\">", "<initial field=\"bb\">"},
                                                {"<output fields", "<outptu fields"}});
  const ReadResult result = read_text(text);
  EXPECT_FALSE(result.model.has_value());
  EXPECT_EQ(result.diagnostics.error_count(), 3) << result.diagnostics.format_all();
}

}  // namespace
}  // namespace seiche::case_test
