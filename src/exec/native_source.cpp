/// \file
/// \brief Writes a pair stage's prepared code as a C++ function (native_source.hpp).
///
/// The prepared code reuses registers; the writer gives every value it computes a name of its own
/// (v<k> for the k-th instruction), so the function is straight-line code the C++ compiler keeps in
/// registers. The code is cut into segments at each called kernel (one without its shape's text;
/// the others are written inline); a value read in a later segment than its own, a called
/// kernel's distance and per-pair radius, and every stored value are also written to an array of
/// the chunk's lanes (A<k>), which the later code reads.
/// Values of the neighbour alone that are worth it are computed once per particle by a second
/// function, <name>_hoist, and read at j ("values of j alone" below).
#include "native_source.hpp"

#include "native_operations.hpp"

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

namespace {

using plan::OpCode;

/// Lanes of one inner loop: a particle's neighbours are taken this many at a time.
constexpr int kChunkLanes = 64;

/// A value of the generated code.
struct Value {
  std::string name;    ///< its C++ variable (or expression: a field at i, a uniform)
  int segment = -1;    ///< the segment that computes it; -1: known before any (i or uniform)
  bool array = false;  ///< also kept in the array A<name> over the chunk's lanes
  bool of_i = false;   ///< a field at i or the id of i (segment -1, not a uniform)
};

/// One operand as the generated code reads it.
struct Operand {
  int value = -1;    ///< index into the values, or -1 for a field read at j
  std::string text;  ///< the field read at j (f<slot>[j])
  int slot = -1;     ///< the field read at j: its binding slot
};

/// One emitted instruction of the prepared code.
struct Step {
  std::size_t code_index = 0;
  int segment = 0;
  std::vector<Operand> operands;
  std::vector<int> outputs;  ///< values it writes (the pair distance writes its components too)
};

class PairSourceWriter {
 public:
  PairSourceWriter(const PreparedCode& prepared, int dimension, NativeBindings& bindings)
      : prepared_(prepared), dimension_(dimension), bindings_(bindings),
        register_value_(static_cast<std::size_t>(prepared.register_count), -1) {}

  std::optional<std::string> write(const std::string& function_name) {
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

 private:
  void bind_uniform(std::uint16_t reg) {
    register_value_[reg] = add_value(numbered("u", reg), -1);
  }

  int add_value(std::string name, int segment) {
    values_.push_back(Value{std::move(name), segment, false});
    return static_cast<int>(values_.size()) - 1;
  }

  int field_slot(int field, int component) {
    const auto key = std::make_pair(field, component);
    const auto [at, added] = slots_.try_emplace(key, static_cast<int>(bindings_.fields.size()));
    if (added) bindings_.fields.push_back(key);
    return at->second;
  }

  /// The field at i: a per-particle constant fi<slot>.
  int field_at_i(int field, int component) {
    const int slot = field_slot(field, component);
    read_at_i_.emplace(slot);
    const int value = add_value(numbered("fi", static_cast<std::size_t>(slot)), -1);
    values_[value].of_i = true;
    return value;
  }

  Operand operand(std::size_t k, int o) {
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

  /// Records instruction k: its operands' values and the values it writes.
  bool trace(std::size_t k) {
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

  /// A kernel reads its distance from an array, its radius from an array or a per-particle value.
  bool mark_kernel_inputs(const Step& step) {
    const Operand& distance = step.operands[0];
    const Operand& radius = step.operands[1];
    if (distance.value < 0 || values_[distance.value].segment < 0) return false;
    values_[distance.value].array = true;
    if (radius.value < 0) return false;  // a radius gathered at j is not fused (prepared_code)
    if (values_[radius.value].segment >= 0) values_[radius.value].array = true;
    return true;
  }

  std::string read(const Operand& operand, int segment) const {
    if (operand.value < 0) return operand.text;
    const Value& value = values_[operand.value];
    if (value.segment >= 0 && (value.segment < segment || is_kernel_output(operand.value)))
      return "A" + value.name + "[l]";
    return value.name;
  }

  bool is_kernel_output(int value) const { return kernel_outputs_.count(value) > 0; }

  std::string function_text(const std::string& function_name) {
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

  /// A kernel whose shape has its source text (SEICHE_KERNEL_SHAPE) is written into the code.
  static bool inlined(KernelId kernel) {
    return kernel_detail::kernel_entry(kernel).shape_source != nullptr;
  }

  bool is_kernel_op(const Step& step) const {
    const OpCode op = prepared_.block_code[step.code_index].op;
    return op == OpCode::KernelValue || op == OpCode::KernelGradientFactor;
  }

  /// A kernel called through its batch function: the end of a segment.
  bool is_called_kernel(const Step& step) const {
    return is_kernel_op(step) && !inlined(prepared_.block_code[step.code_index].kernel);
  }

  std::string shape_namespace(KernelId kernel) const {
    return function_name_ + "_shape" + std::to_string(static_cast<int>(kernel));
  }

  /// The namespaces holding the inlined kernels' shapes, before the function.
  void write_shapes(std::ostringstream& out) const {
    for (KernelId kernel : inlined_kernels_)
      out << "namespace " << shape_namespace(kernel)
          << " {\nusing namespace seiche::kernel_detail;\n"
          << kernel_detail::kernel_entry(kernel).shape_source << "\n}\n";
  }

  /// What an inlined kernel needs of a radius at i, once per particle: 1/R and the factor of R
  /// alone, in the order of the batch loop over one radius (kernel_definition.hpp).
  void write_kernel_prologues(std::ostringstream& out) const {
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

  /// C_D R^-D (value) or 4 C_D R^-(D+2) (gradient factor), from 1/R.
  std::string kernel_factor(const plan::Instruction& in, const std::string& inverse) const {
    const std::string shape = shape_namespace(in.kernel) + "::Shape::";
    const std::string d = std::to_string(dimension_);
    if (in.op == OpCode::KernelValue)
      return shape + "normalisation<" + d + ">() * seiche::kernel_detail::power<" + d + ">(" + inverse + ")";
    return "4.0 * " + shape + "normalisation<" + d + ">() * seiche::kernel_detail::power<" + d + " + 2>(" + inverse + ")";
  }

  /// An inlined kernel op in its segment's loop: f(q) at q = 2 r / R, times the factor of R.
  void write_inlined_kernel(const Step& step, std::ostringstream& body) const {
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

  void write_kernel_pointers(std::ostringstream& out) {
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

  void write_segments(std::ostringstream& out) {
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

  /// The C++ expression of a load at j or an operation step, each operand as `text_of` gives it
  /// (the pair loop reads a value of an earlier segment from its array; the hoist, by name).
  template <class TextOf>
  std::string expression(const Step& step, const TextOf& text_of) const {
    const plan::Instruction& in = prepared_.block_code[step.code_index];
    if (in.op == OpCode::LoadFieldJ)
      return numbered("f", static_cast<std::size_t>(load_slot(in))) + "[j]";
    std::vector<std::string> texts;
    for (const Operand& used : step.operands) texts.push_back(text_of(used));
    return *operation_text(in.op, texts);
  }

  /// One instruction in its segment's loop; true when it reads a field at j. A value of j alone
  /// that is hoisted is read from its array; one needed only by hoisted values is not written.
  bool write_step(const Step& step, std::ostringstream& body) {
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

  // --- values of j alone, computed once per particle ---------------------------------------
  //
  // A value that depends on the neighbour j alone (fields at j and uniforms: no distance, kernel,
  // field at i or id) is the same in every pair that j is in. The costly ones are computed once
  // per particle before the pass, by the function <name>_hoist over every particle of the store
  // (ghosts included), into arrays the pair loop reads at j: one gather instead of the gathers
  // of its fields, and no division or function call per pair. Its operations and operands are
  // the pair loop's, so the values are bitwise the same.

  static bool is_costly(OpCode op) {
    switch (op) {
      case OpCode::Add: case OpCode::Subtract: case OpCode::Multiply: case OpCode::Negate:
      case OpCode::Less: case OpCode::LessEqual: case OpCode::Greater:
      case OpCode::GreaterEqual: case OpCode::Equal: case OpCode::NotEqual: case OpCode::And:
      case OpCode::Or: case OpCode::Select: case OpCode::Minimum: case OpCode::Maximum:
      case OpCode::Abs: case OpCode::Sign: case OpCode::LoadFieldJ: return false;
      default: return true;  // a division, a root, a power or a function of libm
    }
  }

  int producer(int value) const { return value >= 0 ? producer_[value] : -1; }

  /// Whether step s (its producers decided) computes a value of j alone.
  bool of_j_alone(std::size_t s) const {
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

  /// Worth an array: a costly operation, or fields of two or more slots at j (gathers saved).
  bool worth_hoisting(int value) const {
    std::set<int> slots;
    bool costly = false;
    std::vector<int> pending{producer(value)};
    std::set<int> seen;
    while (!pending.empty()) {
      const int s = pending.back();
      pending.pop_back();
      if (s < 0 || !seen.insert(s).second) continue;
      const plan::Instruction& in = prepared_.block_code[steps_[s].code_index];
      costly = costly || is_costly(in.op);
      if (in.op == OpCode::LoadFieldJ) slots.insert(load_slot(in));
      for (const Operand& used : steps_[s].operands) {
        if (used.value < 0) slots.insert(used.slot);
        else pending.push_back(producer(used.value));
      }
    }
    return costly || slots.size() >= 2;
  }

  int load_slot(const plan::Instruction& in) const { return slots_.at({in.field, in.component}); }

  /// Decides which values of j alone are hoisted (those read by a step that is not, or stored,
  /// and worth it), which steps the pair loop still computes and which the hoist function does.
  void choose_hoisted() {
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

  /// The hoist function (NativePointwiseFunction's signature; `stores` are the hoisted arrays),
  /// or nothing when no value is hoisted.
  std::string hoist_text(const std::string& function_name) const {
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

  // --- summands behind a guard --------------------------------------------------------------
  //
  // A stored value `c ? a : b` whose a takes work of its own (a costly operation, or fields of
  // two or more slots at j, that nothing else needs) is a guarded summand. The pair loop writes
  // b in every lane and computes c; then a second loop, over the lanes where c holds, computes
  // a and the select there. Where c fails the select is b, so every lane holds what the pair
  // loop would have computed, bitwise, and a costs nothing there. (The lake model's repulsion
  // acts within half a spacing: a few pairs in a hundred.)

  struct Guard {
    int condition = -1;                ///< the value c, kept in its array
    std::vector<std::size_t> steps;    ///< the steps of its loop, in code order (selects last)
  };

  /// The steps reached from `roots` through what the pair loop computes (a hoisted value is read,
  /// not computed: its operands are not reached).
  std::vector<bool> reached_from(const std::vector<std::size_t>& roots) const {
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

  /// A step the guarded loop can write: an operation or a load at j (a distance or a kernel
  /// stays in the pair loop).
  bool guardable(std::size_t s) const {
    return prepared_.fused[steps_[s].code_index].distance_dimension == 0 &&
           !is_kernel_op(steps_[s]);
  }

  /// The stored selects of each condition; each becomes a guard when what only its
  /// alternatives need can be moved to the guarded loop and is worth it.
  void choose_guarded() {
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

  void choose_guard(int condition, const std::vector<std::size_t>& selects) {
    std::vector<std::size_t> alternatives;
    for (std::size_t s : selects)
      alternatives.push_back(static_cast<std::size_t>(producer(steps_[s].operands[1].value)));
    const std::vector<bool> cone = reached_from(alternatives);
    // What the rest of the pair loop needs: every step it computes outside the cone, the
    // condition and the selects' other alternatives.
    std::vector<std::size_t> others;
    for (std::size_t s = 0; s < steps_.size(); ++s)
      if (pair_live_[s] && !cone[s] && guard_of_[s] < 0 &&
          std::find(selects.begin(), selects.end(), s) == selects.end())
        others.push_back(s);
    const std::vector<bool> elsewhere = reached_from(others);
    Guard guard{condition, {}};
    std::set<int> slots;
    bool costly = false;
    for (std::size_t s = 0; s < steps_.size(); ++s) {
      const bool select = std::find(selects.begin(), selects.end(), s) != selects.end();
      if (!select && (!cone[s] || elsewhere[s] || !pair_live_[s])) continue;
      if (select && elsewhere[s]) return;  // another step reads the select itself
      if (!guardable(s)) return;
      guard.steps.push_back(s);
      if (select || hoisted_slot_.count(steps_[s].outputs[0]) > 0) continue;
      const plan::Instruction& in = prepared_.block_code[steps_[s].code_index];
      costly = costly || is_costly(in.op);
      if (in.op == OpCode::LoadFieldJ) slots.insert(load_slot(in));
      for (const Operand& used : steps_[s].operands)
        if (used.value < 0) slots.insert(used.slot);
    }
    if (!costly && slots.size() < 2) return;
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

  /// In the pair loop, a guarded step is not written; a guarded select writes its alternative b
  /// (what it is where the guard fails). True when b is read at j.
  bool write_unguarded_alternative(const Step& step, std::ostringstream& body) {
    const Operand& otherwise = step.operands[2];
    body << "        A" << values_[step.outputs[0]].name << "[l] = " << read(otherwise, step.segment)
         << ";\n";
    return otherwise.value < 0;
  }

  /// Guard g's loop: the lanes where its condition holds, then its steps at those lanes.
  void write_guarded_loop(std::size_t g, std::ostringstream& out) const {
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

  void write_kernel_call(const Step& step, std::ostringstream& out) {
    const std::size_t slot = kernel_slot_.at(step.code_index);
    const std::string radius = bindings_.kernels[slot].at_radius
                                   ? values_[step.operands[1].value].name
                                   : "A" + values_[step.operands[1].value].name;
    out << "      kernel" << slot << "(A" << values_[step.operands[0].value].name << ", " << radius
        << ", A" << values_[step.outputs[0]].name << ", n);\n";
  }

  const PreparedCode& prepared_;
  int dimension_;
  NativeBindings& bindings_;
  std::vector<int> register_value_;  ///< per prepared register: the value it holds now
  std::vector<Value> values_;
  std::vector<Step> steps_;
  std::vector<int> stored_;  ///< the value of each store
  std::map<std::pair<int, int>, int> slots_;
  std::set<int> read_at_i_;
  std::set<int> kernel_outputs_;
  std::map<std::size_t, std::size_t> kernel_slot_;
  std::set<KernelId> inlined_kernels_;
  std::string function_name_;
  std::vector<int> producer_;  ///< per value: the step that computes it, or -1
  std::vector<bool> j_alone_, pair_live_, hoist_live_;  ///< per step
  std::vector<int> hoisted_;             ///< the hoisted values, in order of their arrays
  std::map<int, int> hoisted_slot_;      ///< hoisted value -> its binding slot
  std::vector<Guard> guards_;            ///< the guarded summands' loops
  std::vector<int> guard_of_;            ///< per step: the guard whose loop computes it, or -1
  std::set<std::size_t> guarded_select_;  ///< the stored selects of the guards
  bool uses_id_ = false;
  int segment_ = 0;
};

}  // namespace

std::optional<std::string> native_pair_source(const PreparedCode& prepared, int dimension,
                                              const std::string& function_name,
                                              NativeBindings& bindings) {
  bindings = NativeBindings{};
  return PairSourceWriter(prepared, dimension, bindings).write(function_name);
}

}  // namespace seiche::exec
