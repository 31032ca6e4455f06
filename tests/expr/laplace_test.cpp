// Laplace: laplace(f) = 2 sum_j V_j (f_i - f_j) F_ij against Brookshaw's form
// 2 sum_j V_j (f_i - f_j) (r_ij . gradW_ij) / |r_ij|^2 evaluated directly (the self pair left out).
#include "operator_fixture.hpp"

namespace seiche::test {
namespace {

TEST(Laplace, MatchesBrookshawsFormulaOnAJitteredLattice) {
  const plan::Plan plan = compile_operator("laplace(b * b, pair=max, kernel=quintic_spline)", FieldType::Scalar, 2);
  const double spacing = 0.1;
  PlanRunner runner(plan, lattice(2, 9, spacing, 0.25));
  fill_linear(runner, spacing);
  for (std::size_t i = 0; i < runner.size(); ++i) runner.field("R")[i] *= 1.0 + 0.1 * std::sin(2.0 * i);
  runner.run(plan.output_only);
  const NeighbourList list = runner.neighbours(plan.find_field("R"));
  const double* b = runner.field("b");
  for (std::size_t i = 0; i < runner.size(); ++i) {
    double expected = 0;
    for (auto k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::size_t j = list.neighbours[k];
      if (j == i) continue;
      const double r = runner.distance(i, j);
      const double radius = std::max(runner.field("R")[i], runner.field("R")[j]);
      const double factor = kernel_gradient_factor(KernelId::QuinticSpline, 2, r, radius);
      double r_dot_grad = 0;
      for (int c = 0; c < 2; ++c) {
        const double rc = runner.position(i, c) - runner.position(j, c);
        r_dot_grad += rc * factor * rc;
      }
      expected += 2.0 * runner.field("V")[j] * (b[i] * b[i] - b[j] * b[j]) * r_dot_grad / (r * r);
    }
    EXPECT_NEAR(runner.field("out")[i], expected, 1e-10 * std::abs(expected) + 1e-10) << i;
  }
}

TEST(Laplace, OfAQuadraticIsCloseToItsExactValueInTheInterior) {
  // laplace(x^2 + y^2) = 4. On a regular lattice at h = 1.3 dx the plain form is low by the
  // lattice's kernel bias (measured 3.8957, -2.6 %, as docs/numerics.md's gradient bias); the bound
  // is 5 %. (Accuracy versus h/dx is studied in docs/operators.md.)
  const plan::Plan plan = compile_operator("laplace(x.x^2 + x.y^2)", FieldType::Scalar, 2);
  const double spacing = 0.1;
  PlanRunner runner(plan, lattice(2, 11, spacing, 0.0));
  fill_linear(runner, spacing);
  runner.run(plan.output_only);
  const std::size_t centre = 5 * 11 + 5;
  EXPECT_NEAR(runner.field("out")[centre], 4.0, 0.2);
}

}  // namespace
}  // namespace seiche::test
