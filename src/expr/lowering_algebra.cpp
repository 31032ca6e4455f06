/// \file
/// \brief Lowering of the vector and tensor calls to scalar code (tensor_ops.hpp does the
/// arithmetic). `dot` with an inverse for an operand divides last: dot(inverse(A), b) is
/// (adj(A) b) / det(A), one division per result component, the arithmetic of the inverse
/// written out by hand.
#include "lowering.hpp"
#include "tensor_ops.hpp"

namespace seiche::expr {
namespace {

bool is_inverse(const Node& node) { return node.kind == Node::Kind::Call && node.resolution == Resolution::Inverse; }

/// Rows of an operand of a product: a tensor has d, a vector on the left is one row.
int rows_of(const Node& node, int dimension) { return node.type == ValueType::Tensor ? dimension : 1; }

}  // namespace

std::vector<Register> Lowering::lower_algebra(const Node& node, CodeBuilder& code, Mode mode, bool hoist, int set,
                                              std::vector<Fragment>& out) {
  const int d = symbols_.dimension;
  auto argument = [&](std::size_t k) { return lower(*node.children[k], code, mode, hoist, set, out); };
  switch (node.resolution) {
    case Resolution::MakeVector:
    case Resolution::MakeTensor: {  // the scalars of vec, the rows of tensor, in order
      Components value;
      for (std::size_t k = 0; k < node.children.size(); ++k) {
        const Components part = argument(k);
        value.insert(value.end(), part.begin(), part.end());
      }
      return value;
    }
    case Resolution::Dot: return lower_dot(node, code, mode, hoist, set, out);
    case Resolution::Norm: {  // Euclidean for a vector, Frobenius for a tensor
      const Components a = argument(0);
      Register sum = code.multiply(a[0], a[0]);
      for (std::size_t c = 1; c < a.size(); ++c) sum = code.add(sum, code.multiply(a[c], a[c]));
      return {code.op(plan::OpCode::Sqrt, sum)};
    }
    case Resolution::Outer: {
      const Components a = argument(0);
      return outer_product(code, a, argument(1));
    }
    case Resolution::Transpose: return transposed(d, argument(0));
    case Resolution::Determinant: return {determinant_of(code, d, argument(0))};
    case Resolution::Adjugate: return adjugate_of(code, d, argument(0));
    case Resolution::Inverse: return inverse_of(code, d, argument(0));
    case Resolution::Trace: return {trace_of(code, d, argument(0))};
    default: break;
  }
  return {code.constant(0.0)};
}

std::vector<Register> Lowering::lower_dot(const Node& node, CodeBuilder& code, Mode mode, bool hoist, int set,
                                          std::vector<Fragment>& out) {
  const int d = symbols_.dimension;
  std::vector<Register> divisors;
  // An operand inverse(A) enters the product as adj(A); det(A) divides the product afterwards.
  auto operand = [&](const Node& child) {
    if (!is_inverse(child)) return lower(child, code, mode, hoist, set, out);
    const Components m = lower(*child.children[0], code, mode, hoist, set, out);
    const Components adjugate = adjugate_of(code, d, m);
    divisors.push_back(determinant_of(code, d, m));
    return adjugate;
  };
  const Node& left = *node.children[0];
  const Node& right = *node.children[1];
  const Components a = operand(left);
  const Components b = operand(right);
  const int columns = right.type == ValueType::Tensor ? d : 1;
  Components product = matrix_product(code, d, a, rows_of(left, d), b, columns);
  for (Register divisor : divisors) product = divided(code, product, divisor);
  return product;
}

}  // namespace seiche::expr
