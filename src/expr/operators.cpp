/// \file
/// \brief The neighbour operators. Formulas from the seed paper (eqs 6-8) and, for the corrected
/// forms, the kernel-gradient renormalisation of Bonet & Lok (1999), Comput. Methods Appl. Mech.
/// Engrg. 180, eq. (26)-(29): L_i = (sum_j V_j grad W_ij (x) (x_j - x_i))^-1.
#include "operators.hpp"

namespace seiche::expr {
namespace {

// grad(f)_i = sum_j V_j (f_j - f_i) grad_i W_ij                        (seed eq. 6)
std::vector<Register> grad_terms(PairOperands& p) {
  const Register difference = p.code.subtract(p.at_j[0], p.at_i[0]);
  const Register weight = p.code.multiply(p.volume_j, difference);
  std::vector<Register> terms;
  for (int k = 0; k < p.dimension; ++k) terms.push_back(p.code.multiply(weight, p.kernel_gradient[k]));
  return terms;
}

// div(u)_i = sum_j V_j (u_j - u_i) . grad_i W_ij                       (seed eq. 7)
std::vector<Register> div_terms(PairOperands& p) {
  Register dot = 0;
  for (int k = 0; k < p.dimension; ++k) {
    const Register product = p.code.multiply(p.code.subtract(p.at_j[k], p.at_i[k]), p.kernel_gradient[k]);
    dot = k == 0 ? product : p.code.add(dot, product);
  }
  return {p.code.multiply(p.volume_j, dot)};
}

// laplace(f)_i = 2 sum_j V_j (f_i - f_j) F_ij,  F_ij = (1/r) dW/dr      (seed eq. 8, Brookshaw
// 1985: 2 sum_j V_j (f_i - f_j) (r_ij . grad_i W_ij) / |r_ij|^2, and r . grad W = F r^2).
// The factor 2 is applied once per particle, after the sum: doubling is exact in floating point
// (barring overflow), so 2 sum_j t_j rounds exactly as sum_j 2 t_j, and the pair pass saves one
// multiply per pair.
std::vector<Register> laplace_terms(PairOperands& p) {
  const Register difference = p.code.subtract(p.at_i[0], p.at_j[0]);
  return {p.code.multiply(p.code.multiply(p.volume_j, difference), p.gradient_factor)};
}
std::vector<Register> laplace_finish(CodeBuilder& code, int, const std::vector<Register>& sums) {
  return {code.multiply(code.constant(2.0), sums[0])};
}

// The correction matrix M_i = sum_j V_j grad_i W_ij (x) (x_j - x_i), row-major; x_j - x_i = -r_ij.
void correction_matrix_terms(PairOperands& p, std::vector<Register>& terms) {
  for (int row = 0; row < p.dimension; ++row) {
    const Register weighted = p.code.multiply(p.volume_j, p.kernel_gradient[row]);
    for (int column = 0; column < p.dimension; ++column)
      terms.push_back(p.code.negate(p.code.multiply(weighted, p.r_ij[column])));
  }
}

// grad_corrected(f)_i = M_i^-1 sum_j V_j (f_j - f_i) grad_i W_ij: exact for linear f, since then
// the raw sum is M_i grad f.
std::vector<Register> grad_corrected_terms(PairOperands& p) {
  std::vector<Register> terms = grad_terms(p);
  correction_matrix_terms(p, terms);
  return terms;
}
std::vector<Register> grad_corrected_finish(CodeBuilder& code, int d, const std::vector<Register>& sums) {
  const std::vector<Register> raw(sums.begin(), sums.begin() + d);
  const std::vector<Register> inverse = inverse_matrix(code, d, {sums.begin() + d, sums.end()});
  std::vector<Register> result;
  for (int row = 0; row < d; ++row) {
    Register value = 0;
    for (int column = 0; column < d; ++column) {
      const Register product = code.multiply(inverse[row * d + column], raw[column]);
      value = column == 0 ? product : code.add(value, product);
    }
    result.push_back(value);
  }
  return result;
}

// div_corrected(u)_i = trace(M_i^-1 S_i), S_i = sum_j V_j grad_i W_ij (x) (u_j - u_i): the trace of
// the corrected gradient of u, exact for linear u.
std::vector<Register> div_corrected_terms(PairOperands& p) {
  std::vector<Register> terms;
  for (int row = 0; row < p.dimension; ++row) {
    const Register weighted = p.code.multiply(p.volume_j, p.kernel_gradient[row]);
    for (int column = 0; column < p.dimension; ++column)
      terms.push_back(p.code.multiply(weighted, p.code.subtract(p.at_j[column], p.at_i[column])));
  }
  correction_matrix_terms(p, terms);
  return terms;
}
std::vector<Register> div_corrected_finish(CodeBuilder& code, int d, const std::vector<Register>& sums) {
  const std::vector<Register> s(sums.begin(), sums.begin() + d * d);
  const std::vector<Register> inverse = inverse_matrix(code, d, {sums.begin() + d * d, sums.end()});
  // trace(M^-1 S) = sum_{k,l} Minv_{kl} S_{lk}
  Register trace = 0;
  bool first = true;
  for (int k = 0; k < d; ++k)
    for (int l = 0; l < d; ++l) {
      const Register product = code.multiply(inverse[k * d + l], s[l * d + k]);
      trace = first ? product : code.add(trace, product);
      first = false;
    }
  return {trace};
}

const NeighbourOperator kGrad{"grad", ValueType::Scalar, ValueType::Vector,
                              "sum_j V_j (f_j - f_i) gradW_ij", grad_terms, nullptr};
const NeighbourOperator kDiv{"div", ValueType::Vector, ValueType::Scalar,
                             "sum_j V_j (u_j - u_i) . gradW_ij", div_terms, nullptr};
const NeighbourOperator kLaplace{"laplace", ValueType::Scalar, ValueType::Scalar,
                                 "2 sum_j V_j (f_i - f_j) F_ij, F = (1/r) dW/dr", laplace_terms,
                                 laplace_finish};
const NeighbourOperator kGradCorrected{
    "grad_corrected", ValueType::Scalar, ValueType::Vector,
    "M_i^-1 sum_j V_j (f_j - f_i) gradW_ij, M_i = sum_j V_j gradW_ij (x) (x_j - x_i)",
    grad_corrected_terms, grad_corrected_finish};
const NeighbourOperator kDivCorrected{
    "div_corrected", ValueType::Vector, ValueType::Scalar,
    "trace(M_i^-1 sum_j V_j gradW_ij (x) (u_j - u_i))", div_corrected_terms, div_corrected_finish};

}  // namespace

// The registry: one line per operator; the user keyword is the operator's name.
const std::vector<const NeighbourOperator*>& neighbour_operators() {
  static const std::vector<const NeighbourOperator*> registry{
      &kGrad, &kDiv, &kLaplace, &kGradCorrected, &kDivCorrected,
  };
  return registry;
}

const NeighbourOperator* find_neighbour_operator(const std::string& name) {
  for (const NeighbourOperator* op : neighbour_operators())
    if (name == op->name) return op;
  return nullptr;
}

std::vector<Register> inverse_matrix(CodeBuilder& c, int d, const std::vector<Register>& m) {
  auto at = [&](int row, int column) { return m[row * d + column]; };
  if (d == 1) return {c.divide(c.constant(1.0), m[0])};
  if (d == 2) {
    const Register det = c.subtract(c.multiply(at(0, 0), at(1, 1)), c.multiply(at(0, 1), at(1, 0)));
    const Register inv = c.divide(c.constant(1.0), det);
    return {c.multiply(at(1, 1), inv), c.negate(c.multiply(at(0, 1), inv)),
            c.negate(c.multiply(at(1, 0), inv)), c.multiply(at(0, 0), inv)};
  }
  // 3x3: inverse = adjugate / determinant; adjugate(r, c) = cofactor(c, r).
  auto minor = [&](int r0, int r1, int c0, int c1) {
    return c.subtract(c.multiply(at(r0, c0), at(r1, c1)), c.multiply(at(r0, c1), at(r1, c0)));
  };
  std::vector<Register> cofactor(9);
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column) {
      const int r0 = row == 0 ? 1 : 0, r1 = row == 2 ? 1 : 2;
      const int c0 = column == 0 ? 1 : 0, c1 = column == 2 ? 1 : 2;
      const Register value = minor(r0, r1, c0, c1);
      cofactor[row * 3 + column] = (row + column) % 2 ? c.negate(value) : value;
    }
  Register det = c.multiply(at(0, 0), cofactor[0]);
  det = c.add(det, c.multiply(at(0, 1), cofactor[1]));
  det = c.add(det, c.multiply(at(0, 2), cofactor[2]));
  const Register inv = c.divide(c.constant(1.0), det);
  std::vector<Register> inverse(9);
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column)
      inverse[row * 3 + column] = c.multiply(cofactor[column * 3 + row], inv);
  return inverse;
}

}  // namespace seiche::expr
