/// \file
/// \brief Register renumbering by liveness (a linear scan over straight-line code) and the
/// hoisting of uniform values out of the block loop.
#include "prepared_code.hpp"

#include <algorithm>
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
    case OpCode::Data2:
      return 2;
    case OpCode::Select:
    case OpCode::Data3:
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

/// The pair distances of a pair stage's code (prepared_code.hpp, PairDistance): each is keyed by
/// the first of its component differences, where the fused instruction takes their place.
struct PairDistance {
  int dimension = 0;
  int field = -1;           ///< the position field
  int component_value[3] = {-1, -1, -1};  ///< the values r_c = x_i.c - x_j.c
  int root = -1;            ///< the value |r| (the Sqrt)
  std::vector<int> chain;   ///< the squares and sums in between, absorbed
};

/// If value `v` is x_i.c - x_j.c of one field (loads of the same field and component at i and
/// j), that component, with the field in `field`; else -1.
int difference_component(const std::vector<plan::Instruction>& code,
                         const std::vector<std::array<int, 3>>& read_value, int v, int& field) {
  if (code[v].op != plan::OpCode::Subtract) return -1;
  const plan::Instruction& at_i = code[read_value[v][0]];
  const plan::Instruction& at_j = code[read_value[v][1]];
  if (at_i.op != plan::OpCode::LoadField || at_j.op != plan::OpCode::LoadFieldJ ||
      at_i.field != at_j.field || at_i.component != at_j.component)
    return -1;
  field = at_i.field;
  return at_i.component;
}

/// Matches |r| = sqrt(sum of r_c * r_c) at the Sqrt `root`: the sum's terms are the squares of
/// the component differences of one position field, each component once, added in any order and
/// grouping (the match reads the plan's meaning, not the lowering's instruction order), with every
/// square and partial sum read only by the sum.
bool match_pair_distance(const std::vector<plan::Instruction>& code,
                         const std::vector<std::array<int, 3>>& read_value,
                         const std::vector<int>& read_count, const std::vector<int>& last_use,
                         int root, PairDistance& out) {
  if (code[root].op != plan::OpCode::Sqrt) return false;
  const auto private_value = [&](int v) { return read_count[v] == 1 && last_use[v] != kLiveToEnd; };
  PairDistance found;
  std::vector<int> terms, pending = {read_value[root][0]};
  while (!pending.empty()) {
    const int v = pending.back();
    pending.pop_back();
    if (code[v].op != plan::OpCode::Add) {
      terms.push_back(v);
      if (terms.size() > 3) return false;
      continue;
    }
    if (!private_value(v)) return false;
    found.chain.push_back(v);
    pending.push_back(read_value[v][0]);
    pending.push_back(read_value[v][1]);
  }
  found.dimension = static_cast<int>(terms.size());
  for (const int square : terms) {
    if (code[square].op != plan::OpCode::Multiply || read_value[square][0] != read_value[square][1])
      return false;
    if (!private_value(square)) return false;  // the square is read by the sum alone
    int field = -1;
    const int c = difference_component(code, read_value, read_value[square][0], field);
    if (c < 0 || c >= found.dimension || found.component_value[c] >= 0) return false;
    if (found.field >= 0 && field != found.field) return false;
    found.field = field;
    found.component_value[c] = read_value[square][0];
    found.chain.push_back(square);
  }
  found.root = root;
  out = found;
  return true;
}

}  // namespace

namespace {

bool is_kernel(plan::OpCode op) {
  return op == plan::OpCode::KernelValue || op == plan::OpCode::KernelGradientFactor;
}

/// Where each value (named by the index of the instruction that writes it) comes from and goes.
struct ValueFlow {
  std::vector<std::array<int, 3>> read_value;  ///< per instruction: the values of its operands
  std::vector<int> last_use;                   ///< per value: its last reader (kLiveToEnd: stored)
  std::vector<int> read_count;                 ///< per value: how many operand slots read it
  std::vector<int> radius_read_count;          ///< per value: how many kernel ops read it as R
  std::vector<int> final_values;               ///< the stored (or reduced) values
  bool reduces = false;                        ///< a Reduction or Scalar stage
};

/// Every write starts a value; finds each value's readers. Throws std::logic_error when a
/// register is read before any instruction writes it.
ValueFlow trace_values(const plan::Stage& stage) {
  const std::vector<plan::Instruction>& code = stage.code;
  ValueFlow flow;
  std::vector<int> current(static_cast<std::size_t>(stage.register_count), -1);
  flow.last_use.assign(code.size(), -1);
  flow.read_value.assign(code.size(), {-1, -1, -1});
  const auto value_of = [&](int reg) {
    if (reg >= static_cast<int>(current.size()) || current[reg] < 0)
      throw std::logic_error("plan stage '" + stage.description + "' reads register " +
                             std::to_string(reg) + " before writing it");
    return current[reg];
  };
  for (std::size_t k = 0; k < code.size(); ++k) {
    const plan::Instruction& in = code[k];
    for (int o = 0; o < operand_count_of(in.op); ++o) {
      const int value = value_of(*operand_slot(const_cast<plan::Instruction&>(in), o));
      flow.read_value[k][o] = value;
      flow.last_use[value] = static_cast<int>(k);
    }
    current[in.dst] = static_cast<int>(k);
  }
  flow.reduces =
      stage.kind == plan::Stage::Kind::Reduction || stage.kind == plan::Stage::Kind::Scalar;
  if (flow.reduces)
    flow.final_values.push_back(value_of(stage.reduction_register));
  else
    for (const plan::Store& store : stage.stores) flow.final_values.push_back(value_of(store.reg));
  for (int value : flow.final_values) flow.last_use[value] = kLiveToEnd;
  flow.read_count.assign(code.size(), 0);
  flow.radius_read_count.assign(code.size(), 0);
  for (std::size_t k = 0; k < code.size(); ++k) {
    for (int o = 0; o < operand_count_of(code[k].op); ++o) ++flow.read_count[flow.read_value[k][o]];
    if (is_kernel(code[k].op)) ++flow.radius_read_count[flow.read_value[k][1]];
  }
  return flow;
}

/// The superinstructions of a pair stage: field operands folded into their reader, pair distances
/// fused into one instruction; `absorbed` marks the instructions that are no longer emitted.
struct Fusion {
  std::vector<FusedOperands> fused;      ///< per instruction
  std::vector<bool> absorbed;            ///< per instruction
  std::map<int, PairDistance> distance_at;  ///< by the index where the fused distance is emitted
};

/// A field load read exactly once, by a binary arithmetic op, is absorbed into it; so is a support
/// radius loaded at i that only kernel ops read (W and gradW of a stage often share it): each
/// kernel then runs per particle i with one radius, 1/R computed once per particle.
void fuse_field_operands(const std::vector<plan::Instruction>& code, const ValueFlow& flow,
                         Fusion& fusion) {
  for (std::size_t k = 0; k < code.size(); ++k) {
    const plan::OpCode op = code[k].op;
    const bool kernel = is_kernel(op);
    if (op != plan::OpCode::Add && op != plan::OpCode::Subtract && op != plan::OpCode::Multiply &&
        op != plan::OpCode::Divide && !kernel)
      continue;
    for (int o = kernel ? 1 : 0; o < 2; ++o) {
      const int value = flow.read_value[k][o];
      const plan::Instruction& load = code[value];
      const bool field_load =
          load.op == plan::OpCode::LoadField || (load.op == plan::OpCode::LoadFieldJ && !kernel);
      const int readers_allowed = kernel ? flow.radius_read_count[value] : 1;
      if (!field_load || flow.read_count[value] != readers_allowed ||
          flow.last_use[value] == kLiveToEnd)
        continue;
      fusion.fused[k].source[o] =
          load.op == plan::OpCode::LoadField ? OperandSource::FieldAtI : OperandSource::FieldAtJ;
      fusion.fused[k].field[o] = load.field;
      fusion.fused[k].component[o] = load.component;
      fusion.absorbed[value] = true;
    }
  }
}

/// Pair distances (prepared_code.hpp): the chain from the component differences to the Sqrt
/// becomes one instruction at the first difference.
void fuse_pair_distances(const std::vector<plan::Instruction>& code, const ValueFlow& flow,
                         Fusion& fusion) {
  const int count = static_cast<int>(code.size());
  for (int k = 0; k < count; ++k) {
    PairDistance distance;
    if (!match_pair_distance(code, flow.read_value, flow.read_count, flow.last_use, k, distance))
      continue;
    // A difference already taken by another distance stays with it (only distances absorb a
    // Subtract).
    bool taken = false;
    for (int c = 0; c < distance.dimension; ++c)
      taken = taken || fusion.absorbed[distance.component_value[c]];
    if (taken) continue;
    int first = k;
    for (int c = 0; c < distance.dimension; ++c) {
      first = std::min(first, distance.component_value[c]);
      fusion.absorbed[distance.component_value[c]] = true;
    }
    for (int v : distance.chain) fusion.absorbed[v] = true;
    fusion.absorbed[k] = true;
    fusion.distance_at.emplace(first, distance);
  }
}

/// Block registers for the values, reused as soon as a value dies (a linear scan), and the code
/// emitted with them.
class RegisterAllocation {
 public:
  RegisterAllocation(const std::vector<plan::Instruction>& code, const ValueFlow& flow,
                     const Fusion& fusion)
      : code_(code), flow_(flow), fusion_(fusion), physical_(code.size(), -1) {
    find_live_last_use();
  }

  PreparedCode run() {
    assign_uniform_registers();
    for (int k = 0; k < static_cast<int>(code_.size()); ++k) {
      if (const auto at = fusion_.distance_at.find(k); at != fusion_.distance_at.end())
        emit_distance(at->second);
      if (!is_uniform(code_[k].op) && !fusion_.absorbed[k]) emit(k);
    }
    if (flow_.reduces)
      prepared_.reduction_register = static_cast<std::uint16_t>(physical_[flow_.final_values[0]]);
    else
      for (int value : flow_.final_values)
        prepared_.store_registers.push_back(static_cast<std::uint16_t>(physical_[value]));
    return std::move(prepared_);
  }

 private:
  bool from_register(int k, int o) const {
    return o >= 2 || fusion_.fused[k].source[o] == OperandSource::Register;
  }

  /// The last reader of each value among the instructions that are emitted (a fused field operand
  /// is no register read; a fused distance reads no register at all).
  void find_live_last_use() {
    live_last_use_.assign(code_.size(), -1);
    for (int k = 0; k < static_cast<int>(code_.size()); ++k) {
      if (is_uniform(code_[k].op) || fusion_.absorbed[k]) continue;
      for (int o = 0; o < operand_count_of(code_[k].op); ++o)
        if (from_register(k, o)) live_last_use_[flow_.read_value[k][o]] = k;
    }
    for (int value : flow_.final_values) live_last_use_[value] = kLiveToEnd;
  }

  std::uint16_t allocate() {
    if (!free_registers_.empty()) {
      const std::uint16_t reg = free_registers_.back();
      free_registers_.pop_back();
      return reg;
    }
    return static_cast<std::uint16_t>(prepared_.register_count++);
  }

  /// Uniform values keep their register for the whole stage; equal constants share one.
  void assign_uniform_registers() {
    std::map<std::uint64_t, std::uint16_t> constant_register;
    std::map<int, std::uint16_t> scalar_register;
    for (std::size_t k = 0; k < code_.size(); ++k) {
      const plan::Instruction& in = code_[k];
      if (in.op == plan::OpCode::Constant) {
        const auto [at, added] =
            constant_register.try_emplace(std::bit_cast<std::uint64_t>(in.value), 0);
        if (added) at->second = allocate(), prepared_.constants.emplace_back(at->second, in.value);
        physical_[k] = at->second;
      } else if (in.op == plan::OpCode::LoadScalar) {
        const auto [at, added] = scalar_register.try_emplace(in.slot, 0);
        if (added) at->second = allocate(), prepared_.scalar_loads.emplace_back(at->second, in.slot);
        physical_[k] = at->second;
      }
    }
  }

  void emit_distance(const PairDistance& distance) {
    plan::Instruction in = code_[distance.root];
    std::uint16_t* component_slot[3] = {&in.a, &in.b, &in.c};
    std::vector<int> outputs(distance.component_value, distance.component_value + distance.dimension);
    outputs.push_back(distance.root);
    for (int v : outputs) physical_[v] = allocate();
    for (int c = 0; c < distance.dimension; ++c)
      *component_slot[c] = static_cast<std::uint16_t>(physical_[distance.component_value[c]]);
    in.dst = static_cast<std::uint16_t>(physical_[distance.root]);
    FusedOperands operands;
    operands.distance_dimension = distance.dimension;
    operands.field[0] = distance.field;
    prepared_.block_code.push_back(in);
    prepared_.fused.push_back(operands);
    for (int v : outputs)
      if (live_last_use_[v] < 0) free_registers_.push_back(static_cast<std::uint16_t>(physical_[v]));
  }

  void emit(int k) {
    plan::Instruction in = code_[k];
    const int operands = operand_count_of(in.op);
    const auto& read_value = flow_.read_value;
    for (int o = 0; o < operands; ++o)
      if (from_register(k, o))
        *operand_slot(in, o) = static_cast<std::uint16_t>(physical_[read_value[k][o]]);
    // Operands whose value dies here free their register first, so dst may take one of them
    // (every block loop allows dst to alias an operand).
    for (int o = 0; o < operands; ++o) {
      if (!from_register(k, o)) continue;
      const int value = read_value[k][o];
      const bool repeated =
          (o > 0 && read_value[k][0] == value) || (o > 1 && read_value[k][1] == value);
      if (live_last_use_[value] == k && !is_uniform(code_[value].op) && !repeated)
        free_registers_.push_back(static_cast<std::uint16_t>(physical_[value]));
    }
    physical_[k] = allocate();
    in.dst = static_cast<std::uint16_t>(physical_[k]);
    prepared_.block_code.push_back(in);
    prepared_.fused.push_back(fusion_.fused[k]);
    prepared_.calls_data = prepared_.calls_data || in.op == plan::OpCode::Data1 ||
                           in.op == plan::OpCode::Data2 || in.op == plan::OpCode::Data3;
    if (live_last_use_[k] < 0)
      free_registers_.push_back(in.dst);  // a dead value: its register is free again
  }

  const std::vector<plan::Instruction>& code_;
  const ValueFlow& flow_;
  const Fusion& fusion_;
  std::vector<int> physical_;       ///< per value: its block register
  std::vector<int> live_last_use_;  ///< per value: its last emitted reader
  std::vector<std::uint16_t> free_registers_;
  PreparedCode prepared_;
};

}  // namespace

PreparedCode prepare_code(const plan::Stage& stage) {
  const ValueFlow flow = trace_values(stage);
  Fusion fusion;
  fusion.fused.resize(stage.code.size());
  fusion.absorbed.assign(stage.code.size(), false);
  if (stage.kind == plan::Stage::Kind::Pair) {
    fuse_field_operands(stage.code, flow, fusion);
    fuse_pair_distances(stage.code, flow, fusion);
  }
  return RegisterAllocation(stage.code, flow, fusion).run();
}

}  // namespace seiche::exec
