/// \file
/// \brief The pair writer's summands behind a guard (native_pair_writer.hpp).
///
/// A stored value `c ? a : b` whose a takes work of its own (a costly operation, or fields of
/// two or more slots at j, that nothing else needs) is a guarded summand. The pair loop writes
/// b in every lane and computes c; then a second loop, over the lanes where c holds, computes
/// a and the select there. Where c fails the select is b, so every lane holds what the pair
/// loop would have computed, bitwise, and a costs nothing there. (The lake model's repulsion
/// acts within half a spacing: a few pairs in a hundred.)
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "native_pair_writer.hpp"

namespace seiche::exec::native_pair {

std::vector<bool> PairSourceWriter::reached_from(const std::vector<std::size_t>& roots) const {
  std::vector<bool> reached(steps_.size(), false);
  std::vector<std::size_t> pending = roots;
  while (!pending.empty()) {
    const std::size_t s = pending.back();
    pending.pop_back();
    if (reached[s]) continue;
    reached[s] = true;
    if (hoisted_slot_.count(steps_[s].outputs[0]) > 0) continue;
    for (const Operand& used : steps_[s].operands)
      if (producer(used.value) >= 0) pending.push_back(static_cast<std::size_t>(producer(used.value)));
  }
  return reached;
}

bool PairSourceWriter::guardable(std::size_t s) const {
  return prepared_.fused[steps_[s].code_index].distance_dimension == 0 &&
         !is_kernel_op(steps_[s]);
}

void PairSourceWriter::choose_guarded() {
  const std::size_t count = steps_.size();
  guard_of_.assign(count, -1);
  std::map<int, std::vector<std::size_t>> selects_of;  // condition value -> select steps
  for (int value : stored_) {
    const int s = producer(value);
    if (s < 0 || !pair_live_[s] || hoisted_slot_.count(value) > 0) continue;
    const Step& step = steps_[s];
    if (prepared_.block_code[step.code_index].op != OpCode::Select) continue;
    if (producer(step.operands[0].value) < 0 || producer(step.operands[1].value) < 0) continue;
    selects_of[step.operands[0].value].push_back(static_cast<std::size_t>(s));
  }
  for (const auto& [condition, selects] : selects_of) choose_guard(condition, selects);
}

void PairSourceWriter::choose_guard(int condition, const std::vector<std::size_t>& selects) {
  std::vector<std::size_t> alternatives;
  for (std::size_t s : selects)
    alternatives.push_back(static_cast<std::size_t>(producer(steps_[s].operands[1].value)));
  const std::vector<bool> cone = reached_from(alternatives);
  // What the rest of the code needs: every step it computes outside the cone (the pair loop
  // and the loops of the guards chosen before), the condition and the selects' other
  // alternatives.
  std::vector<std::size_t> others;
  for (std::size_t s = 0; s < steps_.size(); ++s)
    if (pair_live_[s] && !cone[s] && std::find(selects.begin(), selects.end(), s) == selects.end())
      others.push_back(s);
  others.push_back(static_cast<std::size_t>(producer(condition)));  // the lanes are chosen by it
  for (std::size_t s : selects)  // b, written by the pair loop
    if (producer(steps_[s].operands[2].value) >= 0)
      others.push_back(static_cast<std::size_t>(producer(steps_[s].operands[2].value)));
  const std::vector<bool> elsewhere = reached_from(others);
  Guard guard{condition, {}};
  std::vector<std::size_t> computed;  // what the guard saves: its steps but the selects and reads
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    const bool select = std::find(selects.begin(), selects.end(), s) != selects.end();
    if (!select && (!cone[s] || elsewhere[s] || !pair_live_[s])) continue;
    if (select && elsewhere[s]) return;  // another step reads the select itself
    if (!guardable(s)) return;
    guard.steps.push_back(s);
    if (!select && hoisted_slot_.count(steps_[s].outputs[0]) == 0) computed.push_back(s);
  }
  if (!worth_moving(computed)) return;
  const int g = static_cast<int>(guards_.size());
  for (std::size_t s : guard.steps) {
    guard_of_[s] = g;
    for (const Operand& used : steps_[s].operands)  // read in the guarded loop from arrays
      if (used.value >= 0 && values_[used.value].segment >= 0 &&
          (producer(used.value) < 0 || guard_of_[producer(used.value)] != g))
        values_[used.value].array = true;
  }
  std::stable_partition(guard.steps.begin(), guard.steps.end(), [&](std::size_t s) {
    return std::find(selects.begin(), selects.end(), s) == selects.end();
  });
  values_[condition].array = true;
  guarded_select_.insert(selects.begin(), selects.end());
  guards_.push_back(std::move(guard));
  bindings_.guarded += static_cast<int>(selects.size());
}

bool PairSourceWriter::write_unguarded_alternative(const Step& step, std::ostringstream& body) {
  const Operand& otherwise = step.operands[2];
  body << "        A" << values_[step.outputs[0]].name << "[l] = " << read(otherwise, step.segment)
       << ";\n";
  return otherwise.value < 0;
}

void PairSourceWriter::write_guarded_loop(std::size_t g, std::ostringstream& out) const {
  const Guard& guard = guards_[g];
  const std::string lanes = "guarded" + std::to_string(g);
  const std::string& condition = values_[guard.condition].name;
  out << "      int " << lanes << "[" << kChunkLanes << "];\n"
      << "      int " << lanes << "_count = 0;\n"
      << "      for (int l = 0; l < n; ++l) {\n"
      << "        " << lanes << "[" << lanes << "_count] = l;\n"
      << "        " << lanes << "_count += A" << condition << "[l] != 0 ? 1 : 0;\n"
      << "      }\n"
      << "SEICHE_PAIR_SIMD\n      for (int k = 0; k < " << lanes << "_count; ++k) {\n"
      << "        const int l = " << lanes << "[k];\n"
      << "        const int j = static_cast<int>(nb[l]);\n";
  const auto text_of = [&](const Operand& used) {
    if (used.value < 0) return used.text;
    const Value& value = values_[used.value];
    const int from = producer(used.value);
    if (value.segment < 0 || (from >= 0 && guard_of_[from] == static_cast<int>(g)))
      return value.name;
    return "A" + value.name + "[l]";
  };
  for (std::size_t s : guard.steps) {
    const Step& step = steps_[s];
    const std::string& name = values_[step.outputs[0]].name;
    const auto hoisted = hoisted_slot_.find(step.outputs[0]);
    if (hoisted != hoisted_slot_.end())
      out << "        const double " << name << " = f" << hoisted->second << "[j];\n";
    else
      out << "        const double " << name << " = " << expression(step, text_of) << ";\n";
    if (values_[step.outputs[0]].array) out << "        A" << name << "[l] = " << name << ";\n";
  }
  out << "      }\n";
}

}  // namespace seiche::exec::native_pair
