/// \file
/// \brief Register renumbering by liveness (a linear scan over straight-line code) and the
/// hoisting of uniform values out of the block loop.
#include "prepared_code.hpp"

#include <array>
#include <bit>
#include <limits>
#include <map>
#include <stdexcept>

namespace seiche::exec {

int operand_count_of(plan::OpCode op) {
  using plan::OpCode;
  switch (op) {
    case OpCode::Constant:
    case OpCode::LoadField:
    case OpCode::LoadFieldJ:
    case OpCode::LoadId:
    case OpCode::LoadScalar:
      return 0;
    case OpCode::KernelValue:
    case OpCode::KernelGradientFactor:
    case OpCode::Add:
    case OpCode::Subtract:
    case OpCode::Multiply:
    case OpCode::Divide:
    case OpCode::Power:
    case OpCode::Less:
    case OpCode::LessEqual:
    case OpCode::Greater:
    case OpCode::GreaterEqual:
    case OpCode::Equal:
    case OpCode::NotEqual:
    case OpCode::And:
    case OpCode::Or:
    case OpCode::Minimum:
    case OpCode::Maximum:
    case OpCode::Atan2:
    case OpCode::Minmod:
      return 2;
    case OpCode::Select:
      return 3;
    default:
      return 1;
  }
}

namespace {

constexpr int kLiveToEnd = std::numeric_limits<int>::max();

bool is_uniform(plan::OpCode op) {
  return op == plan::OpCode::Constant || op == plan::OpCode::LoadScalar;
}

std::uint16_t* operand_slot(plan::Instruction& in, int k) {
  return k == 0 ? &in.a : (k == 1 ? &in.b : &in.c);
}

}  // namespace

PreparedCode prepare_code(const plan::Stage& stage) {
  const std::vector<plan::Instruction>& code = stage.code;
  const int count = static_cast<int>(code.size());
  // Every write starts a value (named by its instruction index); find each value's last reader.
  std::vector<int> current(static_cast<std::size_t>(stage.register_count), -1);
  std::vector<int> last_use(code.size(), -1);
  std::vector<std::array<int, 3>> read_value(code.size(), {-1, -1, -1});
  const auto value_of = [&](int reg) {
    if (reg >= static_cast<int>(current.size()) || current[reg] < 0)
      throw std::logic_error("plan stage '" + stage.description + "' reads register " +
                             std::to_string(reg) + " before writing it");
    return current[reg];
  };
  for (int k = 0; k < count; ++k) {
    const plan::Instruction& in = code[k];
    for (int o = 0; o < operand_count_of(in.op); ++o) {
      const int value = value_of(*operand_slot(const_cast<plan::Instruction&>(in), o));
      read_value[k][o] = value;
      last_use[value] = k;
    }
    current[in.dst] = k;
  }
  std::vector<int> final_values;
  const bool reduces =
      stage.kind == plan::Stage::Kind::Reduction || stage.kind == plan::Stage::Kind::Scalar;
  if (reduces)
    final_values.push_back(value_of(stage.reduction_register));
  else
    for (const plan::Store& store : stage.stores) final_values.push_back(value_of(store.reg));
  for (int value : final_values) last_use[value] = kLiveToEnd;

  // Superinstructions (pair stages): a field load read exactly once, by a binary arithmetic op,
  // is absorbed into it; so is a support radius loaded at i that only kernel ops read (W and gradW
  // of a stage often share it): each kernel then runs per particle i with one radius, 1/R computed
  // once per particle.
  const auto is_kernel = [](plan::OpCode op) {
    return op == plan::OpCode::KernelValue || op == plan::OpCode::KernelGradientFactor;
  };
  std::vector<int> read_count(code.size(), 0), radius_read_count(code.size(), 0);
  for (int k = 0; k < count; ++k) {
    for (int o = 0; o < operand_count_of(code[k].op); ++o) ++read_count[read_value[k][o]];
    if (is_kernel(code[k].op)) ++radius_read_count[read_value[k][1]];
  }
  std::vector<FusedOperands> fused(code.size());
  std::vector<bool> absorbed(code.size(), false);
  if (stage.kind == plan::Stage::Kind::Pair) {
    for (int k = 0; k < count; ++k) {
      const plan::OpCode op = code[k].op;
      const bool kernel = is_kernel(op);
      if (op != plan::OpCode::Add && op != plan::OpCode::Subtract && op != plan::OpCode::Multiply &&
          op != plan::OpCode::Divide && !kernel)
        continue;
      for (int o = kernel ? 1 : 0; o < 2; ++o) {
        const int value = read_value[k][o];
        const plan::Instruction& load = code[value];
        const bool field_load =
            load.op == plan::OpCode::LoadField || (load.op == plan::OpCode::LoadFieldJ && !kernel);
        const int readers_allowed = kernel ? radius_read_count[value] : 1;
        if (!field_load || read_count[value] != readers_allowed || last_use[value] == kLiveToEnd)
          continue;
        fused[k].source[o] =
            load.op == plan::OpCode::LoadField ? OperandSource::FieldAtI : OperandSource::FieldAtJ;
        fused[k].field[o] = load.field;
        fused[k].component[o] = load.component;
        absorbed[value] = true;
      }
    }
  }

  PreparedCode prepared;
  std::vector<int> physical(code.size(), -1);
  std::vector<std::uint16_t> free_registers;
  const auto allocate = [&]() -> std::uint16_t {
    if (!free_registers.empty()) {
      const std::uint16_t reg = free_registers.back();
      free_registers.pop_back();
      return reg;
    }
    return static_cast<std::uint16_t>(prepared.register_count++);
  };
  // Uniform values keep their register for the whole stage; equal constants share one.
  std::map<std::uint64_t, std::uint16_t> constant_register;
  std::map<int, std::uint16_t> scalar_register;
  for (int k = 0; k < count; ++k) {
    const plan::Instruction& in = code[k];
    if (in.op == plan::OpCode::Constant) {
      const auto [at, added] =
          constant_register.try_emplace(std::bit_cast<std::uint64_t>(in.value), 0);
      if (added) at->second = allocate(), prepared.constants.emplace_back(at->second, in.value);
      physical[k] = at->second;
    } else if (in.op == plan::OpCode::LoadScalar) {
      const auto [at, added] = scalar_register.try_emplace(in.slot, 0);
      if (added) at->second = allocate(), prepared.scalar_loads.emplace_back(at->second, in.slot);
      physical[k] = at->second;
    }
  }
  for (int k = 0; k < count; ++k) {
    plan::Instruction in = code[k];
    if (is_uniform(in.op) || absorbed[k]) continue;
    const int operands = operand_count_of(in.op);
    const auto from_register = [&](int o) {
      return o >= 2 || fused[k].source[o] == OperandSource::Register;
    };
    for (int o = 0; o < operands; ++o)
      if (from_register(o))
        *operand_slot(in, o) = static_cast<std::uint16_t>(physical[read_value[k][o]]);
    // Operands whose value dies here free their register first, so dst may take one of them
    // (every block loop allows dst to alias an operand).
    for (int o = 0; o < operands; ++o) {
      if (!from_register(o)) continue;
      const int value = read_value[k][o];
      const bool repeated =
          (o > 0 && read_value[k][0] == value) || (o > 1 && read_value[k][1] == value);
      if (last_use[value] == k && !is_uniform(code[value].op) && !repeated)
        free_registers.push_back(static_cast<std::uint16_t>(physical[value]));
    }
    physical[k] = allocate();
    in.dst = static_cast<std::uint16_t>(physical[k]);
    prepared.block_code.push_back(in);
    prepared.fused.push_back(fused[k]);
    if (last_use[k] < 0)
      free_registers.push_back(in.dst);  // a dead value: its register is free again
  }
  if (reduces)
    prepared.reduction_register = static_cast<std::uint16_t>(physical[final_values[0]]);
  else
    for (int value : final_values)
      prepared.store_registers.push_back(static_cast<std::uint16_t>(physical[value]));
  return prepared;
}

}  // namespace seiche::exec
