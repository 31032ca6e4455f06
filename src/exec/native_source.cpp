/// \file
/// \brief Writes a pair stage's prepared code as a C++ function (native_source.hpp): the text of
/// an opcode, the functions' first lines, and the pair writer's tracing of the prepared code,
/// its pair loop and kernels (native_pair_writer.hpp; the hoist and the guards have files of
/// their own).
#include "native_source.hpp"

#include "native_operations.hpp"
#include "native_pair_writer.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "seiche/particles/kernel_definition.hpp"

namespace seiche::exec {

/// prefix followed by a number (v12, fi3, u7).
std::string numbered(const char* prefix, std::size_t number) {
  std::string name(prefix);
  name += std::to_string(number);
  return name;
}

std::optional<std::string> operation_text(plan::OpCode op, const std::vector<std::string>& o) {
  using plan::OpCode;
  const auto call = [&](const char* function) {
    std::string text = std::string(function) + "(" + o[0];
    for (std::size_t k = 1; k < o.size(); ++k) text += ", " + o[k];
    return text + ")";
  };
  const auto infix = [&](const char* symbol) { return o[0] + " " + symbol + " " + o[1]; };
  const auto truth = [&](const std::string& condition) {
    return "(" + condition + " ? 1.0 : 0.0)";
  };
  switch (op) {
    case OpCode::Add: return infix("+");
    case OpCode::Subtract: return infix("-");
    case OpCode::Multiply: return infix("*");
    case OpCode::Divide: return infix("/");
    case OpCode::Power: return call("std::pow");
    case OpCode::Negate: return "-" + o[0];
    case OpCode::Less: return truth(infix("<"));
    case OpCode::LessEqual: return truth(infix("<="));
    case OpCode::Greater: return truth(infix(">"));
    case OpCode::GreaterEqual: return truth(infix(">="));
    case OpCode::Equal: return truth(infix("=="));
    case OpCode::NotEqual: return truth(infix("!="));
    case OpCode::And: return truth(o[0] + " != 0 && " + o[1] + " != 0");
    case OpCode::Or: return truth(o[0] + " != 0 || " + o[1] + " != 0");
    case OpCode::Select: return "(" + o[0] + " != 0 ? " + o[1] + " : " + o[2] + ")";
    case OpCode::Minimum: return call("std::min");
    case OpCode::Maximum: return call("std::max");
    case OpCode::Abs: return call("S::abs");
    case OpCode::Sign: return call("S::sign");
    case OpCode::Rint: return call("S::rint");
    case OpCode::Sqrt: return call("std::sqrt");
    case OpCode::Exp: return call("std::exp");
    case OpCode::Log: return call("std::log");
    case OpCode::Log2: return call("S::log2");
    case OpCode::Log10: return call("std::log10");
    case OpCode::Sin: return call("std::sin");
    case OpCode::Cos: return call("std::cos");
    case OpCode::Tan: return call("std::tan");
    case OpCode::Asin: return call("std::asin");
    case OpCode::Acos: return call("std::acos");
    case OpCode::Atan: return call("std::atan");
    case OpCode::Sinh: return call("std::sinh");
    case OpCode::Cosh: return call("std::cosh");
    case OpCode::Tanh: return call("std::tanh");
    case OpCode::Asinh: return call("S::asinh");
    case OpCode::Acosh: return call("S::acosh");
    case OpCode::Atanh: return call("S::atanh");
    case OpCode::Atan2: return call("std::atan2");
    case OpCode::Minmod: return call("S::minmod");
    default: return std::nullopt;  // loads, kernels and data calls are written elsewhere
  }
}

std::string binding_prologue(const NativeBindings& bindings, const PreparedCode& prepared) {
  std::string text;
  for (std::size_t s = 0; s < bindings.fields.size(); ++s)
    text += "  const double* const " + numbered("f", s) + " = field[" + std::to_string(s) + "];\n";
  const auto uniform = [&](std::uint16_t reg) {
    text += "  const double " + numbered("u", reg) + " = uniform[" + std::to_string(reg) + "];\n";
  };
  for (const auto& [reg, value] : prepared.constants) uniform(reg);
  for (const auto& [reg, slot] : prepared.scalar_loads) uniform(reg);
  return text;
}

namespace native_pair {

std::optional<std::string> PairSourceWriter::write(const std::string& function_name) {
  for (const auto& [reg, value] : prepared_.constants) bind_uniform(reg);
  for (const auto& [reg, slot] : prepared_.scalar_loads) bind_uniform(reg);
  for (std::size_t k = 0; k < prepared_.block_code.size(); ++k)
    if (!trace(k)) return std::nullopt;
  for (std::uint16_t reg : prepared_.store_registers) {
    const int value = register_value_[reg];
    if (value < 0 || values_[value].segment < 0) return std::nullopt;  // a store of a uniform
    values_[value].array = true;
    stored_.push_back(value);
  }
  choose_hoisted();
  choose_guarded();
  return function_text(function_name) + hoist_text(function_name);
}

void PairSourceWriter::bind_uniform(std::uint16_t reg) {
  register_value_[reg] = add_value(numbered("u", reg), -1);
}

int PairSourceWriter::add_value(std::string name, int segment) {
  values_.push_back(Value{std::move(name), segment, false});
  return static_cast<int>(values_.size()) - 1;
}

int PairSourceWriter::field_slot(int field, int component) {
  const auto key = std::make_pair(field, component);
  const auto [at, added] = slots_.try_emplace(key, static_cast<int>(bindings_.fields.size()));
  if (added) bindings_.fields.push_back(key);
  return at->second;
}

int PairSourceWriter::field_at_i(int field, int component) {
  const int slot = field_slot(field, component);
  read_at_i_.emplace(slot);
  const int value = add_value(numbered("fi", static_cast<std::size_t>(slot)), -1);
  values_[value].of_i = true;
  return value;
}

Operand PairSourceWriter::operand(std::size_t k, int o) {
  const plan::Instruction& in = prepared_.block_code[k];
  const FusedOperands& fused = prepared_.fused[k];
  if (o < 2 && fused.source[o] == OperandSource::FieldAtI)
    return Operand{field_at_i(fused.field[o], fused.component[o]), {}};
  if (o < 2 && fused.source[o] == OperandSource::FieldAtJ) {
    const int slot = field_slot(fused.field[o], fused.component[o]);
    return Operand{-1, numbered("f", static_cast<std::size_t>(slot)) + "[j]", slot};
  }
  const std::uint16_t reg = o == 0 ? in.a : (o == 1 ? in.b : in.c);
  return Operand{register_value_[reg], {}, -1};
}

bool PairSourceWriter::trace(std::size_t k) {
  const plan::Instruction& in = prepared_.block_code[k];
  const FusedOperands& fused = prepared_.fused[k];
  Step step{k, segment_, {}, {}};
  const std::string name = numbered("v", k);
  if (fused.distance_dimension > 0) {
    const std::uint16_t component_reg[3] = {in.a, in.b, in.c};
    for (int c = 0; c < fused.distance_dimension; ++c) {
      field_at_i(fused.field[0], c);
      const int value = add_value(name + "_" + std::to_string(c), segment_);
      step.outputs.push_back(value);
      register_value_[component_reg[c]] = value;
    }
  } else if (in.op == OpCode::LoadField) {
    register_value_[in.dst] = field_at_i(in.field, in.component);
    return true;  // nothing to compute per pair
  } else if (in.op == OpCode::LoadId) {
    uses_id_ = true;
    register_value_[in.dst] = add_value("id_i", -1);
    values_[register_value_[in.dst]].of_i = true;
    return true;
  } else if (in.op == OpCode::Data1 || in.op == OpCode::Data2 || in.op == OpCode::Data3 ||
             in.op == OpCode::Constant || in.op == OpCode::LoadScalar) {
    return false;
  } else {
    if (in.op == OpCode::LoadFieldJ) field_slot(in.field, in.component);
    const int count = in.op == OpCode::LoadFieldJ ? 0 : plan::operand_count(in.op);
    for (int o = 0; o < count; ++o) {
      step.operands.push_back(operand(k, o));
      if (step.operands.back().value < 0 && step.operands.back().text.empty()) return false;
    }
  }
  const bool kernel = in.op == OpCode::KernelValue || in.op == OpCode::KernelGradientFactor;
  const bool call = kernel && !inlined(in.kernel);
  const int value = add_value(name, call ? segment_ + 1 : segment_);
  step.outputs.push_back(value);
  if (kernel && !call) inlined_kernels_.insert(in.kernel);
  if (call) {
    values_[value].array = true;  // the batch function writes the array
    kernel_outputs_.insert(value);
    if (!mark_kernel_inputs(step)) return false;
    ++segment_;
  }
  for (const Operand& used : step.operands)
    if (used.value >= 0 && values_[used.value].segment >= 0 &&
        values_[used.value].segment < step.segment)
      values_[used.value].array = true;
  register_value_[in.dst] = value;
  steps_.push_back(std::move(step));
  return true;
}

bool PairSourceWriter::mark_kernel_inputs(const Step& step) {
  const Operand& distance = step.operands[0];
  const Operand& radius = step.operands[1];
  if (distance.value < 0 || values_[distance.value].segment < 0) return false;
  values_[distance.value].array = true;
  if (radius.value < 0) return false;  // a radius gathered at j is not fused (prepared_code)
  if (values_[radius.value].segment >= 0) values_[radius.value].array = true;
  return true;
}

std::string PairSourceWriter::read(const Operand& operand, int segment) const {
  if (operand.value < 0) return operand.text;
  const Value& value = values_[operand.value];
  if (value.segment >= 0 && (value.segment < segment || is_kernel_output(operand.value)))
    return "A" + value.name + "[l]";
  return value.name;
}

std::string PairSourceWriter::function_text(const std::string& function_name) {
  function_name_ = function_name;
  std::ostringstream out;
  write_shapes(out);
  out << "extern \"C\" void " << function_name
      << "(const double* const* field, const double* uniform, const std::uint64_t* offsets,\n"
         "    const std::uint32_t* neighbours, const std::uint64_t* ids, double* const* sums,\n"
         "    const void* const* kernels, std::size_t begin, std::size_t end) {\n";
  out << binding_prologue(bindings_, prepared_);
  write_kernel_pointers(out);
  out << "  for (std::size_t i = begin; i < end; ++i) {\n";
  for (int slot : read_at_i_) out << "    const double fi" << slot << " = f" << slot << "[i];\n";
  if (uses_id_) out << "    const double id_i = static_cast<double>(ids[i]);\n";
  write_kernel_prologues(out);
  for (std::size_t s = 0; s < stored_.size(); ++s) out << "    double s" << s << " = 0.0;\n";
  out << "    const std::uint64_t last = offsets[i + 1];\n"
         "    for (std::uint64_t first = offsets[i]; first < last; first += "
      << kChunkLanes << ") {\n"
      << "      const int n = static_cast<int>(last - first < " << kChunkLanes
      << " ? last - first : " << kChunkLanes << ");\n"
      << "      const std::uint32_t* const nb = neighbours + first;\n";
  for (const Value& value : values_)
    if (value.array) out << "      double A" << value.name << "[" << kChunkLanes << "];\n";
  write_segments(out);
  for (std::size_t g = 0; g < guards_.size(); ++g) write_guarded_loop(g, out);
  out << "      for (int l = 0; l < n; ++l) {\n";
  for (std::size_t s = 0; s < stored_.size(); ++s)
    out << "        s" << s << " += A" << values_[stored_[s]].name << "[l];\n";
  out << "      }\n    }\n";
  for (std::size_t s = 0; s < stored_.size(); ++s)
    out << "    sums[" << s << "][i] = s" << s << ";\n";
  out << "  }\n}\n";
  return out.str();
}

bool PairSourceWriter::inlined(KernelId kernel) {
  return kernel_detail::kernel_entry(kernel).shape_source != nullptr;
}

bool PairSourceWriter::is_kernel_op(const Step& step) const {
  const OpCode op = prepared_.block_code[step.code_index].op;
  return op == OpCode::KernelValue || op == OpCode::KernelGradientFactor;
}

bool PairSourceWriter::is_called_kernel(const Step& step) const {
  return is_kernel_op(step) && !inlined(prepared_.block_code[step.code_index].kernel);
}

std::string PairSourceWriter::shape_namespace(KernelId kernel) const {
  return function_name_ + "_shape" + std::to_string(static_cast<int>(kernel));
}

void PairSourceWriter::write_shapes(std::ostringstream& out) const {
  for (KernelId kernel : inlined_kernels_)
    out << "namespace " << shape_namespace(kernel)
        << " {\nusing namespace seiche::kernel_detail;\n"
        << kernel_detail::kernel_entry(kernel).shape_source << "\n}\n";
}

void PairSourceWriter::write_kernel_prologues(std::ostringstream& out) const {
  for (const Step& step : steps_) {
    if (!is_kernel_op(step) || is_called_kernel(step) || step.operands[1].value < 0) continue;
    const Value& radius = values_[step.operands[1].value];
    if (radius.segment >= 0) continue;
    const plan::Instruction& in = prepared_.block_code[step.code_index];
    const std::string k = std::to_string(step.code_index);
    out << "    const double kinv" << k << " = 1.0 / " << radius.name << ";\n"
        << "    const double kscale" << k << " = " << kernel_factor(in, "kinv" + k) << ";\n";
  }
}

std::string PairSourceWriter::kernel_factor(const plan::Instruction& in, const std::string& inverse) const {
  const std::string shape = shape_namespace(in.kernel) + "::Shape::";
  const std::string d = std::to_string(dimension_);
  if (in.op == OpCode::KernelValue)
    return shape + "normalisation<" + d + ">() * seiche::kernel_detail::power<" + d + ">(" + inverse + ")";
  return "4.0 * " + shape + "normalisation<" + d + ">() * seiche::kernel_detail::power<" + d + " + 2>(" + inverse + ")";
}

void PairSourceWriter::write_inlined_kernel(const Step& step, std::ostringstream& body) const {
  const plan::Instruction& in = prepared_.block_code[step.code_index];
  const std::string shape = shape_namespace(in.kernel) + "::Shape::";
  const std::string d = std::to_string(dimension_);
  const std::string function =
      in.op == OpCode::KernelValue ? "value<" + d + ">" : "gradient_over_q<" + d + ">";
  const std::string k = std::to_string(step.code_index);
  const std::string r = read(step.operands[0], step.segment);
  const Operand& radius = step.operands[1];
  const std::string& name = values_[step.outputs[0]].name;
  if (values_[radius.value].segment < 0) {
    body << "        const double " << name << " = kscale" << k << " * " << shape << function
         << "(2.0 * " << r << " * kinv" << k << ");\n";
    return;
  }
  body << "        const double kinv" << k << " = 1.0 / " << read(radius, step.segment) << ";\n"
       << "        const double " << name << " = " << kernel_factor(in, "kinv" + k) << " * "
       << shape << function << "(2.0 * " << r << " * kinv" << k << ");\n";
}

void PairSourceWriter::write_kernel_pointers(std::ostringstream& out) {
  for (const Step& step : steps_) {
    if (!is_called_kernel(step)) continue;
    const plan::Instruction& in = prepared_.block_code[step.code_index];
    const bool at_radius = values_[step.operands[1].value].segment < 0;
    const std::size_t slot = bindings_.kernels.size();
    bindings_.kernels.push_back({in.kernel, in.op == OpCode::KernelGradientFactor, at_radius});
    out << "  const auto kernel" << slot << " = reinterpret_cast<"
        << (at_radius ? "AtRadius" : "PerPair") << ">(kernels[" << slot << "]);\n";
    kernel_slot_[step.code_index] = slot;
  }
}

void PairSourceWriter::write_segments(std::ostringstream& out) {
  std::size_t next = 0;
  for (int segment = 0; segment <= segment_; ++segment) {
    std::ostringstream body;
    bool reads_j = false;
    for (; next < steps_.size() && steps_[next].segment == segment && !is_called_kernel(steps_[next]);
         ++next)
      reads_j = write_step(steps_[next], body) || reads_j;
    if (!body.str().empty()) {
      out << "SEICHE_PAIR_SIMD\n      for (int l = 0; l < n; ++l) {\n";
      if (reads_j) out << "        const int j = static_cast<int>(nb[l]);\n";
      out << body.str() << "      }\n";
    }
    if (next < steps_.size() && is_called_kernel(steps_[next])) write_kernel_call(steps_[next++], out);
  }
}

bool PairSourceWriter::write_step(const Step& step, std::ostringstream& body) {
  const std::size_t index = static_cast<std::size_t>(&step - steps_.data());
  if (!pair_live_[index]) return false;
  if (guard_of_[index] >= 0)
    return guarded_select_.count(index) > 0 && write_unguarded_alternative(step, body);
  const plan::Instruction& in = prepared_.block_code[step.code_index];
  const FusedOperands& fused = prepared_.fused[step.code_index];
  bool reads_j = false;
  const auto hoisted = hoisted_slot_.find(step.outputs[0]);
  if (hoisted != hoisted_slot_.end()) {
    body << "        const double " << values_[step.outputs[0]].name << " = f" << hoisted->second
         << "[j];\n";
    reads_j = true;
  } else if (fused.distance_dimension > 0) {
    const Value& root = values_[step.outputs.back()];
    for (int c = 0; c < fused.distance_dimension; ++c) {
      const int slot = field_slot(fused.field[0], c);
      const std::string& component = values_[step.outputs[c]].name;
      body << "        const double " << component << " = fi" << slot << " - f" << slot
           << "[j];\n";
      if (c == 0)
        body << "        double " << root.name << "_s = " << component << " * " << component
             << ";\n";
      else
        body << "        " << root.name << "_s = " << root.name << "_s + " << component << " * "
             << component << ";\n";
    }
    body << "        const double " << root.name << " = std::sqrt(" << root.name << "_s);\n";
    reads_j = true;
  } else if (is_kernel_op(step)) {
    write_inlined_kernel(step, body);
    reads_j = reads_j || step.operands[0].value < 0 || step.operands[1].value < 0;
  } else {
    body << "        const double " << values_[step.outputs[0]].name << " = "
         << expression(step, [&](const Operand& used) { return read(used, step.segment); })
         << ";\n";
    reads_j = in.op == OpCode::LoadFieldJ;
    for (const Operand& used : step.operands) reads_j = reads_j || used.value < 0;
  }
  for (int value : step.outputs)
    if (values_[value].array && !is_kernel_output(value))
      body << "        A" << values_[value].name << "[l] = " << values_[value].name << ";\n";
  return reads_j;
}

void PairSourceWriter::write_kernel_call(const Step& step, std::ostringstream& out) {
  const std::size_t slot = kernel_slot_.at(step.code_index);
  const std::string radius = bindings_.kernels[slot].at_radius
                                 ? values_[step.operands[1].value].name
                                 : "A" + values_[step.operands[1].value].name;
  out << "      kernel" << slot << "(A" << values_[step.operands[0].value].name << ", " << radius
      << ", A" << values_[step.outputs[0]].name << ", n);\n";
}

}  // namespace native_pair

std::optional<std::string> native_pair_source(const PreparedCode& prepared, int dimension,
                                              const std::string& function_name,
                                              NativeBindings& bindings) {
  bindings = NativeBindings{};
  return native_pair::PairSourceWriter(prepared, dimension, bindings).write(function_name);
}

}  // namespace seiche::exec
