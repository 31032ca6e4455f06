#pragma once
/// \file
/// \brief Builds the register code of one stage (or of one fragment that later joins a stage),
/// removing repeated subexpressions and folding constants as instructions are emitted:
/// an instruction identical to an earlier one (same opcode, operands and immediates) returns the
/// earlier register (so distance, kernel value and gradient factor, and differences such as
/// f_j - f_i are computed once per stage), and an instruction whose operands are all constants
/// becomes a Constant with the value the executor would compute (fold.cpp).
#include <cstdint>
#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "seiche/expr/plan.hpp"

namespace seiche::expr {

using Register = std::uint16_t;

/// The value an arithmetic opcode gives for constant operands, with the executor's (muparser's)
/// semantics. Defined for every opcode with operands only (not loads or kernels).
double evaluate_opcode(plan::OpCode op, double a, double b, double c);

class CodeBuilder {
 public:
  Register constant(double value);
  Register load_field(int field, int component);
  Register load_field_at_j(int field, int component);
  Register load_id();
  Register load_scalar(int slot);
  Register kernel(plan::OpCode op, KernelId kernel, Register distance, Register support_radius);
  /// A call of data function `function` (Plan::data_functions) of 1 to 3 scalar components;
  /// never folded (its value is the data's), repeated calls shared.
  Register data_call(int function, const std::vector<Register>& components);
  /// An arithmetic or function opcode (operand_count(op) of a, b, c are read).
  Register op(plan::OpCode op, Register a, Register b = 0, Register c = 0);

  Register add(Register a, Register b) { return op(plan::OpCode::Add, a, b); }
  Register subtract(Register a, Register b) { return op(plan::OpCode::Subtract, a, b); }
  Register multiply(Register a, Register b) { return op(plan::OpCode::Multiply, a, b); }
  Register divide(Register a, Register b) { return op(plan::OpCode::Divide, a, b); }
  Register negate(Register a) { return op(plan::OpCode::Negate, a); }

  /// Re-emits instruction `in` of another builder, with its operands already renamed.
  Register emit(plan::Instruction in);

  bool is_constant(Register reg, double* value = nullptr) const;
  const std::vector<plan::Instruction>& code() const { return code_; }
  int register_count() const { return static_cast<int>(code_.size()); }

 private:
  using Key = std::tuple<int, int, int, int, std::uint64_t, int, int, int, int>;
  Register append(const plan::Instruction& in);
  std::vector<plan::Instruction> code_;
  std::map<Key, Register> seen_;
};

}  // namespace seiche::expr
