/// \file
/// \brief The scalarised tensor algebra (tensor_ops.hpp). The inverse is the classical adjoint
/// over the determinant (Cramer's rule; e.g. Strang, Linear Algebra and Its Applications, 4th
/// ed., section 4.4): closed form for d <= 3, no pivoting, no test for singularity.
#include "tensor_ops.hpp"

namespace seiche::expr {

Components matrix_product(CodeBuilder& code, int d, const Components& a, int rows, const Components& b,
                          int columns) {
  Components product;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      Register sum = code.multiply(a[r * d], b[c]);
      for (int k = 1; k < d; ++k) sum = code.add(sum, code.multiply(a[r * d + k], b[k * columns + c]));
      product.push_back(sum);
    }
  return product;
}

Components outer_product(CodeBuilder& code, const Components& a, const Components& b) {
  Components product;
  for (Register left : a)
    for (Register right : b) product.push_back(code.multiply(left, right));
  return product;
}

Components transposed(int d, const Components& m) {
  Components t(m.size());
  for (int r = 0; r < d; ++r)
    for (int c = 0; c < d; ++c) t[c * d + r] = m[r * d + c];
  return t;
}

Register trace_of(CodeBuilder& code, int d, const Components& m) {
  Register sum = m[0];
  for (int k = 1; k < d; ++k) sum = code.add(sum, m[k * d + k]);
  return sum;
}

namespace {

/// (-1)^(row+column) times the 2x2 minor of a 3x3 `m` without `row` and `column`.
Register cofactor_3d(CodeBuilder& code, const Components& m, int row, int column) {
  auto at = [&](int r, int c) { return m[r * 3 + c]; };
  // The rows r0 < r1 and columns c0 < c1 that remain.
  const int r0 = row == 0 ? 1 : 0, r1 = row == 2 ? 1 : 2;
  const int c0 = column == 0 ? 1 : 0, c1 = column == 2 ? 1 : 2;
  const Register minor =
      code.subtract(code.multiply(at(r0, c0), at(r1, c1)), code.multiply(at(r0, c1), at(r1, c0)));
  return (row + column) % 2 ? code.negate(minor) : minor;
}

}  // namespace

Components cofactor_matrix(CodeBuilder& code, int d, const Components& m) {
  if (d == 1) return {code.constant(1.0)};
  if (d == 2) return {m[3], code.negate(m[2]), code.negate(m[1]), m[0]};
  Components cofactor(9);
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column) cofactor[row * 3 + column] = cofactor_3d(code, m, row, column);
  return cofactor;
}

Register determinant_from(CodeBuilder& code, int d, const Components& m, const Components& cofactors) {
  if (d == 1) return m[0];
  if (d == 2) return code.subtract(code.multiply(m[0], m[3]), code.multiply(m[1], m[2]));
  Register det = code.multiply(m[0], cofactors[0]);
  det = code.add(det, code.multiply(m[1], cofactors[1]));
  return code.add(det, code.multiply(m[2], cofactors[2]));
}

Register determinant_of(CodeBuilder& code, int d, const Components& m) {
  if (d < 3) return determinant_from(code, d, m, {});
  return determinant_from(code, d, m, {cofactor_3d(code, m, 0, 0), cofactor_3d(code, m, 0, 1), cofactor_3d(code, m, 0, 2)});
}

Components adjugate_of(CodeBuilder& code, int d, const Components& m) {
  return transposed(d, cofactor_matrix(code, d, m));
}

Components divided(CodeBuilder& code, const Components& a, Register divisor) {
  Components quotient;
  for (Register r : a) quotient.push_back(code.divide(r, divisor));
  return quotient;
}

Components inverse_of(CodeBuilder& code, int d, const Components& m) {
  const Components adjugate = adjugate_of(code, d, m);
  return divided(code, adjugate, determinant_of(code, d, m));
}

}  // namespace seiche::expr
