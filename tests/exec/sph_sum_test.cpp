/// \brief Sum: the kernel sum sum(V_j*W(R_i)) through compile_model and the executor, against
/// direct lattice sums computed independently, and the size of its bias (docs/numerics.md trap 2).
#include "exec/operator_fixture.hpp"

namespace seiche {
namespace {

using namespace test_support;

TEST(SumKernel, InteriorOfRegularLatticesEqualsTheDirectLatticeSumIn1D2DAnd3D) {
  for (int d = 1; d <= 3; ++d)
    for (double hdx : {1.2, 1.5, 2.0}) {
      OperatorRun run("sum(V_j*W(R_i))", FieldType::Scalar, d, lattice_side(d), hdx, 0.0);
      ASSERT_TRUE(run.ok());
      run.run();
      const double expected = lattice_kernel_sum(d, run.radius());
      int interior = 0;
      for (std::size_t i = 0; i < run.size(); ++i) {
        if (!run.interior(i)) continue;
        ++interior;
        ASSERT_NEAR(run.field("out")[i], expected, 1e-13)
            << d << "D, h/dx " << hdx << ", particle " << i;
      }
      EXPECT_GT(interior, 0);
    }
}

TEST(SumKernel, BiasOf1DLatticeAtHEqual1Point5DxIsAFewTenthsOfAPercent) {
  // docs/numerics.md trap 2: 0.3-0.6 % in 1D at h = 1.5 dx, depending on the kernel.
  OperatorRun run("sum(V_j*W(R_i))", FieldType::Scalar, 1, lattice_side(1), 1.5, 0.0);
  ASSERT_TRUE(run.ok());
  run.run();
  for (std::size_t i = 0; i < run.size(); ++i) {
    if (!run.interior(i)) continue;
    const double bias = std::abs(run.field("out")[i] - 1.0);
    EXPECT_GT(bias, 0.003) << "particle " << i;
    EXPECT_LT(bias, 0.006) << "particle " << i;
  }
}

TEST(SumKernel, JitteredLatticesMatchADirectSumOverTheNeighbours) {
  for (int d = 1; d <= 3; ++d) {
    OperatorRun run("sum(V_j*W(R_i))", FieldType::Scalar, d, lattice_side(d), 1.5, 0.2);
    ASSERT_TRUE(run.ok());
    run.run();
    for (std::size_t i = 0; i < run.size(); ++i) {
      double expected = 0;  // brute force over every particle: independent of the neighbour list
      for (std::size_t j = 0; j < run.size(); ++j) {
        double squared = 0;
        for (int c = 0; c < d; ++c) squared += std::pow(run.position(i, c) - run.position(j, c), 2);
        expected += kernel_value(KernelId::WendlandC2, d, std::sqrt(squared), run.radius());
      }
      ASSERT_NEAR(run.field("out")[i], expected, 1e-13 * expected) << d << "D particle " << i;
    }
  }
}

}  // namespace
}  // namespace seiche
