/// \brief Grad of a vector field: grad(u) and grad_corrected(u) of a linear u = A x through
/// compile_model and the executor give the tensor grad(u)[a][b] = d u_a / d x_b. Corrected: A to
/// round-off (Bonet & Lok 1999); plain: row a is M_i A[a] with the moment matrix M_i of a direct
/// loop. Row a is bitwise the gradient of the component u_a alone (grad(u.x), ...).
#include <cstring>

#include "exec/linear_fields.hpp"

namespace seiche {
namespace {

using namespace test_support;

constexpr const char* kAxis[3] = {"x", "y", "z"};

TEST(TensorGrad, CorrectedOfALinearVectorIsItsMatrixOnRegularAndJitteredLatticesIn1D2DAnd3D) {
  for (int d = 1; d <= 3; ++d)
    for (double jitter : {0.0, 0.25}) {
      OperatorRun run("grad_corrected(u)", FieldType::Tensor, d, lattice_side(d), 1.5, jitter);
      ASSERT_TRUE(run.ok());
      fill_linear_vector(run, d);
      run.run();
      for (std::size_t i = 0; i < run.size(); ++i)
        for (int a = 0; a < d; ++a)
          for (int b = 0; b < d; ++b)
            ASSERT_NEAR(run.field("out", a * d + b)[i], kMatrix[a][b],
                        1e-12 * matrix_norm(d) * lattice_side(d))
                << d << "D jitter " << jitter << " particle " << i << " [" << a << "][" << b << "]";
    }
}

TEST(TensorGrad, PlainOfALinearVectorIsTheMomentMatrixTimesEachRowIn1D2DAnd3D) {
  for (int d = 1; d <= 3; ++d)
    for (double jitter : {0.0, 0.25}) {
      OperatorRun run("grad(u)", FieldType::Tensor, d, lattice_side(d), 1.5, jitter);
      ASSERT_TRUE(run.ok());
      fill_linear_vector(run, d);
      run.run();
      for (std::size_t i = 0; i < run.size(); ++i) {
        if (!run.interior(i)) continue;
        const std::vector<double> moment = run.moment_matrix(i);
        for (int a = 0; a < d; ++a)
          for (int b = 0; b < d; ++b) {
            double expected = 0;  // (M_i grad(u_a))_b, grad(u_a) = row a of A
            for (int k = 0; k < d; ++k) expected += moment[b * d + k] * kMatrix[a][k];
            ASSERT_NEAR(run.field("out", a * d + b)[i], expected, 1e-11 * matrix_norm(d))
                << d << "D particle " << i << " [" << a << "][" << b << "]";
          }
      }
    }
}

/// Row `a` of `tensor_run`'s out and `component_run`'s out (a vector) hold the same bits.
void expect_row_bitwise(OperatorRun& tensor_run, OperatorRun& component_run, int a, int d) {
  ASSERT_EQ(tensor_run.size(), component_run.size());
  for (int b = 0; b < d; ++b)
    EXPECT_EQ(std::memcmp(tensor_run.field("out", a * d + b), component_run.field("out", b),
                          tensor_run.size() * sizeof(double)),
              0)
        << d << "D row " << a << " column " << b;
}

TEST(TensorGrad, RowOfTheGradientOfAVectorIsBitwiseTheGradientOfItsComponent) {
  for (const char* op : {"grad", "grad_corrected"})
    for (int d = 1; d <= 3; ++d) {
      OperatorRun tensor_run(std::string(op) + "(u)", FieldType::Tensor, d, lattice_side(d), 1.5, 0.25);
      ASSERT_TRUE(tensor_run.ok());
      // A field that is not linear, so that no row is trivially exact.
      for (std::size_t i = 0; i < tensor_run.size(); ++i)
        for (int c = 0; c < d; ++c)
          tensor_run.field("u", c)[i] = std::sin(1.3 * tensor_run.position(i, c) + c) * (1.0 + 0.1 * i);
      tensor_run.run();
      for (int a = 0; a < d; ++a) {
        OperatorRun component_run(std::string(op) + "(u." + kAxis[a] + ")", FieldType::Vector, d, lattice_side(d),
                                  1.5, 0.25);
        for (std::size_t i = 0; i < component_run.size(); ++i)
          for (int c = 0; c < d; ++c) component_run.field("u", c)[i] = tensor_run.field("u", c)[i];
        component_run.run();
        expect_row_bitwise(tensor_run, component_run, a, d);
      }
    }
}

TEST(TensorGrad, ComponentOfTheGradientTensorReadsLikeAVectorGradient) {
  // grad(u).y (a row, a vector) and grad(u).yx (a scalar) of the tensor, against grad(u.y).
  const int d = 2;
  OperatorRun row_run("grad(u).y", FieldType::Vector, d, lattice_side(d), 1.5, 0.25);
  OperatorRun entry_run("vec(grad(u).yx, grad(u).yy)", FieldType::Vector, d, lattice_side(d), 1.5, 0.25);
  OperatorRun component_run("grad(u.y)", FieldType::Vector, d, lattice_side(d), 1.5, 0.25);
  for (OperatorRun* run : {&row_run, &entry_run, &component_run}) {
    ASSERT_TRUE(run->ok());
    fill_linear_vector(*run, d);
    run->run();
  }
  for (int b = 0; b < d; ++b) {
    EXPECT_EQ(std::memcmp(row_run.field("out", b), component_run.field("out", b), row_run.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(entry_run.field("out", b), component_run.field("out", b), row_run.size() * sizeof(double)), 0);
  }
}

}  // namespace
}  // namespace seiche
