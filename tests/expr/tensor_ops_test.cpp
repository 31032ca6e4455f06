// TensorOps: each tensor operation of the language, compiled and run per particle by the bytecode
// backend, against the same operation computed here with Eigen from the same inputs (1D, 2D, 3D),
// and a few 2x2 / 3x3 results worked out by hand.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>

#include "model_helpers.hpp"
#include "plan_runner.hpp"

namespace seiche::test {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

/// The inputs of one particle: scalar s, vectors a and b, tensors A and B.
struct Inputs {
  double s = 0;
  VectorXd a, b;
  MatrixXd A, B;
};

/// `out = expression` (out of `out_type`) over 5 particles with fields s, a, b, A, B filled with
/// reproducible values of moderate condition; results read back per particle as a matrix
/// (1 x 1 for a scalar, d x 1 for a vector, d x d for a tensor).
class TensorRun {
 public:
  TensorRun(const std::string& expression, FieldType out_type, int d) : d_(d), out_type_(out_type) {
    Model model = make_model({"s"}, {"a", "b"}, d);
    model.fields.push_back({"A", FieldType::Tensor, {}});
    model.fields.push_back({"B", FieldType::Tensor, {}});
    model.fields.push_back({"out", out_type, {}});
    model.output.fields = {"out"};
    model.groups.push_back(make_group({"out = " + expression}));
    DiagnosticSink diagnostics;
    auto compiled = expr::compile_model(model, diagnostics);
    EXPECT_TRUE(compiled) << expression << ": " << diagnostics.format_all();
    if (!compiled) return;
    plan_ = std::move(*compiled);
    runner_ = std::make_unique<PlanRunner>(plan_, lattice(d, d == 1 ? 5 : 2, 0.1, 0.0));
    fill();
    runner_->run(plan_.output_only);
  }

  bool ok() const { return runner_ != nullptr; }
  std::size_t size() const { return runner_->size(); }
  const Inputs& inputs(std::size_t i) const { return inputs_[i]; }
  MatrixXd out(std::size_t i) {
    const int rows = out_type_ == FieldType::Scalar ? 1 : d_;
    const int columns = out_type_ == FieldType::Tensor ? d_ : 1;
    MatrixXd value(rows, columns);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) value(r, c) = runner_->field("out", r * columns + c)[i];
    return value;
  }
  PlanRunner& runner() { return *runner_; }

 private:
  void fill() {
    std::mt19937 random(17);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    for (std::size_t i = 0; i < size(); ++i) {
      Inputs in;
      in.s = 0.5 + std::abs(value(random));
      in.a = VectorXd(d_), in.b = VectorXd(d_);
      in.A = MatrixXd(d_, d_), in.B = MatrixXd(d_, d_);
      for (int r = 0; r < d_; ++r) {
        in.a(r) = value(random), in.b(r) = value(random);
        for (int c = 0; c < d_; ++c)  // diagonally dominant: well conditioned
          in.A(r, c) = value(random) + (r == c ? 3.0 : 0.0), in.B(r, c) = value(random) + (r == c ? -2.0 : 0.0);
      }
      runner_->field("s")[i] = in.s;
      for (int r = 0; r < d_; ++r) {
        runner_->field("a", r)[i] = in.a(r), runner_->field("b", r)[i] = in.b(r);
        for (int c = 0; c < d_; ++c)
          runner_->field("A", r * d_ + c)[i] = in.A(r, c), runner_->field("B", r * d_ + c)[i] = in.B(r, c);
      }
      inputs_.push_back(in);
    }
  }

  int d_;
  FieldType out_type_;
  plan::Plan plan_;
  std::unique_ptr<PlanRunner> runner_;
  std::vector<Inputs> inputs_;
};

struct Operation {
  const char* expression;
  FieldType type;
  std::function<MatrixXd(const Inputs&)> expected;
};

MatrixXd scalar(double value) { return MatrixXd::Constant(1, 1, value); }

const std::vector<Operation>& operations() {
  using F = FieldType;
  static const std::vector<Operation> table{
      {"inverse(A)", F::Tensor, [](const Inputs& in) { return MatrixXd(in.A.inverse()); }},
      {"det(A)", F::Scalar, [](const Inputs& in) { return scalar(in.A.determinant()); }},
      {"adjugate(A)", F::Tensor, [](const Inputs& in) { return MatrixXd(in.A.determinant() * in.A.inverse()); }},
      {"transpose(A)", F::Tensor, [](const Inputs& in) { return MatrixXd(in.A.transpose()); }},
      {"trace(A)", F::Scalar, [](const Inputs& in) { return scalar(in.A.trace()); }},
      {"norm(A)", F::Scalar, [](const Inputs& in) { return scalar(in.A.norm()); }},  // Frobenius
      {"outer(a, b)", F::Tensor, [](const Inputs& in) { return MatrixXd(in.a * in.b.transpose()); }},
      {"dot(A, a)", F::Vector, [](const Inputs& in) { return MatrixXd(in.A * in.a); }},
      {"dot(a, A)", F::Vector, [](const Inputs& in) { return MatrixXd(in.A.transpose() * in.a); }},
      {"dot(A, B)", F::Tensor, [](const Inputs& in) { return MatrixXd(in.A * in.B); }},
      {"dot(a, b)", F::Scalar, [](const Inputs& in) { return scalar(in.a.dot(in.b)); }},
      {"dot(inverse(A), a)", F::Vector, [](const Inputs& in) { return MatrixXd(in.A.inverse() * in.a); }},
      {"dot(a, inverse(A))", F::Vector, [](const Inputs& in) { return MatrixXd(in.A.inverse().transpose() * in.a); }},
      {"dot(inverse(A), B)", F::Tensor, [](const Inputs& in) { return MatrixXd(in.A.inverse() * in.B); }},
      {"dot(B, inverse(A))", F::Tensor, [](const Inputs& in) { return MatrixXd(in.B * in.A.inverse()); }},
      {"inverse(dot(A, B))", F::Tensor, [](const Inputs& in) { return MatrixXd((in.A * in.B).inverse()); }},
      {"A + B", F::Tensor, [](const Inputs& in) { return MatrixXd(in.A + in.B); }},
      {"A - 2*B", F::Tensor, [](const Inputs& in) { return MatrixXd(in.A - 2 * in.B); }},
      {"-A + B*s - A/s", F::Tensor, [](const Inputs& in) { return MatrixXd(-in.A + in.B * in.s - in.A / in.s); }},
      {"s > 0.9 ? A : B", F::Tensor, [](const Inputs& in) { return in.s > 0.9 ? in.A : in.B; }},
      {"A.x", F::Vector, [](const Inputs& in) { return MatrixXd(in.A.row(0).transpose()); }},
      {"A.xx", F::Scalar, [](const Inputs& in) { return scalar(in.A(0, 0)); }},
      {"det(inverse(A)) * det(A)", F::Scalar, [](const Inputs&) { return scalar(1.0); }},
  };
  return table;
}

/// Within 1e-13 of the largest expected magnitude (and of 1): round-off of a few operations.
void expect_close(const MatrixXd& value, const MatrixXd& expected, const std::string& what) {
  ASSERT_EQ(value.rows(), expected.rows()) << what;
  ASSERT_EQ(value.cols(), expected.cols()) << what;
  const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
  for (int r = 0; r < value.rows(); ++r)
    for (int c = 0; c < value.cols(); ++c)
      EXPECT_NEAR(value(r, c), expected(r, c), 1e-13 * scale) << what << " [" << r << "][" << c << "]";
}

TEST(TensorOps, EachOperationMatchesEigenIn1D2DAnd3D) {
  for (int d = 1; d <= 3; ++d)
    for (const Operation& operation : operations()) {
      TensorRun run(operation.expression, operation.type, d);
      ASSERT_TRUE(run.ok());
      for (std::size_t i = 0; i < run.size(); ++i)
        expect_close(run.out(i), operation.expected(run.inputs(i)),
                     std::string(operation.expression) + " in " + std::to_string(d) + "D, particle " + std::to_string(i));
    }
}

TEST(TensorOps, ComponentsAndRowsIn2DAnd3D) {
  for (int d = 2; d <= 3; ++d) {
    const char* axes = "xyz";
    for (int r = 0; r < d; ++r) {
      TensorRun row(std::string("A.") + axes[r], FieldType::Vector, d);
      for (std::size_t i = 0; i < row.size(); ++i) EXPECT_EQ(row.out(i), MatrixXd(row.inputs(i).A.row(r).transpose()));
      for (int c = 0; c < d; ++c) {
        TensorRun entry(std::string("A.") + axes[r] + axes[c], FieldType::Scalar, d);
        for (std::size_t i = 0; i < entry.size(); ++i) EXPECT_EQ(entry.out(i)(0, 0), entry.inputs(i).A(r, c));
      }
    }
  }
}

TEST(TensorOps, ConstructorTakesTheRowsIn2DAnd3D) {
  TensorRun two("tensor(a, b)", FieldType::Tensor, 2);
  for (std::size_t i = 0; i < two.size(); ++i) {
    MatrixXd expected(2, 2);
    expected << two.inputs(i).a.transpose(), two.inputs(i).b.transpose();
    EXPECT_EQ(two.out(i), expected);
  }
  TensorRun three("tensor(a, b, a - b)", FieldType::Tensor, 3);
  for (std::size_t i = 0; i < three.size(); ++i) {
    const Inputs& in = three.inputs(i);
    MatrixXd expected(3, 3);
    expected << in.a.transpose(), in.b.transpose(), (in.a - in.b).transpose();
    EXPECT_EQ(three.out(i), expected);
  }
}

TEST(TensorOps, HandComputed2x2And3x3) {
  // [[2, 1], [1, 3]]: det 5, inverse [[3, -1], [-1, 2]] / 5, trace 5; times (1, 2): (4, 7).
  TensorRun inverse2("inverse(tensor(vec(2, 1), vec(1, 3)))", FieldType::Tensor, 2);
  MatrixXd expected2(2, 2);
  expected2 << 0.6, -0.2, -0.2, 0.4;
  expect_close(inverse2.out(0), expected2, "2x2 inverse");
  TensorRun det2("det(tensor(vec(2, 1), vec(1, 3))) + 10*trace(tensor(vec(2, 1), vec(1, 3)))", FieldType::Scalar, 2);
  EXPECT_EQ(det2.out(0)(0, 0), 55.0);
  TensorRun product2("dot(tensor(vec(2, 1), vec(1, 3)), vec(1, 2))", FieldType::Vector, 2);
  EXPECT_EQ(product2.out(0), (MatrixXd(2, 1) << 4, 7).finished());
  // [[1, 2, 0], [0, 1, 3], [4, 0, 1]]: det = 1 (1 - 0) - 2 (0 - 12) + 0 = 25; adjugate
  // [[1, -2, 6], [12, 1, -3], [-4, 8, 1]].
  const std::string m3 = "tensor(vec(1, 2, 0), vec(0, 1, 3), vec(4, 0, 1))";
  TensorRun det3("det(" + m3 + ")", FieldType::Scalar, 3);
  EXPECT_EQ(det3.out(0)(0, 0), 25.0);
  TensorRun adjugate3("adjugate(" + m3 + ")", FieldType::Tensor, 3);
  MatrixXd adjugate(3, 3);
  adjugate << 1, -2, 6, 12, 1, -3, -4, 8, 1;
  EXPECT_EQ(adjugate3.out(0), adjugate);
  TensorRun inverse3("inverse(" + m3 + ")", FieldType::Tensor, 3);
  expect_close(inverse3.out(0), adjugate / 25.0, "3x3 inverse");
  TensorRun transpose3("transpose(" + m3 + ").y", FieldType::Vector, 3);
  EXPECT_EQ(transpose3.out(0), (MatrixXd(3, 1) << 2, 1, 0).finished());
  TensorRun outer3("outer(vec(1, 2, 3), vec(4, 5, 6)).zy", FieldType::Scalar, 3);
  EXPECT_EQ(outer3.out(0)(0, 0), 15.0);
}

TEST(TensorOps, DotWithAnInverseIsTheAdjugateProductOverTheDeterminantBitwise) {
  // dot(inverse(A), a) divides last: bitwise the 2x2 inverse written out by hand.
  TensorRun tensor_form("dot(inverse(A), a)", FieldType::Vector, 2);
  TensorRun hand_form("vec(A.yy*a.x - A.xy*a.y, A.xx*a.y - A.yx*a.x)/(A.xx*A.yy - A.xy*A.yx)", FieldType::Vector, 2);
  for (int c = 0; c < 2; ++c)
    EXPECT_EQ(std::memcmp(tensor_form.runner().field("out", c), hand_form.runner().field("out", c),
                          tensor_form.size() * sizeof(double)),
              0);
  // The same for the tensor form of the adjugate.
  TensorRun adjugate_form("dot(adjugate(A), a)/det(A)", FieldType::Vector, 2);
  for (int c = 0; c < 2; ++c)
    EXPECT_EQ(std::memcmp(adjugate_form.runner().field("out", c), hand_form.runner().field("out", c),
                          tensor_form.size() * sizeof(double)),
              0);
}

TEST(TensorOps, SingularInverseIsNotFiniteAndAnUnselectedBranchDiscardsIt) {
  // A zero last row: every cofactor along the first row is a product with zeros, so det is 0.
  const std::string singular_tensor[4] = {"", "", "tensor(a, 0*a)", "tensor(a, b, 0*a)"};
  for (int d = 2; d <= 3; ++d) {
    TensorRun singular("inverse(" + singular_tensor[d] + ")", FieldType::Tensor, d);
    for (std::size_t i = 0; i < singular.size(); ++i)
      EXPECT_FALSE(singular.out(i).allFinite()) << d << "D particle " << i;
    TensorRun selected("s < 0 ? inverse(" + singular_tensor[d] + ") : A", FieldType::Tensor, d);  // s > 0.5
    for (std::size_t i = 0; i < selected.size(); ++i) {
      EXPECT_TRUE(selected.out(i).allFinite()) << d << "D particle " << i;
      EXPECT_EQ(selected.out(i), selected.inputs(i).A);
    }
  }
}

}  // namespace
}  // namespace seiche::test
