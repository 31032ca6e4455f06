// Plan tests: fusion of neighbour operators, dead-code elimination, barriers, output-only
// fields, common subexpressions, folding, hoisting.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

#include "model_helpers.hpp"

namespace seiche::test {
namespace {

using plan::OpCode;
using plan::Stage;

plan::Plan compile_or_fail(const Model& model) {
  DiagnosticSink diagnostics;
  auto plan = expr::compile_model(model, diagnostics);
  EXPECT_TRUE(plan.has_value()) << diagnostics.format_all();
  return plan ? *plan : plan::Plan{};
}

Model two_operator_model() {
  Model model = make_model({"V", "R", "b", "p", "rho", "lap"}, {"v"});
  model.groups.push_back(make_group(
      {"rho = sum(V_j * W(R_i))", "lap = laplace(p)", "d(v)/dt = -g * grad(b)", "d(p)/dt = lap + rho"}));
  return model;
}

TEST(Plan, TwoNeighbourOperatorsOverTheSameNeighboursShareOnePairStage) {
  const plan::Plan plan = compile_or_fail(two_operator_model());
  ASSERT_EQ(plan.groups.size(), 1u);
  const plan::Program& body = plan.groups[0].body;
  EXPECT_EQ(count_stages(body, Stage::Kind::Pair), 1) << plan.describe();
  for (const Stage& stage : body.stages)
    if (stage.kind == Stage::Kind::Pair) {
      // rho (1) + laplace (1) + grad (2 components).
      EXPECT_EQ(stage.stores.size(), 4u);
      EXPECT_EQ(stage.radius_field, plan.find_field("R"));
    }
}

TEST(Plan, DistanceIsComputedOncePerPairStage) {
  const plan::Plan plan = compile_or_fail(two_operator_model());
  for (const Stage& stage : plan.groups[0].body.stages)
    if (stage.kind == Stage::Kind::Pair) {
      EXPECT_EQ(count_ops(stage, OpCode::Sqrt), 1) << plan.describe();
      // laplace and grad share F(r, R_i): one gradient factor.
      EXPECT_EQ(count_ops(stage, OpCode::KernelGradientFactor), 1);
      EXPECT_EQ(count_ops(stage, OpCode::KernelValue), 1);
    }
}

TEST(Plan, KernelValueUsedTwiceIsComputedOnce) {
  Model model = make_model({"V", "R", "a", "c", "q"});
  model.groups.push_back(make_group({"a = sum(V_j * W(R_i))", "c = sum(2 * W(R_i) * V_j)", "d(q)/dt = a + c"}));
  const plan::Plan plan = compile_or_fail(model);
  ASSERT_EQ(count_stages(plan.groups[0].body, Stage::Kind::Pair), 1);
  const Stage& pair = plan.groups[0].body.stages[0];
  EXPECT_EQ(count_ops(pair, OpCode::KernelValue), 1) << plan.describe();
  EXPECT_EQ(count_ops(pair, OpCode::Sqrt), 1);
  EXPECT_EQ(count_ops(pair, OpCode::LoadFieldJ), 1 + 2);  // V_j and the two components of x_j
}

TEST(Plan, UnusedFieldIsNotComputedAndIsListedAsSkipped) {
  Model model = make_model({"V", "R", "b", "q"}, {"v"});
  model.output.fields = {"b", "v"};
  model.groups.push_back(make_group({"q = b * 2", "d(v)/dt = -g * grad(b)"}));
  const plan::Plan plan = compile_or_fail(model);
  const int q = plan.find_field("q");
  for (const Stage& stage : plan.groups[0].body.stages)
    for (const plan::Store& store : stage.stores) EXPECT_NE(store.field, q) << plan.describe();
  EXPECT_TRUE(plan.output_only.empty());
  ASSERT_EQ(plan.skipped.size(), 1u);
  EXPECT_NE(plan.skipped[0].find("'q'"), std::string::npos) << plan.skipped[0];
  EXPECT_NE(plan.skipped[0].find("test.xml:10"), std::string::npos) << plan.skipped[0];
}

TEST(Plan, UnusedTemporaryOfASkippedEquationIsDroppedFromTheFieldTable) {
  Model model = make_model({"V", "R", "b", "q"}, {"v"});
  model.output.fields = {"v"};
  model.groups.push_back(make_group({"q = norm(grad(b + 1))", "d(v)/dt = -g * grad(b)"}));
  const plan::Plan plan = compile_or_fail(model);
  for (const plan::PlanField& field : plan.fields)
    EXPECT_EQ(field.name.find("operand"), std::string::npos) << plan.describe();
}

TEST(Plan, OutputOnlyFieldLandsInOutputOnly) {
  Model model = make_model({"V", "R", "b", "speed"}, {"v"});
  model.output.fields = {"b", "speed"};
  model.groups.push_back(make_group({"speed = norm(v)", "d(v)/dt = -g * grad(b)"}));
  const plan::Plan plan = compile_or_fail(model);
  const int speed = plan.find_field("speed");
  ASSERT_EQ(plan.output_only.stages.size(), 1u) << plan.describe();
  EXPECT_EQ(plan.output_only.stages[0].stores.at(0).field, speed);
  for (const Stage& stage : plan.groups[0].body.stages)
    for (const plan::Store& store : stage.stores) EXPECT_NE(store.field, speed);
  EXPECT_TRUE(plan.skipped.empty());
}

TEST(Plan, BarrierAppearsWhereANeighbourReadFollowsAWrite) {
  Model model = make_model({"V", "R", "a", "b", "c", "q"});
  model.groups.push_back(make_group({"a = 2 * b", "c = sum(a_j * W(R_i))", "d(q)/dt = c"}));
  const plan::Plan plan = compile_or_fail(model);
  const plan::Program& body = plan.groups[0].body;
  ASSERT_EQ(body.stages.size(), 3u) << plan.describe();
  EXPECT_EQ(body.stages[0].kind, Stage::Kind::Pointwise);
  EXPECT_EQ(body.stages[1].kind, Stage::Kind::Pair);
  const int a = plan.find_field("a");
  bool reads_a = false;
  for (const auto& [field, component] : body.stages[1].fields_read_at_j) reads_a = reads_a || field == a;
  EXPECT_TRUE(reads_a);
}

TEST(Plan, NoBarrierBetweenSumsWhenTheWriteBetweenThemIsNotReadAtJ) {
  Model model = make_model({"V", "R", "a", "b", "c", "e", "q"});
  // a is written between the sums, but neither sum reads a: both fuse into one pass.
  model.groups.push_back(make_group(
      {"c = sum(b_j * W(R_i))", "a = 2 * b", "e = sum(b_j * V_j * W(R_i))", "d(q)/dt = a + c + e"}));
  const plan::Plan plan = compile_or_fail(model);
  EXPECT_EQ(count_stages(plan.groups[0].body, Stage::Kind::Pair), 1) << plan.describe();
  EXPECT_EQ(plan.groups[0].body.stages.size(), 3u);
}

TEST(Plan, SecondPairStageWhenASumReadsAtJAFieldWrittenBetween) {
  Model model = make_model({"V", "R", "a", "b", "c", "e", "q"});
  // a depends on the first pass, and the second pass reads a at j: a barrier between them.
  model.groups.push_back(make_group({"c = sum(b_j * W(R_i))", "a = 2 * c", "e = sum(a_j * W(R_i))", "d(q)/dt = e"}));
  const plan::Plan plan = compile_or_fail(model);
  const plan::Program& body = plan.groups[0].body;
  ASSERT_EQ(count_stages(body, Stage::Kind::Pair), 2) << plan.describe();
  // Order: pair(c) [and pointwise a], then the pair reading a after a's stage.
  int a_stage = -1, e_stage = -1;
  for (std::size_t k = 0; k < body.stages.size(); ++k)
    for (const auto& store : body.stages[k].stores) {
      if (store.field == plan.find_field("a")) a_stage = static_cast<int>(k);
      if (store.field == plan.find_field("e")) e_stage = static_cast<int>(k);
    }
  EXPECT_LT(a_stage, e_stage);
}

TEST(Plan, PointwiseEquationsReadEarlierResultsWithoutABarrier) {
  Model model = make_model({"a", "b", "c", "q"});
  model.groups.push_back(make_group({"a = b + 1", "c = a * a", "d(q)/dt = c"}));
  const plan::Plan plan = compile_or_fail(model);
  ASSERT_EQ(plan.groups[0].body.stages.size(), 1u) << plan.describe();
  const Stage& stage = plan.groups[0].body.stages[0];
  // c reads a from the register, not from memory: the only load is b.
  EXPECT_EQ(count_ops(stage, OpCode::LoadField), 1);
}

TEST(Plan, ParametersAndConstantsAreFolded) {
  Model model = make_model({"a", "b"});
  model.groups.push_back(make_group({"d(a)/dt = b * (2 * g + sin(_pi / 2))"}));
  const plan::Plan plan = compile_or_fail(model);
  const Stage& stage = plan.groups[0].body.stages.at(0);
  EXPECT_EQ(count_ops(stage, OpCode::Constant), 1);
  for (const auto& in : stage.code)
    if (in.op == OpCode::Constant) {
      EXPECT_DOUBLE_EQ(in.value, 2 * 9.81 + 1.0);
    }
  EXPECT_EQ(count_ops(stage, OpCode::Sin), 0);
}

TEST(Plan, SquareLowersToOneMultiplyAndOtherPowersStayPow) {
  Model model = make_model({"a"});
  model.groups.push_back(make_group({"d(a)/dt = (a + 1)^2 - a^3"}));
  const plan::Plan plan = compile_or_fail(model);
  int multiplies = 0, powers = 0;
  for (const Stage& stage : plan.groups[0].body.stages) {
    multiplies += count_ops(stage, OpCode::Multiply);
    powers += count_ops(stage, OpCode::Power);
  }
  EXPECT_EQ(multiplies, 1) << plan.describe();  // (a + 1) * (a + 1), the sum computed once
  EXPECT_EQ(powers, 1) << plan.describe();      // a^3
}

TEST(Plan, SquareOfAConstantFoldsToItsProduct) {
  Model model = make_model({"a"});
  model.groups.push_back(make_group({"d(a)/dt = 0.1^2"}));
  const plan::Plan plan = compile_or_fail(model);
  const Stage& stage = plan.groups[0].body.stages.at(0);
  ASSERT_EQ(stage.code.size(), 1u) << plan.describe();
  EXPECT_EQ(stage.code[0].value, 0.1 * 0.1);
}

TEST(Plan, MinmodOfConstantsFoldsToTheLimiterValue) {
  Model model = make_model({"a"});
  model.groups.push_back(make_group({"d(a)/dt = minmod(2, 3) + minmod(-2, -0.5) + minmod(1, -1)"}));
  const plan::Plan plan = compile_or_fail(model);
  const Stage& stage = plan.groups[0].body.stages.at(0);
  ASSERT_EQ(stage.code.size(), 1u) << plan.describe();
  EXPECT_EQ(stage.code[0].op, OpCode::Constant);
  EXPECT_EQ(stage.code[0].value, 2.0 - 0.5 + 0.0);
}

TEST(Plan, IOnlySubtermOfAPairTermIsHoistedIntoAPointwiseStage) {
  Model model = make_model({"V", "R", "rho", "a", "q"});
  model.groups.push_back(make_group({"a = sum(V_j * W(R_i) / (rho_i * rho_i))", "d(q)/dt = a"}));
  const plan::Plan plan = compile_or_fail(model);
  const plan::Program& body = plan.groups[0].body;
  ASSERT_EQ(body.stages.size(), 3u) << plan.describe();
  EXPECT_EQ(body.stages[0].kind, Stage::Kind::Pointwise);
  EXPECT_EQ(count_ops(body.stages[0], OpCode::Multiply), 1);  // rho * rho, once per particle
  const Stage& pair = body.stages[1];
  for (const auto& in : pair.code)
    if (in.op == OpCode::LoadField) {
      EXPECT_NE(in.field, plan.find_field("rho"));
    }
}

TEST(Plan, RateEquationCreatesARateFieldListedForTheIntegrator) {
  Model model = make_model({"V", "R", "b"}, {"v"});
  model.groups.push_back(make_group({"d(v)/dt = -g * grad(b)", "d(x)/dt = v"}));
  const plan::Plan plan = compile_or_fail(model);
  const int rate = plan.find_field("dv_dt");
  ASSERT_GE(rate, 0);
  EXPECT_EQ(plan.fields[rate].role, plan::PlanField::Role::Rate);
  EXPECT_EQ(plan.fields[rate].rate_of, plan.find_field("v"));
  ASSERT_EQ(plan.groups[0].rates.size(), 2u);
  EXPECT_EQ(plan.groups[0].rates[0], std::make_pair(plan.find_field("v"), rate));
  EXPECT_EQ(plan.groups[0].rates[1], std::make_pair(0, plan.find_field("dx_dt")));
}

TEST(Plan, TimeStepWithAReductionGetsAReductionThenAScalarStage) {
  Model model = make_model({"V", "R", "b"}, {"v"});
  model.parameters.push_back(constant_parameter("cfl", 0.5, "0.5"));
  model.integrator.time_step = {"cfl * min_all(R / (sqrt(g * b) + norm(v)))", {"test.xml", 30, 5}};
  model.groups.push_back(make_group({"d(v)/dt = -g * grad(b)"}));
  const plan::Plan plan = compile_or_fail(model);
  ASSERT_EQ(plan.time_step.stages.size(), 2u) << plan.describe();
  EXPECT_EQ(plan.time_step.stages[0].kind, Stage::Kind::Reduction);
  EXPECT_EQ(plan.time_step.stages[0].reduction, plan::ReductionKind::Minimum);
  EXPECT_EQ(plan.time_step.stages[1].kind, Stage::Kind::Scalar);
  EXPECT_EQ(plan.time_step.result_slot, plan.time_step.stages[1].reduction_slot);
}

TEST(Plan, InitialValuesFormOnePointwiseGroupPerSet) {
  Model model = make_model({"b", "V"});
  model.particle_sets[0].initial_values = {make_equation("b = 1 + x.x"), make_equation("V = b * 2")};
  ParticleSet walls;
  walls.name = "walls";
  walls.initial_values = {make_equation("V = 3")};
  model.particle_sets.push_back(walls);
  const plan::Plan plan = compile_or_fail(model);
  ASSERT_EQ(plan.initial.size(), 2u);
  EXPECT_EQ(plan.initial[0].set, 0);
  EXPECT_EQ(plan.initial[1].set, 1);
  ASSERT_EQ(plan.initial[0].body.stages.size(), 1u);
  EXPECT_EQ(plan.initial[0].body.stages[0].stores.size(), 2u);
}

TEST(Plan, DescribeListsStagesFusedSumsAndSkippedItems) {
  Model model = two_operator_model();
  model.fields.push_back({"unused", FieldType::Scalar, {}});
  model.output.fields = {"rho", "v"};
  model.groups[0].equations.push_back(make_equation("unused = 2 * b", 40));
  const plan::Plan plan = compile_or_fail(model);
  const std::string text = plan.describe();
  EXPECT_NE(text.find("pair pass"), std::string::npos) << text;
  EXPECT_NE(text.find("4 fused sums"), std::string::npos) << text;
  EXPECT_NE(text.find("skipped:"), std::string::npos) << text;
  EXPECT_NE(text.find("'unused' (test.xml:40)"), std::string::npos) << text;
}

}  // namespace
}  // namespace seiche::test

namespace seiche::test {
namespace {

/// The seed's shallow-water model (docs/numerics.md "The model"): summation depth with the bed
/// correction and the variable radius iterated to convergence, then the well-balanced momentum
/// and positions.
Model shallow_water_model() {
  Model model = make_model({"V", "R", "b", "b_previous", "z", "A", "eta"}, {"v"});
  model.parameters.push_back(constant_parameter("hdx", 1.3, "1.3"));
  model.parameters.push_back(constant_parameter("n", 0.02, "0.02"));
  model.output.fields = {"b", "v", "eta"};
  EquationGroup depth = make_group({"b_previous = b", "b = sum(V_j * W(R_i)) + sum((z_j - z_i) * A_j * W(R_i))",
                                    "A = V / b", "R = 2 * hdx * sqrt(A)"},
                                   "depth");
  depth.until = SourceText{"max_all(abs(b - b_previous)) < 1e-6", {"test.xml", 20, 1}};
  depth.max_iterations = 20;
  model.groups.push_back(depth);
  model.groups.push_back(make_group({"eta = b + z", "d(v)/dt = -g * grad(eta, volume=A) - g * n^2 * norm(v) * v / b^(4/3)",
                                     "d(x)/dt = v"},
                                    "motion"));
  model.integrator.time_step = {"0.5 * min_all(R / (sqrt(g * b) + norm(v)))", {"test.xml", 30, 1}};
  return model;
}

TEST(Plan, ShallowWaterModelFusesTheDepthSumsAndKeepsTheIteration) {
  const plan::Plan plan = compile_or_fail(shallow_water_model());
  ASSERT_EQ(plan.groups.size(), 2u);
  const plan::Program& depth = plan.groups[0].body;
  // One pass with both depth sums; then one pointwise stage: b_previous = b (reading b before
  // the stage writes it), b, A and R.
  ASSERT_EQ(depth.stages.size(), 2u) << plan.describe();
  EXPECT_EQ(depth.stages[0].kind, Stage::Kind::Pair);
  EXPECT_EQ(depth.stages[0].stores.size(), 2u);
  EXPECT_EQ(count_ops(depth.stages[0], OpCode::KernelValue), 1);
  EXPECT_EQ(depth.stages[1].stores.size(), 4u);
  EXPECT_EQ(plan.groups[0].max_iterations, 20);
  EXPECT_FALSE(plan.groups[0].until.empty());
  // Motion: eta (with b + z) before the pass that reads it at j, then the rates.
  const plan::Program& motion = plan.groups[1].body;
  EXPECT_EQ(count_stages(motion, Stage::Kind::Pair), 1) << plan.describe();
  ASSERT_EQ(plan.groups[1].rates.size(), 2u);
  EXPECT_TRUE(plan.skipped.empty()) << plan.describe();
  if (std::getenv("SEICHE_PRINT_PLAN")) std::cout << plan.describe();
}

// A neighbour operator of one component of a vector field reads that component at j straight
// from the field, so that a wall image gives its own, reflected value. Through a per-particle
// temporary the image would carry its source's unreflected component (found by the
// native-versus-compiled lake benchmark: grad(v.x) at the wall used the source's v.x).
TEST(Plan, OperatorOfAVectorComponentReadsTheFieldAtJWithoutATemporary) {
  Model model = make_model({"V", "R", "s"}, {"v", "gvx"});
  model.groups.push_back(make_group({"gvx = grad(v.x)", "d(s)/dt = gvx.x + gvx.y"}));
  const plan::Plan plan = compile_or_fail(model);
  for (const plan::PlanField& field : plan.fields)
    EXPECT_EQ(field.name.find("_operand"), std::string::npos) << plan.describe();
  const int v = plan.find_field("v");
  bool reads_v_x_at_j = false;
  for (const Stage& stage : plan.groups[0].body.stages)
    if (stage.kind == Stage::Kind::Pair)
      for (const auto& [field, component] : stage.fields_read_at_j)
        if (field == v && component == 0) reads_v_x_at_j = true;
  EXPECT_TRUE(reads_v_x_at_j) << plan.describe();
}

}  // namespace
}  // namespace seiche::test
