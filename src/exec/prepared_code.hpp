#pragma once
/// \file
/// \brief A stage's code as the block loops run it: registers renumbered so that only values
/// alive at the same time occupy distinct block registers (a working set that stays in L1 cache),
/// and the uniform values (Constant, LoadScalar) taken out of the block loop: they fill their
/// registers once per thread and stage instead of once per block.
#include <cstdint>
#include <vector>

#include "seiche/expr/plan.hpp"

namespace seiche::exec {

/// Pair stages: a load read once by an Add, Subtract, Multiply or Divide is folded into that
/// instruction, which then reads the field at i or at j itself (a superinstruction: one pass over
/// the block instead of three); a support radius loaded at i and read once by a kernel op is
/// folded into the kernel op (operand b), which then runs particle by particle with one radius.
/// Where an operand comes from.
enum class OperandSource : std::uint8_t { Register, FieldAtI, FieldAtJ };

struct FusedOperands {
  OperandSource source[2] = {OperandSource::Register, OperandSource::Register};  ///< a, b
  int field[2] = {-1, -1};  ///< plan field of a field operand
  int component[2] = {0, 0};
  /// Pair stages: > 0 when the instruction is a pair distance of this many dimensions (see
  /// PairDistance below): field[0] is the position field, dst receives |x_i - x_j| and a, b, c
  /// the components x_i - x_j.
  int distance_dimension = 0;
  bool any() const {
    return source[0] != OperandSource::Register || source[1] != OperandSource::Register;
  }
};

/// Pair stages: the pair distance. The lowering writes |r_ij| as
///   r_c = x_i.c - x_j.c (c < d),  s = r_0 * r_0 (+ r_1 * r_1 (+ r_2 * r_2)),  |r| = sqrt(s):
/// 3d + 1 block loops (each a pass over the block's registers). prepare_code turns that chain into
/// one instruction that computes r_c and |r| in one loop over the lanes. It matches the meaning,
/// sqrt of the sum of the d squares of one position field's component differences, whatever the
/// order and grouping of the sum in the plan, and computes the sum in component order as above
/// (pair_stage.cpp is compiled with -ffp-contract=off: bitwise the values of the lowering's
/// chain; a 3D plan that groups the sum otherwise may differ from its own chain in the last bit).
/// The r_c stay available in registers to the rest of the code (e.g. grad W = F r_ij).

struct PreparedCode {
  std::vector<plan::Instruction> block_code;  ///< per block, registers renumbered
  std::vector<FusedOperands> fused;           ///< parallel to block_code
  /// Registers filled once before the block loop: (register, value) for constants,
  /// (register, slot) for scalar loads.
  std::vector<std::pair<std::uint16_t, double>> constants;
  std::vector<std::pair<std::uint16_t, int>> scalar_loads;
  std::vector<std::uint16_t> store_registers;  ///< stage.stores[k].reg, renumbered
  std::uint16_t reduction_register = 0;        ///< renumbered
  int register_count = 0;
  bool calls_data = false;  ///< a Data1-3 instruction (a raster, the fetch) is in block_code
};

/// Renumbers and splits the code of `stage` (checked by check_stage). Throws std::logic_error when
/// a register is read before any instruction writes it.
PreparedCode prepare_code(const plan::Stage& stage);

/// Number of register operands an opcode reads (0 to 3).
int operand_count_of(plan::OpCode op);

}  // namespace seiche::exec
