/// \file
/// \brief The type rules of vectors and tensors (tensor_types.hpp). A d x d tensor meets a
/// vector only through dot (T v, v^T T) and outer (a b^T); `*` is reserved for scaling, so that
/// a product of two non-scalars is always written with its meaning.
#include "tensor_types.hpp"

namespace seiche::expr {
namespace {

bool is_algebraic(ValueType type) { return type == ValueType::Vector || type == ValueType::Tensor; }

TypeRule result(ValueType type) { return {type, {}, -1}; }

TypeRule refuse(std::string message, int argument = -1) {
  return {ValueType::Invalid, std::move(message), argument};
}

/// Every argument must be `wanted`; the first that is not is the error.
TypeRule all_arguments(const char* name, const std::vector<ValueType>& arguments, ValueType wanted,
                       ValueType type) {
  for (std::size_t k = 0; k < arguments.size(); ++k)
    if (arguments[k] != wanted)
      return refuse(std::string("'") + name + "' expects " + type_name(wanted) + " argument, got " +
                        type_name(arguments[k]),
                    static_cast<int>(k));
  return result(type);
}

/// dot: vector . vector is a scalar, T v and v^T T are vectors, A B is a tensor.
TypeRule dot_type(const std::vector<ValueType>& arguments) {
  for (std::size_t k = 0; k < arguments.size(); ++k)
    if (!is_algebraic(arguments[k]))
      return refuse(std::string("'dot' expects a vector or a tensor argument, got ") + type_name(arguments[k]),
                    static_cast<int>(k));
  const int tensors = (arguments[0] == ValueType::Tensor) + (arguments[1] == ValueType::Tensor);
  return result(tensors == 0 ? ValueType::Scalar : tensors == 1 ? ValueType::Vector : ValueType::Tensor);
}

TypeRule norm_type(const std::vector<ValueType>& arguments) {
  if (!is_algebraic(arguments[0]))
    return refuse(std::string("'norm' expects a vector argument, got ") + type_name(arguments[0]), 0);
  return result(ValueType::Scalar);
}

}  // namespace

const std::vector<AlgebraFunction>& algebra_functions() {
  static const std::vector<AlgebraFunction> functions{
      {"vec", Resolution::MakeVector, -1},     {"tensor", Resolution::MakeTensor, -1},
      {"dot", Resolution::Dot, 2},             {"norm", Resolution::Norm, 1},
      {"outer", Resolution::Outer, 2},         {"transpose", Resolution::Transpose, 1},
      {"det", Resolution::Determinant, 1},     {"adjugate", Resolution::Adjugate, 1},
      {"inverse", Resolution::Inverse, 1},     {"trace", Resolution::Trace, 1},
  };
  return functions;
}

const AlgebraFunction* find_algebra_function(const std::string& name) {
  for (const AlgebraFunction& function : algebra_functions())
    if (name == function.name) return &function;
  return nullptr;
}

TypeRule algebra_call_type(const AlgebraFunction& function, const std::vector<ValueType>& arguments) {
  using V = ValueType;
  switch (function.resolution) {
    case Resolution::MakeVector: return all_arguments(function.name, arguments, V::Scalar, V::Vector);
    case Resolution::MakeTensor: return all_arguments(function.name, arguments, V::Vector, V::Tensor);
    case Resolution::Dot: return dot_type(arguments);
    case Resolution::Norm: return norm_type(arguments);
    case Resolution::Outer: return all_arguments(function.name, arguments, V::Vector, V::Tensor);
    case Resolution::Transpose:
    case Resolution::Adjugate:
    case Resolution::Inverse: return all_arguments(function.name, arguments, V::Tensor, V::Tensor);
    case Resolution::Determinant:
    case Resolution::Trace: return all_arguments(function.name, arguments, V::Tensor, V::Scalar);
    default: break;
  }
  return refuse(std::string("'") + function.name + "' is not an algebra function");
}

TypeRule binary_operator_type(const std::string& op, ValueType left, ValueType right) {
  if (left == ValueType::Scalar && right == ValueType::Scalar) return result(ValueType::Scalar);
  const std::string operands = std::string(type_name(left)) + " and " + type_name(right);
  if (op == "+" || op == "-") {
    if (left == right) return result(left);
    return refuse("'" + op + "' between " + operands);
  }
  if (op == "*") {
    if (left == ValueType::Scalar || right == ValueType::Scalar)
      return result(left == ValueType::Scalar ? right : left);
    if (left == ValueType::Vector && right == ValueType::Vector)
      return refuse("'*' between two vectors; use dot(a, b) for the scalar product");
    if (left == ValueType::Tensor && right == ValueType::Tensor)
      return refuse("'*' between two tensors; use dot(A, B) for the matrix product");
    return refuse("'*' between " + operands + "; use dot(" + (left == ValueType::Tensor ? "T, v" : "v, T") +
                  ") for the product, or outer(a, b)");
  }
  if (op == "/") {
    if (right == ValueType::Scalar) return result(left);
    if (right == ValueType::Vector)
      return refuse("'/' by a vector; only a vector divided by a scalar is defined");
    return refuse("'/' by a tensor; write dot(a, inverse(T)) or dot(inverse(T), a)");
  }
  return refuse("'" + op + "' needs scalars, got " + operands +
                (op == "^" && left != ValueType::Tensor && right != ValueType::Tensor
                     ? " (for |v|^2 write dot(v, v))"
                     : ""));
}

}  // namespace seiche::expr
