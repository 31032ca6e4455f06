#include "code_builder.hpp"

#include <bit>
#include <stdexcept>

namespace seiche::expr {

using plan::Instruction;
using plan::OpCode;

namespace {
bool is_commutative(OpCode op) {
  return op == OpCode::Add || op == OpCode::Multiply || op == OpCode::Equal ||
         op == OpCode::NotEqual || op == OpCode::And || op == OpCode::Or;
}
}  // namespace

Register CodeBuilder::append(const Instruction& in) {
  const Key key{static_cast<int>(in.op), in.a, in.b, in.c, std::bit_cast<std::uint64_t>(in.value),
                in.field, in.component, in.slot, static_cast<int>(in.kernel)};
  if (auto found = seen_.find(key); found != seen_.end()) return found->second;
  if (code_.size() >= 0xffff) throw std::length_error("stage has more than 65535 registers");
  Instruction stored = in;
  stored.dst = static_cast<Register>(code_.size());
  code_.push_back(stored);
  seen_.emplace(key, stored.dst);
  return stored.dst;
}

bool CodeBuilder::is_constant(Register reg, double* value) const {
  if (reg >= code_.size() || code_[reg].op != OpCode::Constant) return false;
  if (value) *value = code_[reg].value;
  return true;
}

Register CodeBuilder::constant(double value) {
  Instruction in;
  in.op = OpCode::Constant;
  in.value = value;
  return append(in);
}

Register CodeBuilder::load_field(int field, int component) {
  Instruction in;
  in.op = OpCode::LoadField;
  in.field = field;
  in.component = component;
  return append(in);
}

Register CodeBuilder::load_field_at_j(int field, int component) {
  Instruction in;
  in.op = OpCode::LoadFieldJ;
  in.field = field;
  in.component = component;
  return append(in);
}

Register CodeBuilder::load_id() {
  Instruction in;
  in.op = OpCode::LoadId;
  return append(in);
}

Register CodeBuilder::load_scalar(int slot) {
  Instruction in;
  in.op = OpCode::LoadScalar;
  in.slot = slot;
  return append(in);
}

Register CodeBuilder::kernel(OpCode op, KernelId kernel, Register distance, Register support_radius) {
  Instruction in;
  in.op = op;
  in.kernel = kernel;
  in.a = distance;
  in.b = support_radius;
  return append(in);
}

Register CodeBuilder::data_call(int function, const std::vector<Register>& components) {
  static const OpCode by_count[] = {OpCode::Data1, OpCode::Data2, OpCode::Data3};
  if (components.empty() || components.size() > 3)
    throw std::logic_error("a data function call takes 1 to 3 scalar components");
  Instruction in;
  in.op = by_count[components.size() - 1];
  in.slot = function;
  in.a = components[0];
  if (components.size() > 1) in.b = components[1];
  if (components.size() > 2) in.c = components[2];
  return append(in);
}

Register CodeBuilder::op(OpCode op, Register a, Register b, Register c) {
  const int operands = plan::operand_count(op);
  Instruction in;
  in.op = op;
  in.a = a;
  in.b = operands >= 2 ? b : 0;
  in.c = operands >= 3 ? c : 0;
  double va = 0, vb = 0, vc = 0;
  // x^2 as x * x, before folding so that a constant x folds as the product too: one multiply
  // instead of a call to pow, and correctly rounded (glibc's pow is within one ulp of it); the
  // same value for NaN, infinities and signed zeros.
  if (op == OpCode::Power && is_constant(in.b, &vb) && vb == 2.0) return multiply(in.a, in.a);
  const bool all_constant = is_constant(in.a, &va) && (operands < 2 || is_constant(in.b, &vb)) &&
                            (operands < 3 || is_constant(in.c, &vc));
  if (all_constant) return constant(evaluate_opcode(op, va, vb, vc));
  // Exact identities only (x * 1, x / 1, a constant condition): nothing that changes a NaN,
  // an infinity or the sign of zero.
  if ((op == OpCode::Multiply || op == OpCode::Divide) && is_constant(in.b, &vb) && vb == 1.0) return in.a;
  if (op == OpCode::Multiply && is_constant(in.a, &va) && va == 1.0) return in.b;
  if (op == OpCode::Select && is_constant(in.a, &va)) return va != 0 ? in.b : in.c;
  if (is_commutative(op) && in.b < in.a) std::swap(in.a, in.b);
  return append(in);
}

Register CodeBuilder::emit(Instruction in) {
  switch (in.op) {
    case OpCode::Constant: return constant(in.value);
    case OpCode::LoadField:
    case OpCode::LoadFieldJ:
    case OpCode::LoadId:
    case OpCode::LoadScalar: return append(in);
    case OpCode::KernelValue:
    case OpCode::KernelGradientFactor: return kernel(in.op, in.kernel, in.a, in.b);
    case OpCode::Data1: return data_call(in.slot, {in.a});
    case OpCode::Data2: return data_call(in.slot, {in.a, in.b});
    case OpCode::Data3: return data_call(in.slot, {in.a, in.b, in.c});
    default: return op(in.op, in.a, in.b, in.c);
  }
}

}  // namespace seiche::expr
