/// \file
/// \brief The neighbour operators. Formulas from the seed paper (eqs 6-8) and, for the corrected
/// forms, the kernel-gradient renormalisation of Bonet & Lok (1999), Comput. Methods Appl. Mech.
/// Engrg. 180, eq. (26)-(29): L_i = (sum_j V_j grad W_ij (x) (x_j - x_i))^-1.
#include "operators.hpp"

#include "tensor_ops.hpp"

namespace seiche::expr {
namespace {

// grad(f)_i = sum_j V_j (f_j - f_i) grad_i W_ij                        (seed eq. 6)
// Of a vector u, row a is grad(u_a): the tensor grad(u)[a][b] = d u_a / d x_b, each row the same
// code as the gradient of that component alone.
std::vector<Register> grad_terms(PairOperands& p) {
  std::vector<Register> terms;
  for (std::size_t a = 0; a < p.at_i.size(); ++a) {
    const Register difference = p.code.subtract(p.at_j[a], p.at_i[a]);
    const Register weight = p.code.multiply(p.volume_j, difference);
    for (int k = 0; k < p.dimension; ++k) terms.push_back(p.code.multiply(weight, p.kernel_gradient[k]));
  }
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
// the raw sum is M_i grad f. Of a vector u, row a is grad_corrected(u_a).
std::vector<Register> grad_corrected_terms(PairOperands& p) {
  std::vector<Register> terms = grad_terms(p);
  correction_matrix_terms(p, terms);
  return terms;
}
std::vector<Register> grad_corrected_finish(CodeBuilder& code, int d, const std::vector<Register>& sums) {
  const auto raw_count = static_cast<std::ptrdiff_t>(sums.size()) - d * d;  // d per operand component
  const std::vector<Register> inverse = inverse_matrix(code, d, {sums.begin() + raw_count, sums.end()});
  std::vector<Register> result;
  for (std::ptrdiff_t first = 0; first < raw_count; first += d)
    for (int row = 0; row < d; ++row) {
      Register value = 0;
      for (int column = 0; column < d; ++column) {
        const Register product = code.multiply(inverse[row * d + column], sums[first + column]);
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

using V = ValueType;
constexpr NeighbourOperator::Signature kNone{V::Invalid, V::Invalid};
const NeighbourOperator kGrad{"grad", {{V::Scalar, V::Vector}, {V::Vector, V::Tensor}},
                              "sum_j V_j (f_j - f_i) gradW_ij", grad_terms, nullptr};
const NeighbourOperator kDiv{"div", {{V::Vector, V::Scalar}, kNone},
                             "sum_j V_j (u_j - u_i) . gradW_ij", div_terms, nullptr};
const NeighbourOperator kLaplace{"laplace", {{V::Scalar, V::Scalar}, kNone},
                                 "2 sum_j V_j (f_i - f_j) F_ij, F = (1/r) dW/dr", laplace_terms,
                                 laplace_finish};
const NeighbourOperator kGradCorrected{
    "grad_corrected", {{V::Scalar, V::Vector}, {V::Vector, V::Tensor}},
    "M_i^-1 sum_j V_j (f_j - f_i) gradW_ij, M_i = sum_j V_j gradW_ij (x) (x_j - x_i)",
    grad_corrected_terms, grad_corrected_finish};
const NeighbourOperator kDivCorrected{
    "div_corrected", {{V::Vector, V::Scalar}, kNone},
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

ValueType neighbour_result(const NeighbourOperator& op, ValueType argument) {
  for (const NeighbourOperator::Signature& signature : op.signatures)
    if (signature.argument == argument && argument != ValueType::Invalid) return signature.result;
  return ValueType::Invalid;
}

std::string accepted_arguments(const NeighbourOperator& op) {
  std::string text = type_name(op.signatures[0].argument);
  if (op.signatures[1].argument != ValueType::Invalid) text += std::string(" or ") + type_name(op.signatures[1].argument);
  return text;
}

// M^-1 as multiplications by 1 / det M (one division per particle, where the language's
// inverse(T) divides each component).
std::vector<Register> inverse_matrix(CodeBuilder& c, int d, const std::vector<Register>& m) {
  if (d == 1) return {c.divide(c.constant(1.0), m[0])};
  if (d == 2) {
    const Register det = determinant_of(c, d, m);
    const Register inv = c.divide(c.constant(1.0), det);
    return {c.multiply(m[3], inv), c.negate(c.multiply(m[1], inv)), c.negate(c.multiply(m[2], inv)),
            c.multiply(m[0], inv)};
  }
  const Components cofactor = cofactor_matrix(c, d, m);
  const Register det = determinant_from(c, d, m, cofactor);
  const Register inv = c.divide(c.constant(1.0), det);
  std::vector<Register> inverse(9);
  for (int row = 0; row < 3; ++row)
    for (int column = 0; column < 3; ++column) inverse[row * 3 + column] = c.multiply(cofactor[column * 3 + row], inv);
  return inverse;
}

}  // namespace seiche::expr
