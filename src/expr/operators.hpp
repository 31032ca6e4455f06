#pragma once
/// \file
/// \brief The named neighbour operators (grad, div, laplace and the corrected variants): how
/// each expands into pair sums, one small function per operator and one line per operator in an
/// explicit registry (operators.cpp). Lowering provides the operand at i and j, the neighbour's
/// volume and the kernel gradient in the pair code; the operator returns the per-pair terms (each
/// becomes one pair sum of the fused pass) and, when the result is not the sums themselves, the
/// per-particle code that combines them (e.g. the inverse of the correction matrix).
#include <vector>

#include "ast.hpp"
#include "code_builder.hpp"

namespace seiche::expr {

/// What an operator's pair term can read, already in the pair stage's code.
struct PairOperands {
  CodeBuilder& code;
  int dimension;
  std::vector<Register> at_i, at_j;  ///< the operand's components at i and at j
  Register volume_j;                 ///< V_j
  std::vector<Register> r_ij;        ///< x_i - x_j
  Register gradient_factor;          ///< F_ij = (1/r) dW/dr at the pair radius
  std::vector<Register> kernel_gradient;  ///< grad_i W_ij = F_ij r_ij
};

struct NeighbourOperator {
  const char* name;
  /// An argument type it takes and the result it gives; the second is unused (Invalid) for an
  /// operator of one signature. grad of a vector u is the tensor grad(u)[a][b] = d u_a / d x_b.
  struct Signature {
    ValueType argument, result;
  } signatures[2];
  const char* formula;  ///< for the docs and `seiche check`
  /// The per-pair terms; each is summed over j into one temporary component.
  std::vector<Register> (*pair_terms)(PairOperands& pair);
  /// Per particle, from the sums loaded at i: the result components. Null: the sums are the result.
  std::vector<Register> (*finish)(CodeBuilder& code, int dimension, const std::vector<Register>& sums);
};

const std::vector<const NeighbourOperator*>& neighbour_operators();
const NeighbourOperator* find_neighbour_operator(const std::string& name);
/// The result of `op` for an argument of type `argument`; Invalid when it takes no such argument.
ValueType neighbour_result(const NeighbourOperator& op, ValueType argument);
/// The argument types `op` takes, for messages: "a scalar", "a scalar or a vector".
std::string accepted_arguments(const NeighbourOperator& op);

/// The inverse of the dimension x dimension matrix `m` (row-major registers), closed form
/// (Cramer's rule) for 1, 2 and 3 dimensions.
std::vector<Register> inverse_matrix(CodeBuilder& code, int dimension, const std::vector<Register>& m);

}  // namespace seiche::expr
