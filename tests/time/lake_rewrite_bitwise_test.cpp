// The lake model written with workaround fields (bench/native/shallow_water_2d_components.xml:
// home_x and home_y, since x_j - home_j is a wall image's offset and x_i == home_j tells the own
// image; R_old, the previous iterate in the depth group's convergence test) and the same model
// rewritten with image_offset_j, own_image_ij and previous(R) must give bitwise the same run of
// a shipped lake case: the same diagnostics.csv bytes and the same final state of every particle.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <regex>
#include <string>

#include "case_runner.hpp"

namespace seiche::test {
namespace {

/// Replaces every match of `pattern`; expects at least `at_least` of them.
std::string replace_all(const std::string& text, const std::string& pattern, const std::string& by,
                        int at_least) {
  const std::regex expression(pattern);
  const auto begin = std::sregex_iterator(text.begin(), text.end(), expression);
  const int count = static_cast<int>(std::distance(begin, std::sregex_iterator()));
  EXPECT_GE(count, at_least) << "pattern " << pattern;
  return std::regex_replace(text, expression, by);
}

/// The model without home_x, home_y and R_old, in the terms of the language.
std::string rewritten(std::string text) {
  text = replace_all(text, R"re( *<field name="(home_x|home_y|R_old)"[^>]*/>\n)re", "", 3);
  text = replace_all(text, R"re( *<initial field="home_[xy]">x\.[xy]</initial>\n)re", "", 2);
  text = replace_all(text, R"re( *<equation field="home_[xy]">x\.[xy]</equation>\n)re", "", 2);
  text = replace_all(text, R"re( *<equation field="R_old">R</equation>\n)re", "", 1);
  text = replace_all(text, R"re(R - R_old\))re", "R - previous(R))", 1);
  text = replace_all(text, R"re(\(x_j\.([xy]) - home_[xy]_j\))re", "image_offset_j.$1", 4);
  text = replace_all(text, R"re(\(x_i\.x - home_x_j\)\^2 \+ \(x_i\.y - home_y_j\)\^2 == 0)re", "own_image_ij", 2);
  EXPECT_EQ(text.find("home_x"), std::string::npos) << text;
  EXPECT_EQ(text.find("home_y"), std::string::npos) << text;
  EXPECT_EQ(text.find("R_old"), std::string::npos);
  return text;
}

struct Finished {
  std::string diagnostics;
  std::unique_ptr<time::Simulation> simulation;
};

Finished run(const std::string& name, const std::string& text, const std::string& t_end) {
  const std::string folder = "lake_rewrite_" + name;
  Finished finished;
  finished.simulation = make_simulation_from_text(folder, text, {{"t_end", t_end}, {"frames", "2"}});
  if (!finished.simulation) return finished;
  const time::RunResult result = finished.simulation->run();
  EXPECT_EQ(result.status, time::RunStatus::Finished) << result.message;
  finished.diagnostics = read_text_file(scratch_output_folder(folder) + "/diagnostics.csv");
  return finished;
}

/// Every field the two runs share, particle by particle in store order (the same ids), bitwise.
void expect_same_state(const time::Simulation& a, const time::Simulation& b) {
  const ParticleStore& sa = a.store();
  const ParticleStore& sb = b.store();
  ASSERT_EQ(sa.real_count(), sb.real_count());
  EXPECT_EQ(std::memcmp(sa.ids(), sb.ids(), sa.real_count() * sizeof(std::uint64_t)), 0);
  int compared = 0;
  for (const FieldDecl& field : b.model().fields) {
    const FieldId fa = a.field(field.name), fb = b.field(field.name);
    ASSERT_GE(fa, 0);
    for (int c = 0; c < sb.component_count(fb); ++c) {
      EXPECT_EQ(std::memcmp(sa.component(fa, c), sb.component(fb, c), sa.real_count() * sizeof(double)), 0)
          << "field " << field.name << " component " << c;
      ++compared;
    }
  }
  EXPECT_EQ(std::memcmp(sa.component(sa.position(), 0), sb.component(sb.position(), 0),
                        sa.real_count() * sizeof(double)),
            0);
  EXPECT_GE(compared, 10);
}

/// The shipped case `case_name` on the model text `model`, written to a scratch file.
std::string case_on_model(const std::string& case_name, const std::string& model, const std::string& label) {
  const std::string model_file = scratch_folder("lake_rewrite_models") + "_" + label + ".xml";
  std::ofstream(model_file) << model;
  std::string text = read_text_file(source_path("xml_cases/" + case_name + ".xml"));
  const std::string reference = "model=\"shallow_water_2d\"";
  const std::size_t at = text.find(reference);
  EXPECT_NE(at, std::string::npos) << case_name;
  if (at != std::string::npos) text.replace(at, reference.size(), "model=\"" + model_file + "\"");
  return text;
}

void expect_bitwise_same_run(const std::string& case_name, const std::string& t_end) {
  const std::string original = read_text_file(source_path("bench/native/shallow_water_2d_components.xml"));
  const Finished before = run(case_name + "_original", case_on_model(case_name, original, case_name + "_original"), t_end);
  const Finished after = run(case_name + "_rewritten",
                             case_on_model(case_name, rewritten(original), case_name + "_rewritten"), t_end);
  ASSERT_TRUE(before.simulation && after.simulation);
  EXPECT_GT(after.simulation->step(), 100u);
  EXPECT_EQ(before.simulation->step(), after.simulation->step());
  ASSERT_FALSE(before.diagnostics.empty());
  EXPECT_EQ(before.diagnostics, after.diagnostics);
  expect_same_state(*before.simulation, *after.simulation);
}

TEST(LakeRewriteBitwise, SquareFlatWithImageTermsAndPreviousRunsBitwiseAlike) {
  expect_bitwise_same_run("lake_square_flat", "3600");
}

TEST(LakeRewriteBitwise, EllipseWithImageTermsAndPreviousRunsBitwiseAlike) {
  expect_bitwise_same_run("lake_ellipse", "3600");
}

}  // namespace
}  // namespace seiche::test
