/// \file
/// \brief Constant folding: the compile-time value of an opcode. It must agree with the
/// executor's bytecode (src/exec/arithmetic.cpp) and hence with muparser 2.3.3's evaluation
/// (not with muparser's own constant folder, which truncates operands of && and || to integers).
#include <algorithm>
#include <cmath>

#include "code_builder.hpp"
#include "seiche/expr/scalar_functions.hpp"

namespace seiche::expr {

double evaluate_opcode(plan::OpCode op, double a, double b, double c) {
  using plan::OpCode;
  using plan::scalar::truth;
  switch (op) {
    case OpCode::Add: return a + b;
    case OpCode::Subtract: return a - b;
    case OpCode::Multiply: return a * b;
    case OpCode::Divide: return a / b;
    case OpCode::Power: return std::pow(a, b);  // x^2 never gets here: CodeBuilder::op
    case OpCode::Negate: return -a;
    case OpCode::Less: return truth(a < b);
    case OpCode::LessEqual: return truth(a <= b);
    case OpCode::Greater: return truth(a > b);
    case OpCode::GreaterEqual: return truth(a >= b);
    case OpCode::Equal: return truth(a == b);
    case OpCode::NotEqual: return truth(a != b);
    case OpCode::And: return truth(a != 0 && b != 0);
    case OpCode::Or: return truth(a != 0 || b != 0);
    case OpCode::Select: return a != 0 ? b : c;
    case OpCode::Minimum: return std::min(a, b);
    case OpCode::Maximum: return std::max(a, b);
    case OpCode::Abs: return plan::scalar::abs(a);
    case OpCode::Sign: return plan::scalar::sign(a);
    case OpCode::Rint: return plan::scalar::rint(a);
    case OpCode::Sqrt: return std::sqrt(a);
    case OpCode::Exp: return std::exp(a);
    case OpCode::Log: return std::log(a);
    case OpCode::Log2: return plan::scalar::log2(a);
    case OpCode::Log10: return std::log10(a);
    case OpCode::Sin: return std::sin(a);
    case OpCode::Cos: return std::cos(a);
    case OpCode::Tan: return std::tan(a);
    case OpCode::Asin: return std::asin(a);
    case OpCode::Acos: return std::acos(a);
    case OpCode::Atan: return std::atan(a);
    case OpCode::Sinh: return std::sinh(a);
    case OpCode::Cosh: return std::cosh(a);
    case OpCode::Tanh: return std::tanh(a);
    case OpCode::Asinh: return plan::scalar::asinh(a);
    case OpCode::Acosh: return plan::scalar::acosh(a);
    case OpCode::Atanh: return plan::scalar::atanh(a);
    case OpCode::Atan2: return std::atan2(a, b);
    case OpCode::Minmod: return plan::scalar::minmod(a, b);
    default: return std::nan("");
  }
}

}  // namespace seiche::expr
