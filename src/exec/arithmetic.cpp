/// \file
/// \brief The arithmetic and function opcodes of the bytecode, one tight loop per instruction.
///
/// Semantics follow muparser 2.3.3, the oracle of the pointwise language; every opcode that is more
/// than one C++ operator takes its scalar meaning from seiche/expr/scalar_functions.hpp, which
/// constant folding uses too.
#include <algorithm>
#include <cmath>

#include "register_block.hpp"
#include "seiche/core/simd_clones.hpp"
#include "seiche/expr/scalar_functions.hpp"

namespace seiche::exec {
namespace {

// `omp simd`: registers are disjoint arrays, and an instruction whose destination is one of its
// operands reads and writes the same lane, so vectorising without alias checks is safe.
template <class Function>
void unary(double* dst, const double* a, int lanes, Function function) {
#pragma omp simd
  for (int l = 0; l < lanes; ++l) dst[l] = function(a[l]);
}

template <class Function>
void binary(double* dst, const double* a, const double* b, int lanes, Function function) {
#pragma omp simd
  for (int l = 0; l < lanes; ++l) dst[l] = function(a[l], b[l]);
}

using plan::scalar::truth;

// The AVX-512 clone may contract a multiply and an add into one FMA (one rounding instead of
// two); the block loops compute one operation per lane, so nothing contracts there, but muparser's
// asinh and acosh hold x * x +- 1. They run out of line, compiled for the baseline like constant
// folding, so every clone gives the folded value bit for bit.
[[gnu::noinline]] double asinh_not_contracted(double x) {
  return plan::scalar::asinh(x);
}
[[gnu::noinline]] double acosh_not_contracted(double x) {
  return plan::scalar::acosh(x);
}

}  // namespace

SEICHE_SIMD_CLONES bool run_arithmetic(const plan::Instruction& in, RegisterBlock& registers,
                                       int lanes) {
  using plan::OpCode;
  double* dst = registers[in.dst];
  const double* a = registers[in.a];
  const double* b = registers[in.b];
  switch (in.op) {
    case OpCode::Constant: {
      const double value = in.value;
      std::fill(dst, dst + lanes, value);
      return true;
    }
    case OpCode::Add:
      binary(dst, a, b, lanes, [](double x, double y) { return x + y; });
      return true;
    case OpCode::Subtract:
      binary(dst, a, b, lanes, [](double x, double y) { return x - y; });
      return true;
    case OpCode::Multiply:
      binary(dst, a, b, lanes, [](double x, double y) { return x * y; });
      return true;
    case OpCode::Divide:
      binary(dst, a, b, lanes, [](double x, double y) { return x / y; });
      return true;
    case OpCode::Power:
      binary(dst, a, b, lanes, [](double x, double y) { return std::pow(x, y); });
      return true;
    case OpCode::Negate:
      unary(dst, a, lanes, [](double x) { return -x; });
      return true;
    case OpCode::Less:
      binary(dst, a, b, lanes, [](double x, double y) { return truth(x < y); });
      return true;
    case OpCode::LessEqual:
      binary(dst, a, b, lanes, [](double x, double y) { return truth(x <= y); });
      return true;
    case OpCode::Greater:
      binary(dst, a, b, lanes, [](double x, double y) { return truth(x > y); });
      return true;
    case OpCode::GreaterEqual:
      binary(dst, a, b, lanes, [](double x, double y) { return truth(x >= y); });
      return true;
    case OpCode::Equal:
      binary(dst, a, b, lanes, [](double x, double y) { return truth(x == y); });
      return true;
    case OpCode::NotEqual:
      binary(dst, a, b, lanes, [](double x, double y) { return truth(x != y); });
      return true;
    case OpCode::And:
      binary(dst, a, b, lanes, [](double x, double y) { return truth(x != 0 && y != 0); });
      return true;
    case OpCode::Or:
      binary(dst, a, b, lanes, [](double x, double y) { return truth(x != 0 || y != 0); });
      return true;
    case OpCode::Select: {
      const double* c = registers[in.c];
#pragma omp simd
      for (int l = 0; l < lanes; ++l) {
        const double if_true = b[l], if_false = c[l];  // both loaded: a branch-free select
        dst[l] = a[l] != 0 ? if_true : if_false;
      }
      return true;
    }
    case OpCode::Minimum:
      binary(dst, a, b, lanes, [](double x, double y) { return std::min(x, y); });
      return true;
    case OpCode::Maximum:
      binary(dst, a, b, lanes, [](double x, double y) { return std::max(x, y); });
      return true;
    case OpCode::Abs:
      unary(dst, a, lanes, [](double x) { return plan::scalar::abs(x); });
      return true;
    case OpCode::Sign:
      unary(dst, a, lanes, [](double x) { return plan::scalar::sign(x); });
      return true;
    case OpCode::Rint:
      unary(dst, a, lanes, [](double x) { return plan::scalar::rint(x); });
      return true;
    case OpCode::Sqrt:
      unary(dst, a, lanes, [](double x) { return std::sqrt(x); });
      return true;
    case OpCode::Exp:
      unary(dst, a, lanes, [](double x) { return std::exp(x); });
      return true;
    case OpCode::Log:
      unary(dst, a, lanes, [](double x) { return std::log(x); });
      return true;
    case OpCode::Log2:
      unary(dst, a, lanes, [](double x) { return plan::scalar::log2(x); });
      return true;
    case OpCode::Log10:
      unary(dst, a, lanes, [](double x) { return std::log10(x); });
      return true;
    case OpCode::Sin:
      unary(dst, a, lanes, [](double x) { return std::sin(x); });
      return true;
    case OpCode::Cos:
      unary(dst, a, lanes, [](double x) { return std::cos(x); });
      return true;
    case OpCode::Tan:
      unary(dst, a, lanes, [](double x) { return std::tan(x); });
      return true;
    case OpCode::Asin:
      unary(dst, a, lanes, [](double x) { return std::asin(x); });
      return true;
    case OpCode::Acos:
      unary(dst, a, lanes, [](double x) { return std::acos(x); });
      return true;
    case OpCode::Atan:
      unary(dst, a, lanes, [](double x) { return std::atan(x); });
      return true;
    case OpCode::Sinh:
      unary(dst, a, lanes, [](double x) { return std::sinh(x); });
      return true;
    case OpCode::Cosh:
      unary(dst, a, lanes, [](double x) { return std::cosh(x); });
      return true;
    case OpCode::Tanh:
      unary(dst, a, lanes, [](double x) { return std::tanh(x); });
      return true;
    case OpCode::Asinh:
      unary(dst, a, lanes, [](double x) { return asinh_not_contracted(x); });
      return true;
    case OpCode::Acosh:
      unary(dst, a, lanes, [](double x) { return acosh_not_contracted(x); });
      return true;
    case OpCode::Atanh:
      unary(dst, a, lanes, [](double x) { return plan::scalar::atanh(x); });
      return true;
    case OpCode::Atan2:
      binary(dst, a, b, lanes, [](double y, double x) { return std::atan2(y, x); });
      return true;
    case OpCode::Minmod:
      binary(dst, a, b, lanes, [](double x, double y) { return plan::scalar::minmod(x, y); });
      return true;
    case OpCode::LoadField:
    case OpCode::LoadFieldJ:
    case OpCode::LoadId:
    case OpCode::LoadScalar:
    case OpCode::KernelValue:
    case OpCode::KernelGradientFactor:
    case OpCode::Data1:
    case OpCode::Data2:
    case OpCode::Data3:
      return false;
  }
  return false;
}

}  // namespace seiche::exec
