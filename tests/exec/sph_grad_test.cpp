/// \brief Grad: grad(f) and grad_corrected(f) of a linear field f = G . x through compile_model and
/// the executor. Corrected: exact to round-off (Bonet & Lok 1999). Plain: equals M_i G, with the
/// moment matrix M_i = sum_j V_j grad_i W_ij (x) (x_j - x_i) computed here by a direct loop, so its
/// error is bounded by |M_i - I|_F |G|; on regular 2D lattices the bias of docs/numerics.md
/// trap 2b.
#include "exec/linear_fields.hpp"

namespace seiche {
namespace {

using namespace test_support;

TEST(GradCorrected, ExactForLinearFieldsOnRegularAndJitteredLatticesIn1D2DAnd3D) {
  for (int d = 1; d <= 3; ++d)
    for (double jitter : {0.0, 0.25}) {
      OperatorRun run("grad_corrected(f)", FieldType::Vector, d, lattice_side(d), 1.5, jitter);
      ASSERT_TRUE(run.ok());
      fill_linear_scalar(run, d);
      run.run();
      // Every particle, edges included: the correction needs only an invertible M_i.
      for (std::size_t i = 0; i < run.size(); ++i)
        for (int c = 0; c < d; ++c)
          ASSERT_NEAR(run.field("out", c)[i], kGradient[c],
                      1e-12 * gradient_norm(d) * lattice_side(d))
              << d << "D jitter " << jitter << " particle " << i;
    }
}

TEST(GradPlain, LinearFieldGivesTheMomentMatrixTimesTheGradientIn1D2DAnd3D) {
  for (int d = 1; d <= 3; ++d)
    for (double jitter : {0.0, 0.25}) {
      OperatorRun run("grad(f)", FieldType::Vector, d, lattice_side(d), 1.5, jitter);
      ASSERT_TRUE(run.ok());
      fill_linear_scalar(run, d);
      run.run();
      for (std::size_t i = 0; i < run.size(); ++i) {
        if (!run.interior(i)) continue;
        const std::vector<double> moment = run.moment_matrix(i);
        double error_squared = 0;
        for (int row = 0; row < d; ++row) {
          double expected = 0;
          for (int column = 0; column < d; ++column)
            expected += moment[row * d + column] * kGradient[column];
          ASSERT_NEAR(run.field("out", row)[i], expected, 1e-11 * gradient_norm(d))
              << d << "D particle " << i;
          error_squared += std::pow(run.field("out", row)[i] - kGradient[row], 2);
        }
        // |M G - G| <= |M - I|_F |G| (Cauchy-Schwarz), with a rounding allowance.
        EXPECT_LE(std::sqrt(error_squared),
                  distance_from_identity(moment, d) * gradient_norm(d) + 1e-11);
      }
    }
}

TEST(GradPlain, RegularLatticeBiasIn2DShrinksFromHEqual1Point3To1Point5Dx) {
  // docs/numerics.md trap 2b: low by 2.6 % at h = 1.3 dx, by less than 0.8 % at h = 1.5 dx.
  double worst[2] = {0, 0};
  const double hdx[2] = {1.3, 1.5};
  for (int k = 0; k < 2; ++k) {
    OperatorRun run("grad(f)", FieldType::Vector, 2, lattice_side(2), hdx[k], 0.0);
    ASSERT_TRUE(run.ok());
    fill_linear_scalar(run, 2);
    run.run();
    worst[k] = gradient_error(run, 2).worst;
  }
  EXPECT_NEAR(worst[0], 0.026, 0.002);
  EXPECT_LT(worst[1], 0.008);
  EXPECT_LT(worst[1], worst[0]);
}

}  // namespace
}  // namespace seiche
