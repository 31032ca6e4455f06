// Model files (docs/models.md): a model used by several cases, <set> versus a case's own
// <parameter>, inputs, the search order, and errors reported through the include chain.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "seiche/case/case_reader.hpp"
#include "seiche/expr/compiler.hpp"

namespace seiche {
namespace {

namespace fs = std::filesystem;

/// A small 2D model: a parameter with a default, one without, an input, a field, an initial
/// value that uses the input, a group that uses it again (also at j, in a pair term).
const std::string kModel =
    "<model dimension=\"2\" doc=\"a test model\">\n"                              // 1
    "  <parameters>\n"                                                            // 2
    "    <parameter name=\"dx\" doc=\"spacing, m\"/>\n"                          // 3
    "    <parameter name=\"k\" doc=\"a rate\">2</parameter>\n"                   // 4
    "    <parameter name=\"t_end\">1</parameter>\n"                              // 5
    "    <input name=\"level\" doc=\"a level of x\">x.x + 1</input>\n"           // 6
    "  </parameters>\n"                                                           // 7
    "  <fields>\n"                                                                // 8
    "    <field name=\"h\"/>\n"                                                  // 9
    "    <field name=\"R\"/>\n"                                                  // 10
    "    <field name=\"V\"/>\n"                                                  // 11
    "  </fields>\n"                                                               // 12
    "  <initial field=\"h\">level</initial>\n"                                   // 13
    "  <initial field=\"R\">2*dx</initial>\n"                                    // 14
    "  <initial field=\"V\">dx^2</initial>\n"                                    // 15
    "  <equations>\n"                                                             // 16
    "    <group name=\"update\">\n"                                              // 17
    "      <equation field=\"h\">k*level + sum(V_j*(level_j - level_i)*W(R_i))</equation>\n"  // 18
    "    </group>\n"                                                              // 19
    "  </equations>\n"                                                            // 20
    "  <integrator end_time=\"t_end\"><time_step>0.1</time_step></integrator>\n"  // 21
    "  <output fields=\"h\"/>\n"                                                 // 22
    "</model>\n";

/// A case of the model in a box of side L; `parameters` goes inside its <parameters>.
std::string case_text(const std::string& model, const std::string& parameters) {
  return "<case model=\"" + model + "\">\n"                                       // 1
         "  <parameters>\n"                                                       // 2
         "    <parameter name=\"L\">10</parameter>\n"                             // 3
         + parameters +                                                           // 4...
         "  </parameters>\n"
         "  <domain lower=\"0, 0\" upper=\"L, L\"/>\n"
         "  <particles name=\"p\" spacing=\"dx\"> <box lower=\"0, 0\" upper=\"L, L\"/> </particles>\n"
         "</case>\n";
}

class ModelFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(SEICHE_BINARY_DIR) / "test_scratch" / "model_files" /
              ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path path = folder_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }
  std::optional<Model> read(const std::string& path, DiagnosticSink& diagnostics,
                            const CaseOverrides& overrides = {}) const {
    return read_case(path, overrides, diagnostics);
  }
  fs::path folder_;
};

const Parameter& parameter(const Model& model, const std::string& name) {
  const Parameter* found = model.find_parameter(name);
  if (found == nullptr) throw std::runtime_error("no parameter " + name);
  return *found;
}

TEST_F(ModelFiles, OneModelServesTwoCasesWithTheirOwnValues) {
  write("m.xml", kModel);
  const std::string first = write("first.xml", case_text("m", "    <set name=\"dx\">L/5</set>\n"));
  const std::string second = write("second.xml", case_text("m", "    <set name=\"dx\">L/10</set>\n"
                                                                 "    <set name=\"k\">3</set>\n"));
  DiagnosticSink diagnostics;
  const std::optional<Model> a = read(first, diagnostics), b = read(second, diagnostics);
  ASSERT_TRUE(a && b) << diagnostics.format_all();
  for (const Model* model : {&*a, &*b}) {
    EXPECT_EQ(model->model_source.name, "m");
    EXPECT_EQ(fs::path(model->model_source.file).filename(), "m.xml");
    ASSERT_EQ(model->fields.size(), 3u);
    ASSERT_EQ(model->groups.size(), 1u);
    EXPECT_EQ(model->groups[0].equations[0].expression.start.file, model->model_source.file);
    EXPECT_EQ(model->groups[0].equations[0].expression.start.line, 18);
    ASSERT_EQ(model->particle_sets.size(), 1u);
    ASSERT_EQ(model->particle_sets[0].initial_values.size(), 3u);  // the model's, in its order
    EXPECT_EQ(model->particle_sets[0].initial_values[0].field, "h");
    EXPECT_EQ(model->integrator.end_time, 1.0);
  }
  EXPECT_EQ(a->particle_sets[0].spacing, 2.0);
  EXPECT_EQ(b->particle_sets[0].spacing, 1.0);
  EXPECT_EQ(parameter(*a, "k").value, 2.0);
  EXPECT_EQ(parameter(*a, "k").origin, ValueOrigin::ModelDefault);
  EXPECT_EQ(parameter(*b, "k").value, 3.0);
  EXPECT_EQ(parameter(*b, "k").origin, ValueOrigin::CaseSet);
  EXPECT_EQ(parameter(*a, "L").origin, ValueOrigin::Case);
  EXPECT_FALSE(parameter(*a, "L").of_model);
  EXPECT_TRUE(parameter(*a, "dx").of_model);
}

TEST_F(ModelFiles, CommandLineWinsOverTheCaseAndTheDefault) {
  write("m.xml", kModel);
  const std::string path = write("c.xml", case_text("m", "    <set name=\"dx\">L/5</set>\n"
                                                         "    <set name=\"k\">3</set>\n"));
  DiagnosticSink diagnostics;
  const std::optional<Model> model =
      read(path, diagnostics, {{{"k", "7"}, {"dx", "L/2"}, {"level", "x.y"}}});
  ASSERT_TRUE(model) << diagnostics.format_all();
  EXPECT_EQ(parameter(*model, "k").value, 7.0);
  EXPECT_EQ(parameter(*model, "k").origin, ValueOrigin::CommandLine);
  EXPECT_EQ(model->particle_sets[0].spacing, 5.0);
  ASSERT_EQ(model->inputs.size(), 1u);
  EXPECT_EQ(model->inputs[0].expression.text, "x.y");
  EXPECT_EQ(model->inputs[0].origin, ValueOrigin::CommandLine);
  const std::string described = describe_case_values(*model);
  EXPECT_NE(described.find("--set k=7"), std::string::npos) << described;
  EXPECT_NE(described.find("case parameter, " + path + ":3"), std::string::npos) << described;
  EXPECT_NE(described.find("model default"), std::string::npos) << described;  // t_end
}

TEST_F(ModelFiles, AnUndeclaredModelParameterIsAnErrorButANewCaseParameterIsNot) {
  write("m.xml", kModel);
  const std::string typo = write("typo.xml", case_text("m", "    <set name=\"dx\">1</set>\n"
                                                            "    <set name=\"kk\">3</set>\n"));
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(typo, diagnostics));
  const std::string all = diagnostics.format_all();
  EXPECT_NE(all.find(typo + ":5: error: the model has no parameter or input 'kk'; did you mean 'k'?"),
            std::string::npos) << all;

  const std::string own = write("own.xml", case_text("m", "    <set name=\"dx\">1</set>\n"
                                                          "    <parameter name=\"kk\">3</parameter>\n"));
  DiagnosticSink fine;
  const std::optional<Model> model = read(own, fine);
  ASSERT_TRUE(model) << fine.format_all();
  EXPECT_EQ(parameter(*model, "kk").value, 3.0);
}

TEST_F(ModelFiles, ACaseParameterWithAModelParametersNameSaysUseSet) {
  write("m.xml", kModel);
  const std::string path = write("c.xml", case_text("m", "    <set name=\"dx\">1</set>\n"
                                                         "    <parameter name=\"k\">3</parameter>\n"));
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(path, diagnostics));
  const std::string all = diagnostics.format_all();
  EXPECT_NE(all.find(path + ":5: error: 'k' is a parameter of the model"), std::string::npos) << all;
  EXPECT_NE(all.find("<set name=\"k\">"), std::string::npos) << all;
}

TEST_F(ModelFiles, AParameterWithoutDefaultMustBeSet) {
  write("m.xml", kModel);
  const std::string path = write("c.xml", case_text("m", ""));
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(path, diagnostics));
  const std::string all = diagnostics.format_all();
  EXPECT_NE(all.find(path + ":1: error: model parameter 'dx'"), std::string::npos) << all;
  EXPECT_NE(all.find("has no default"), std::string::npos) << all;
}

TEST_F(ModelFiles, AnErrorInsideTheModelNamesItsLineAndTheCaseThatUsesIt) {
  std::string broken = kModel;
  broken.replace(broken.find("k*level"), 7, "kk*level");
  const std::string model_path = write("m.xml", broken);
  const std::string path = write("c.xml", case_text("m", "    <set name=\"dx\">1</set>\n"));
  DiagnosticSink diagnostics;
  const std::optional<Model> model = read(path, diagnostics);
  ASSERT_TRUE(model) << diagnostics.format_all();
  EXPECT_FALSE(expr::compile_model(*model, diagnostics));
  ASSERT_GE(diagnostics.all().size(), 2u);
  const Diagnostic& error = diagnostics.all()[0];
  EXPECT_EQ(error.where.file, model->model_source.file);
  EXPECT_EQ(error.where.line, 18);
  EXPECT_EQ(error.where.column, 27);  // the 'kk' after '      <equation field="h">'
  EXPECT_NE(error.message.find("did you mean 'k'"), std::string::npos) << error.message;
  const Diagnostic& note = diagnostics.all()[1];
  EXPECT_EQ(note.severity, Severity::Note);
  EXPECT_EQ(format(note), model->model_source.file + ": note: used by " + path + ":1");
  EXPECT_TRUE(fs::equivalent(model->model_source.file, model_path));
}

TEST_F(ModelFiles, AStructuralErrorInTheModelAlsoNamesTheCase) {
  std::string broken = kModel;
  broken.replace(broken.find("<output"), 7, "<outptu");
  write("m.xml", broken);
  const std::string path = write("c.xml", case_text("m", "    <set name=\"dx\">1</set>\n"));
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(path, diagnostics));
  const std::string all = diagnostics.format_all();
  EXPECT_NE(all.find("m.xml:22: error: unknown element <outptu> in <model>; did you mean <output>?"),
            std::string::npos) << all;
  EXPECT_NE(all.find("m.xml: note: used by " + path + ":1"), std::string::npos) << all;
}

TEST_F(ModelFiles, AnInputCompilesToTheSameCodeAsItsTextWrittenInPlace) {
  write("m.xml", kModel);
  const std::string with_input = write("c.xml", case_text("m", "    <set name=\"dx\">1</set>\n"
                                                               "    <set name=\"level\">2*x.y - h</set>\n"));
  std::string pasted = kModel;
  pasted.replace(pasted.find("<initial field=\"h\">level"), 24, "<initial field=\"h\">(2*x.y - h)");
  pasted.replace(pasted.find("k*level + sum(V_j*(level_j - level_i)"), 37,
                 "k*(2*x.y - h) + sum(V_j*((2*x_j.y - h_j) - (2*x_i.y - h_i))");
  write("pasted.xml", pasted);
  const std::string by_hand = write("by_hand.xml", case_text("pasted", "    <set name=\"dx\">1</set>\n"));
  DiagnosticSink diagnostics;
  const std::optional<Model> a = read(with_input, diagnostics), b = read(by_hand, diagnostics);
  ASSERT_TRUE(a && b) << diagnostics.format_all();
  const std::optional<plan::Plan> plan_a = expr::compile_model(*a, diagnostics);
  const std::optional<plan::Plan> plan_b = expr::compile_model(*b, diagnostics);
  ASSERT_TRUE(plan_a && plan_b) << diagnostics.format_all();
  EXPECT_EQ(plan_a->describe(), plan_b->describe());
}

TEST_F(ModelFiles, AnErrorInAnInputPointsIntoItsOwnText) {
  write("m.xml", kModel);
  const std::string path = write("c.xml", case_text("m", "    <set name=\"dx\">1</set>\n"
                                                         "    <set name=\"level\">x.x + hh</set>\n"));
  DiagnosticSink diagnostics;
  const std::optional<Model> model = read(path, diagnostics);
  ASSERT_TRUE(model) << diagnostics.format_all();
  EXPECT_FALSE(expr::compile_model(*model, diagnostics));
  const std::string all = diagnostics.format_all();
  EXPECT_NE(all.find(path + ":5: error: unknown name 'hh'; did you mean 'h'?"), std::string::npos) << all;
  EXPECT_EQ(diagnostics.error_count(), 1) << all;  // the uses of 'level' say no more
}

TEST_F(ModelFiles, TheCaseFolderComesFirstThenTheModelPath) {
  std::string other = kModel;
  other.replace(other.find(">2</parameter>"), 14, ">5</parameter>");
  write("path_folder/m.xml", other);
  const std::string path = write("cases/c.xml", case_text("m", "    <set name=\"dx\">1</set>\n"));
  ::setenv("SEICHE_MODEL_PATH", (folder_ / "nowhere").string().append(":").append((folder_ / "path_folder").string()).c_str(), 1);
  DiagnosticSink diagnostics;
  std::optional<Model> model = read(path, diagnostics);
  ASSERT_TRUE(model) << diagnostics.format_all();
  EXPECT_EQ(parameter(*model, "k").value, 5.0);  // found through SEICHE_MODEL_PATH
  write("cases/m.xml", kModel);
  model = read(path, diagnostics);
  ASSERT_TRUE(model) << diagnostics.format_all();
  EXPECT_EQ(parameter(*model, "k").value, 2.0);  // the case's folder first
  ::unsetenv("SEICHE_MODEL_PATH");
}

TEST_F(ModelFiles, AMissingModelListsThePlacesTried) {
  const std::string path = write("c.xml", case_text("no_such_model", ""));
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(path, diagnostics));
  const std::string all = diagnostics.format_all();
  EXPECT_NE(all.find("error: model 'no_such_model' not found (looked for "), std::string::npos) << all;
  EXPECT_NE(all.find("no_such_model.xml"), std::string::npos) << all;  // the case's folder
  EXPECT_NE(all.find("models/no_such_model.xml"), std::string::npos) << all;  // the source tree's
}

TEST_F(ModelFiles, ASecondRootElementInTheModelIsAnError) {
  write("m.xml", kModel + "<model dimension=\"2\"/>\n");
  const std::string path = write("c.xml", case_text("m", "    <set name=\"dx\">1</set>\n"));
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(path, diagnostics));
  const std::string all = diagnostics.format_all();
  EXPECT_NE(all.find("m.xml:24: error: a second root element <model> after </model>; a file holds one <model>"),
            std::string::npos) << all;
}

TEST_F(ModelFiles, AnUnreadableModelGivesTheSystemsReason) {
  if (geteuid() == 0) GTEST_SKIP() << "root reads a file without read permission";
  const std::string model_path = write("m.xml", kModel);
  fs::permissions(model_path, fs::perms::none);
  const std::string path = write("c.xml", case_text("m", "    <set name=\"dx\">1</set>\n"));
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(path, diagnostics));
  const std::string all = diagnostics.format_all();
  EXPECT_NE(all.find(path + ":1:"), std::string::npos) << all;
  EXPECT_NE(all.find("error: cannot read model 'm' ("), std::string::npos) << all;
  EXPECT_NE(all.find("): Permission denied"), std::string::npos) << all;
  fs::permissions(model_path, fs::perms::owner_all);
}

TEST_F(ModelFiles, PhysicsInACaseThatUsesAModelIsAnError) {
  write("m.xml", kModel);
  std::string text = case_text("m", "    <set name=\"dx\">1</set>\n");
  text.replace(text.find("</case>"), 7,
               "  <integrator end_time=\"1\"><time_step>1</time_step></integrator>\n</case>\n");
  const std::string path = write("c.xml", text);
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(path, diagnostics));
  EXPECT_NE(diagnostics.format_all().find("<integrator> belongs in the model"), std::string::npos)
      << diagnostics.format_all();
}

TEST_F(ModelFiles, TheDimensionsMustAgree) {
  write("m.xml", kModel);
  std::string text = case_text("m", "    <set name=\"dx\">1</set>\n");
  text.replace(0, 6, "<case dimension=\"3\" ");
  const std::string path = write("c.xml", text);
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read(path, diagnostics));
  EXPECT_NE(diagnostics.format_all().find("dimension=\"3\" but model 'm'"), std::string::npos)
      << diagnostics.format_all();
}

}  // namespace
}  // namespace seiche
