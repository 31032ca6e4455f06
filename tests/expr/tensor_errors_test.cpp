// TensorErrors: wrong uses of tensors, each with the message and the column Seiche must report
// (the expression starts at column 1 of line 10 of test.xml; its field is the scalar q; T is a
// tensor field, v a vector field, b a scalar field, in 2D).
#include <gtest/gtest.h>

#include "model_helpers.hpp"

namespace seiche::test {
namespace {

struct BadTensorExpression {
  const char* expression;
  const char* message;
  int column;
};

const BadTensorExpression kBadTensorExpressions[] = {
    {"det(inverse(v))", "'inverse' expects a tensor argument, got a vector", 13},
    {"trace(b)", "'trace' expects a tensor argument, got a scalar", 7},
    {"det(T) + transpose(v).x.x", "'transpose' expects a tensor argument, got a vector", 20},
    {"T.xz", "component 'xz' does not exist in 2D", 3},
    {"T.z.x", "component 'z' does not exist in 2D", 3},
    {"T.xw", "unknown component 'xw'; components are x, y and z (and pairs such as xy of a tensor)", 3},
    {"v.xy", "'.xy' takes a component of a tensor, but this is a vector", 2},
    {"b.xx", "'.xx' takes a component of a tensor, but this is a scalar", 2},
    {"norm(dot(b, T))", "'dot' expects a vector or a tensor argument, got a scalar", 10},
    {"norm(outer(v, b))", "'outer' expects a vector argument, got a scalar", 15},
    {"norm(tensor(v, 1))", "'tensor' expects a vector argument, got a scalar", 16},
    {"norm(tensor(v))", "'tensor' takes 2 arguments, got 1", 6},
    {"norm(T * T)", "'*' between two tensors; use dot(A, B) for the matrix product", 8},
    {"norm(T * v)", "'*' between a tensor and a vector; use dot(T, v) for the product, or outer(a, b)", 8},
    {"norm(v * T)", "'*' between a vector and a tensor; use dot(v, T) for the product, or outer(a, b)", 8},
    {"norm(T + v)", "'+' between a tensor and a vector", 8},
    {"norm(b - T)", "'-' between a scalar and a tensor", 8},
    {"norm(v / T)", "'/' by a tensor; write dot(a, inverse(T)) or dot(inverse(T), a)", 8},
    {"norm(T ^ 2)", "'^' needs scalars, got a tensor and a scalar", 8},
    {"T ? 1 : 2", "the condition of '?:' must be a scalar, got a tensor", 1},
    {"b > 0 ? T : v.x", "the branches of '?:' differ: a tensor and a scalar", 7},
    {"sin(T)", "'sin' expects a scalar argument, got a tensor", 5},
    {"max_all(T)", "'max_all' expects a scalar argument, got a tensor", 9},
    {"norm(grad(T))", "'grad' expects a scalar or a vector argument, got a tensor", 11},
    {"div(T)", "'div' expects a vector argument, got a tensor", 5},
    {"T", "the equation for 'q' is a tensor, but 'q' is a scalar field", 1},
    {"grad(v)", "the equation for 'q' is a tensor, but 'q' is a scalar field", 1},
    {"dot(T, v)", "the equation for 'q' is a vector, but 'q' is a scalar field", 1},
};

TEST(TensorErrors, EachReportsItsMessageAtItsColumn) {
  for (const BadTensorExpression& bad : kBadTensorExpressions) {
    Model model = make_model({"b", "q", "V", "R"}, {"v"});
    model.fields.push_back({"T", FieldType::Tensor, {}});
    expect_single_error(model, bad.expression, bad.message, bad.column);
  }
}

TEST(TensorErrors, ATensorTimeStepIsRefused) {
  Model model = make_model({"b", "V", "R"}, {"v"});
  model.fields.push_back({"T", FieldType::Tensor, {}});
  model.integrator.time_step = {"max_all(b) * outer(vec(1, 0), vec(0, 1))", {"test.xml", 12, 1}};
  DiagnosticSink diagnostics;
  EXPECT_FALSE(expr::compile_model(model, diagnostics));
  ASSERT_EQ(diagnostics.error_count(), 1) << diagnostics.format_all();
  EXPECT_EQ(diagnostics.all()[0].message, "this expression must be a scalar, but it is a tensor");
}

TEST(TensorErrors, ATensorFieldTakesTensorsAndTheCaretShowsTheArgument) {
  Model model = make_model({"b", "V", "R"}, {"v"});
  model.fields.push_back({"T", FieldType::Tensor, {}});
  model.groups.push_back(make_group({"T = grad(v) + outer(v, v)*b - inverse(transpose(T))", "b = det(T)"}));
  DiagnosticSink diagnostics;
  EXPECT_TRUE(expr::compile_model(model, diagnostics)) << diagnostics.format_all();

  Model wrong = make_model({"b", "V", "R"}, {"v"});
  wrong.fields.push_back({"T", FieldType::Tensor, {}});
  wrong.groups.push_back(make_group({"b = det(inverse(v))"}));
  DiagnosticSink errors;
  EXPECT_FALSE(expr::compile_model(wrong, errors));
  EXPECT_EQ(errors.format_all(),
            "test.xml:10: error: 'inverse' expects a tensor argument, got a vector\n"
            "    10 |     det(inverse(v))\n"
            "       |                 ^ column 17\n");
}

}  // namespace
}  // namespace seiche::test
