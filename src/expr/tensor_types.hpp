#pragma once
/// \file
/// \brief Phase 3's type rules of the vector and tensor algebra: the calls vec, tensor, dot,
/// norm, outer, transpose, det, adjugate, inverse and trace, and the arithmetic operators between
/// scalars, vectors and tensors. Sema checks the arguments, then asks a rule for the result type;
/// a rule that refuses says why and which argument is at fault, and sema reports it there.
#include <string>
#include <vector>

#include "ast.hpp"

namespace seiche::expr {

struct AlgebraFunction {
  const char* name;
  Resolution resolution;
  int arity;  ///< -1: the case dimension (vec, tensor)
};

/// The algebra calls, for lookup and for "did you mean".
const std::vector<AlgebraFunction>& algebra_functions();
const AlgebraFunction* find_algebra_function(const std::string& name);

/// A rule's answer: the result type, or Invalid with the message and the argument it concerns
/// (-1: the call or operator itself).
struct TypeRule {
  ValueType type = ValueType::Invalid;
  std::string message;
  int argument = -1;
};

TypeRule algebra_call_type(const AlgebraFunction& function, const std::vector<ValueType>& arguments);
/// `left op right` for the binary operators (+ - * / ^, comparisons, && ||).
TypeRule binary_operator_type(const std::string& op, ValueType left, ValueType right);

}  // namespace seiche::expr
