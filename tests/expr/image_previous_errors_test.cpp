// The errors of the wall-image terms (image_j, image_offset_j, own_image_ij) and of previous(f):
// each wrong use reports its message at its column, and the names are reserved for fields.
// Also: previous(f) compiles to a copy before the group's first stage.
#include <gtest/gtest.h>

#include "model_helpers.hpp"
#include "seiche/case/case_reader.hpp"

namespace seiche::test {
namespace {

struct BadUse {
  const char* expression;
  bool iterated;  ///< the equation's group has an <until>
  const char* message;
  int column;
};

const BadUse kBadUses[] = {
    {"image_j", false,
     "'image_j' tells what the neighbour j of a pair is as a wall image, which is only meaningful "
     "inside a pair term sum(...)", 1},
    {"b + image_offset_j.x", false,
     "'image_offset_j' tells what the neighbour j of a pair is as a wall image, which is only "
     "meaningful inside a pair term sum(...)", 5},
    {"max_all(own_image_ij)", false,
     "'own_image_ij' tells what the neighbour j of a pair is as a wall image, which is only "
     "meaningful inside a pair term sum(...)", 9},
    {"grad(image_j).x", false,
     "'image_j' tells what the neighbour j of a pair is as a wall image, which is only meaningful "
     "inside a pair term sum(...)", 6},
    {"sum(image_offset_j * W(R_i))", false,
     "the equation for 'q' is a vector, but 'q' is a scalar field", 1},
    {"sum(own_imag_ij * W(R_i))", false, "unknown name 'own_imag_ij'; did you mean 'own_image_ij'?", 5},
    {"previous(b)", false,
     "'previous' is the value a field had when the current iteration of its group began: it is "
     "only available in the equations and the <until> of an iterated group", 1},
    {"b - previous(2*b)", true, "'previous' takes the name of a field", 5},
    {"previous(bb)", true, "'bb' is not a field; 'previous' takes the name of a field; did you mean 'b'?", 10},
    {"previous(g)", true, "'g' is a parameter, not a field; 'previous' takes the name of a field", 10},
    {"sum(previous(b) * W(R_i))", true,
     "'previous' cannot be used inside a pair term; compute it into a field first", 5},
    {"previous(b, b)", true, "'previous' takes 1 argument, got 2", 1},
    {"previous(v)", true, "the equation for 'q' is a vector, but 'q' is a scalar field", 1},
};

Model model_with(const std::string& expression, bool iterated) {
  Model model = make_model({"b", "q", "V", "R"}, {"v"});
  EquationGroup& group = add_single_equation_group(model, expression);
  if (iterated) {
    group.until = SourceText{"max_all(abs(q)) < 1", {"test.xml", 12, 1}};
    group.max_iterations = 5;
  }
  return model;
}

TEST(ImagePreviousErrors, EachReportsItsMessageAtItsColumn) {
  for (const BadUse& bad : kBadUses)
    expect_the_single_error(model_with(bad.expression, bad.iterated), bad.expression, bad.message, bad.column);
}

TEST(ImagePreviousErrors, PreviousOutsideAReductionOfTheUntilAndInTheTimeStepAreErrors) {
  Model model = model_with("b", true);
  model.groups[0].until = SourceText{"previous(q) < 1", {"test.xml", 12, 1}};
  model.integrator.time_step = SourceText{"min_all(previous(q))", {"test.xml", 20, 1}};
  DiagnosticSink diagnostics;
  EXPECT_FALSE(expr::compile_model(model, diagnostics));
  ASSERT_EQ(diagnostics.error_count(), 2) << diagnostics.format_all();
  EXPECT_EQ(diagnostics.all()[0].message,
            "'previous(...)' is a per-particle value; here it can only appear inside a global "
            "reduction such as max_all(abs(R - previous(R)))");
  EXPECT_EQ(diagnostics.all()[0].where.column, 1);
  EXPECT_EQ(diagnostics.all()[1].where.line, 20);
  EXPECT_EQ(diagnostics.all()[1].where.column, 9);
  EXPECT_NE(diagnostics.all()[1].message.find("only available in the equations and the <until> of an iterated group"),
            std::string::npos);
}

TEST(ImagePreviousErrors, PreviousIsCopiedBeforeTheGroupsFirstStage) {
  Model model = model_with("0.5*(q + 2/q)", true);
  model.groups[0].until = SourceText{"max_all(abs(q - previous(q))) < 1e-12", {"test.xml", 12, 1}};
  DiagnosticSink diagnostics;
  const auto plan = expr::compile_model(model, diagnostics);
  ASSERT_TRUE(plan) << diagnostics.format_all();
  const plan::Program& body = plan->groups[0].body;
  ASSERT_EQ(body.stages.size(), 1u);  // the copy and the update read q at i: one pointwise stage
  const plan::Stage& stage = body.stages[0];
  ASSERT_EQ(stage.stores.size(), 2u);
  const int q = plan->find_field("q");
  const int copy = stage.stores[0].field == q ? stage.stores[1].field : stage.stores[0].field;
  EXPECT_EQ(plan->fields[copy].role, plan::PlanField::Role::Temporary);
  // The copy stores the value loaded from q (not the update), and the until reads the copy.
  bool copy_of_loaded_q = false;
  for (const plan::Store& store : stage.stores) {
    if (store.field != copy) continue;
    for (const plan::Instruction& in : stage.code)
      if (in.dst == store.reg) copy_of_loaded_q = in.op == plan::OpCode::LoadField && in.field == q;
  }
  EXPECT_TRUE(copy_of_loaded_q);
  bool until_reads_copy = false;
  for (const plan::Stage& s : plan->groups[0].until.stages)
    for (const plan::Instruction& in : s.code) until_reads_copy = until_reads_copy || (in.op == plan::OpCode::LoadField && in.field == copy);
  EXPECT_TRUE(until_reads_copy);
}

TEST(ImagePreviousErrors, ImageNamesCannotBeFieldsOrParameters) {
  for (const char* name : {"image", "image_offset", "own_image_ij", "previous"}) {
    const std::string text = std::string(R"(<?xml version="1.0"?>
<case dimension="2">
  <parameters> <parameter name="dx">1</parameter> </parameters>
  <domain lower="0, 0" upper="4, 4"/>
  <fields> <field name=")") + name + R"("/> </fields>
  <particles name="p" spacing="dx"> <box lower="0, 0" upper="4, 4"/> </particles>
  <integrator scheme="symplectic_euler" end_time="1"> <time_step>1</time_step> </integrator>
</case>
)";
    DiagnosticSink diagnostics;
    EXPECT_FALSE(read_case_text(text, "test.xml", {}, diagnostics).has_value()) << name;
    EXPECT_NE(diagnostics.format_all().find(std::string("bad field name: '") + name + "'"), std::string::npos)
        << diagnostics.format_all();
  }
  const std::string parameter = R"(<?xml version="1.0"?>
<case dimension="2">
  <parameters> <parameter name="dx">1</parameter> <parameter name="image_j">1</parameter> </parameters>
  <domain lower="0, 0" upper="4, 4"/>
  <particles name="p" spacing="dx"> <box lower="0, 0" upper="4, 4"/> </particles>
  <integrator scheme="symplectic_euler" end_time="1"> <time_step>1</time_step> </integrator>
</case>
)";
  DiagnosticSink diagnostics;
  EXPECT_FALSE(read_case_text(parameter, "test.xml", {}, diagnostics).has_value());
  EXPECT_NE(diagnostics.format_all().find("bad parameter name: 'image_j' is reserved for the wall-image terms"),
            std::string::npos)
      << diagnostics.format_all();
}

}  // namespace
}  // namespace seiche::test
