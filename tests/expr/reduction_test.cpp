// Reduction: min_all, max_all, sum_all and mean_all in a time step, a diagnostics column and
// inside an equation, against direct computation.
#include <algorithm>
#include <numeric>

#include "operator_fixture.hpp"

namespace seiche::test {
namespace {

TEST(Reduction, TimeStepAndDiagnosticsMatchDirectComputation) {
  Model model = make_model({"V", "R", "b"}, {"u"});
  model.parameters.push_back(constant_parameter("cfl", 0.4, "0.4"));
  model.integrator.time_step = {"cfl * min_all(R / (sqrt(g * b) + norm(u)))", {"test.xml", 5, 1}};
  model.diagnostics.push_back({"spread", {"max_all(b) - min_all(b) + 0 * t", {"test.xml", 6, 1}}, {}});
  model.diagnostics.push_back({"volume", {"sum_all(V)", {"test.xml", 7, 1}}, {}});
  model.diagnostics.push_back({"mean_depth", {"mean_all(b)", {"test.xml", 8, 1}}, {}});
  DiagnosticSink diagnostics;
  const auto plan = expr::compile_model(model, diagnostics);
  ASSERT_TRUE(plan) << diagnostics.format_all();
  const double spacing = 0.1;
  PlanRunner runner(*plan, lattice(2, 7, spacing, 0.2));
  fill_linear(runner, spacing);
  for (std::size_t i = 0; i < runner.size(); ++i) runner.field("b")[i] += 5.0;  // positive depth
  runner.run(plan->time_step);
  for (const auto& [name, program] : plan->diagnostics) runner.run(program);
  const std::size_t n = runner.size();
  const double* b = runner.field("b");
  double step = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    const double speed = std::hypot(runner.field("u", 0)[i], runner.field("u", 1)[i]);
    step = std::min(step, runner.field("R")[i] / (std::sqrt(9.81 * b[i]) + speed));
  }
  EXPECT_NEAR(runner.scalar(plan->time_step.result_slot), 0.4 * step, 1e-15);
  EXPECT_NEAR(runner.scalar(plan->diagnostics[0].second.result_slot),
              *std::max_element(b, b + n) - *std::min_element(b, b + n), 1e-14);
  EXPECT_NEAR(runner.scalar(plan->diagnostics[1].second.result_slot), n * spacing * spacing, 1e-13);
  EXPECT_NEAR(runner.scalar(plan->diagnostics[2].second.result_slot), std::accumulate(b, b + n, 0.0) / n, 1e-13);
}

TEST(Reduction, ResultFeedsAnEquationAfterABarrier) {
  Model model = make_model({"V", "R", "b"});
  model.output.fields = {"b"};
  model.groups.push_back(make_group({"b = b / mean_all(b)", "d(V)/dt = b"}));
  DiagnosticSink diagnostics;
  const auto plan = expr::compile_model(model, diagnostics);
  ASSERT_TRUE(plan) << diagnostics.format_all();
  const plan::Program& body = plan->groups[0].body;
  ASSERT_EQ(body.stages.size(), 2u) << plan->describe();
  EXPECT_EQ(body.stages[0].kind, plan::Stage::Kind::Reduction);
  PlanRunner runner(*plan, lattice(2, 5, 0.1, 0.0));
  for (std::size_t i = 0; i < runner.size(); ++i) runner.field("b")[i] = 1.0 + i;
  runner.run(body);
  const double mean = (1.0 + runner.size()) / 2.0;
  for (std::size_t i = 0; i < runner.size(); ++i) EXPECT_NEAR(runner.field("b")[i], (1.0 + i) / mean, 1e-15);
}

}  // namespace
}  // namespace seiche::test
