// BadExpression: a table of wrong expressions, each with the message and the column Seiche must
// report (the expression starts at column 1 of line 10 of test.xml; its field is the scalar q).
#include <gtest/gtest.h>

#include "model_helpers.hpp"

namespace seiche::test {
namespace {

struct BadExpression {
  const char* expression;
  const char* message;
  int column;
};

const BadExpression kBadExpressions[] = {
    // lexical
    {"b % 2", "unexpected character '%'", 3},
    {"b & c", "unexpected character '&'; did you mean '&&'?", 3},
    {"!b", "'!' is not an operator; write 'a == 0' for 'not a'", 1},
    {"2e + b", "malformed number '2e'", 1},
    {"2b", "malformed number '2b'", 1},
    {"1e400 * b", "number '1e400' is out of range", 1},
    // syntax
    {"b +", "expected an operand, found the end of the expression", 4},
    {"(b + 1", "'(' is never closed", 1},
    {"b + 1)", "unmatched ')'", 6},
    {"b b", "unexpected name 'b' after a complete expression", 3},
    {"--b", "a sign cannot follow another sign; write -(-a) instead of --a", 2},
    {"b ? 1", "'?' without its ':' (the else branch of 'condition ? a : b'), found the end of the expression", 6},
    {"sin(b", "'sin(' is never closed", 4},
    {"()", "empty parentheses '()'", 2},
    {"b = 1", "'=' is not an operator here (compare with '=='; keyword arguments name=value only go inside a call)", 3},
    {"max(b,, 1)", "expected an operand, found ','", 7},
    {"grad(kernel=cubic_spline, b).x", "a positional argument cannot follow keyword arguments", 27},
    {"v.", "expected a component x, y or z after '.', found the end of the expression", 3},
    // names
    {"bb * 2", "unknown name 'bb'; did you mean 'b'?", 1},
    {"sinn(b)", "unknown function 'sinn'; did you mean 'sin'?", 1},
    {"grad", "'grad' is an operator: call it as grad(...)", 1},
    {"b_j", "'b_j' has a neighbour subscript, which is only meaningful inside a pair term sum(...)", 1},
    {"sum(b * W(R_i))", "'b' inside a pair term must say whose value it is: write b_i (the particle) or b_j (the neighbour)", 5},
    {"norm(r_ij)", "'r_ij' has a neighbour subscript, which is only meaningful inside a pair term sum(...)", 6},
    {"W(R)", "'W' is the kernel of a pair: it is only allowed inside a pair term sum(...)", 1},
    // types
    {"v + b", "'+' between a vector and a scalar", 3},
    {"norm(v * v)", "'*' between two vectors; use dot(a, b) for the scalar product", 8},
    {"b / v.x + norm(b / v)", "'/' by a vector; only a vector divided by a scalar is defined", 18},
    {"v ^ 2 > 1", "'^' needs scalars, got a vector and a scalar (for |v|^2 write dot(v, v))", 3},
    {"sin(v)", "'sin' expects a scalar argument, got a vector", 5},
    {"b.x", "'.x' takes a component of a vector, but this is a scalar", 2},
    {"v.z", "component 'z' does not exist in 2D", 3},
    {"v.w", "unknown component 'w'; components are x, y and z", 3},
    {"b > 0 ? v.x : v", "the branches of '?:' differ: a scalar and a vector", 7},
    {"v ? 1 : 2", "the condition of '?:' must be a scalar, got a vector", 1},
    {"norm(b)", "'norm' expects a vector argument, got a scalar", 6},
    {"v", "the equation for 'q' is a vector, but 'q' is a scalar field", 1},
    // calls
    {"atan2(b)", "'atan2' takes 2 arguments, got 1", 1},
    {"min()", "'min' needs at least one argument", 1},
    {"norm(vec(1, 2, 3))", "'vec' takes 2 arguments, got 3", 6},
    {"laplace(v)", "'laplace' expects a scalar argument, got a vector", 9},
    {"div(b)", "'div' expects a vector argument, got a scalar", 5},
    {"laplace(b, kernel=gaussian)", "unknown kernel 'gaussian'; known kernels: 'wendland_c2', 'wendland_c4', 'cubic_spline' or 'quintic_spline'", 19},
    {"laplace(b, radius=RR)", "support-radius field 'RR' is not a declared scalar field; did you mean 'R'?", 19},
    {"laplace(b, volume=VV)", "volume field 'VV' is not a declared scalar field; did you mean 'V'?", 19},
    {"laplace(b, pair=average)", "unknown pair radius rule 'average'; allowed: 'i', 'j', 'mean' or 'max'", 17},
    {"laplace(b, smoothing=R)", "'laplace' has no keyword 'smoothing'; allowed: 'kernel', 'radius', 'pair' or 'volume'", 12},
    {"sin(b, kernel=cubic_spline)", "'sin' takes no keyword arguments", 8},
    {"sum(V_j * sum(V_j * W(R_i)))", "neighbour operator 'sum' cannot be nested inside a pair term", 11},
    {"sum(V_j * W(R_i) * id_j)", "the particle id is not available inside a pair term", 20},
};

TEST(BadExpression, EachReportsItsMessageAtItsColumn) {
  EXPECT_GE(std::size(kBadExpressions), 30u);
  for (const BadExpression& bad : kBadExpressions)
    expect_single_error(make_model({"b", "q", "V", "R"}, {"v"}), bad.expression, bad.message, bad.column);
}

TEST(BadExpression, FormattedErrorShowsTheLineAndACaretUnderTheColumn) {
  Model model = make_model({"b", "eta", "q", "V", "R"});
  model.groups.push_back(make_group({"q = g * grad(etaa).x"}));
  DiagnosticSink diagnostics;
  EXPECT_FALSE(expr::compile_model(model, diagnostics));
  EXPECT_EQ(diagnostics.format_all(),
            "test.xml:10: error: unknown name 'etaa'; did you mean 'eta'?\n"
            "    10 |     g * grad(etaa).x\n"
            "       |              ^ column 14\n");
}

}  // namespace
}  // namespace seiche::test
