/// \file
/// \brief The pair writer's values of the neighbour alone, computed once per particle
/// (native_pair_writer.hpp).
///
/// A value that depends on the neighbour j alone (fields at j and uniforms: no distance, kernel,
/// field at i or id) is the same in every pair that j is in. The costly ones are computed once
/// per particle before the pass, by the function <name>_hoist over every particle of the store
/// (ghosts included), into arrays the pair loop reads at j: one gather instead of the gathers
/// of its fields, and no division or function call per pair. Its operations and operands are
/// the pair loop's, so the values are bitwise the same.
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "native_pair_writer.hpp"

namespace seiche::exec::native_pair {

bool PairSourceWriter::is_costly(OpCode op) {
  switch (op) {
    case OpCode::Add: case OpCode::Subtract: case OpCode::Multiply: case OpCode::Negate:
    case OpCode::Less: case OpCode::LessEqual: case OpCode::Greater:
    case OpCode::GreaterEqual: case OpCode::Equal: case OpCode::NotEqual: case OpCode::And:
    case OpCode::Or: case OpCode::Select: case OpCode::Minimum: case OpCode::Maximum:
    case OpCode::Abs: case OpCode::Sign: case OpCode::LoadFieldJ: return false;
    default: return true;  // a division, a root, a power or a function of libm
  }
}

bool PairSourceWriter::of_j_alone(std::size_t s) const {
  const Step& step = steps_[s];
  if (prepared_.fused[step.code_index].distance_dimension > 0 || is_kernel_op(step)) return false;
  for (const Operand& used : step.operands) {
    if (used.value < 0) continue;  // a field at j
    if (values_[used.value].segment < 0) {
      if (values_[used.value].of_i) return false;
      continue;  // a uniform
    }
    const int from = producer(used.value);
    if (from < 0 || !j_alone_[from]) return false;
  }
  return true;
}

bool PairSourceWriter::worth_hoisting(int value) const {
  std::vector<std::size_t> computed;  // the steps the value needs
  std::vector<int> pending{producer(value)};
  std::set<int> seen;
  while (!pending.empty()) {
    const int s = pending.back();
    pending.pop_back();
    if (s < 0 || !seen.insert(s).second) continue;
    computed.push_back(static_cast<std::size_t>(s));
    for (const Operand& used : steps_[s].operands)
      if (used.value >= 0) pending.push_back(producer(used.value));
  }
  return worth_moving(computed);
}

bool PairSourceWriter::worth_moving(const std::vector<std::size_t>& computed) const {
  std::set<int> slots;
  bool costly = false;
  for (std::size_t s : computed) {
    const plan::Instruction& in = prepared_.block_code[steps_[s].code_index];
    costly = costly || is_costly(in.op);
    if (in.op == OpCode::LoadFieldJ) slots.insert(load_slot(in));
    for (const Operand& used : steps_[s].operands)
      if (used.value < 0) slots.insert(used.slot);
  }
  return costly || slots.size() >= 2;
}

void PairSourceWriter::choose_hoisted() {
  const std::size_t count = steps_.size();
  producer_.assign(values_.size(), -1);
  for (std::size_t s = 0; s < count; ++s)
    for (int value : steps_[s].outputs) producer_[value] = static_cast<int>(s);
  j_alone_.assign(count, false);
  for (std::size_t s = 0; s < count; ++s) j_alone_[s] = of_j_alone(s);
  std::set<int> chosen;
  const auto consider = [&](int value) {
    const int from = producer(value);
    if (from >= 0 && j_alone_[from] && worth_hoisting(value)) chosen.insert(value);
  };
  for (std::size_t s = 0; s < count; ++s)
    if (!j_alone_[s])
      for (const Operand& used : steps_[s].operands) consider(used.value);
  for (int value : stored_) consider(value);
  for (int value : chosen) {  // in code order: values are numbered as they are made
    hoisted_slot_[value] = field_slot(kHoistedField, static_cast<int>(hoisted_.size()));
    hoisted_.push_back(value);
  }
  bindings_.hoisted = static_cast<int>(hoisted_.size());
  // The pair loop computes every step that is not of j alone, and what they read, except
  // through a hoisted value; the hoist function computes what the hoisted values read.
  pair_live_.assign(count, false);
  hoist_live_.assign(count, false);
  for (std::size_t s = 0; s < count; ++s) pair_live_[s] = !j_alone_[s];
  for (int value : stored_) pair_live_[producer(value)] = true;
  for (int value : hoisted_) hoist_live_[producer(value)] = true;
  for (std::size_t s = count; s-- > 0;) {
    const bool through = pair_live_[s] && hoisted_slot_.count(steps_[s].outputs[0]) == 0;
    for (const Operand& used : steps_[s].operands) {
      const int from = producer(used.value);
      if (from < 0) continue;
      if (through) pair_live_[from] = true;
      if (hoist_live_[s]) hoist_live_[from] = true;
    }
  }
}

std::string PairSourceWriter::hoist_text(const std::string& function_name) const {
  if (hoisted_.empty()) return {};
  std::ostringstream out;
  out << "extern \"C\" void " << function_name
      << "_hoist(const double* const* field, const double* uniform, const std::uint64_t*,\n"
         "    double* const* stores, std::size_t begin, std::size_t end) {\n";
  out << binding_prologue(bindings_, prepared_);
  out << "#pragma omp simd\n  for (std::size_t j = begin; j < end; ++j) {\n";
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    if (!hoist_live_[s]) continue;
    const auto plain = [&](const Operand& used) {
      return used.value < 0 ? used.text : values_[used.value].name;
    };
    out << "    const double " << values_[steps_[s].outputs[0]].name << " = "
        << expression(steps_[s], plain) << ";\n";
  }
  for (std::size_t m = 0; m < hoisted_.size(); ++m)
    out << "    stores[" << m << "][j] = " << values_[hoisted_[m]].name << ";\n";
  out << "  }\n}\n";
  return out.str();
}

}  // namespace seiche::exec::native_pair
