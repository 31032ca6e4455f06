/// \file
/// \brief Writes a pointwise stage's prepared code as a C++ function (native_source.hpp,
/// native_pointwise_source): one loop over the particles, vectorised by the compiler, each
/// particle's values computed from its own fields and stored after all of them are read, as the
/// bytecode's block loops store a block after running its code.
#include <sstream>

#include "native_operations.hpp"
#include "native_source.hpp"

namespace seiche::exec {
namespace {

using plan::OpCode;

class PointwiseSourceWriter {
 public:
  PointwiseSourceWriter(const PreparedCode& prepared, NativeBindings& bindings)
      : prepared_(prepared), bindings_(bindings),
        name_(static_cast<std::size_t>(prepared.register_count)) {}

  std::optional<std::string> write(const std::string& function_name) {
    std::ostringstream body;
    for (const auto& [reg, value] : prepared_.constants) name_[reg] = numbered("u", reg);
    for (const auto& [reg, slot] : prepared_.scalar_loads) name_[reg] = numbered("u", reg);
    for (std::size_t k = 0; k < prepared_.block_code.size(); ++k)
      if (!write_instruction(k, body)) return std::nullopt;
    std::ostringstream out;
    out << "extern \"C\" void " << function_name
        << "(const double* const* field, const double* uniform, const std::uint64_t* ids,\n"
           "    double* const* stores, std::size_t begin, std::size_t end) {\n";
    out << binding_prologue(bindings_, prepared_);
    out << "#pragma omp simd\n  for (std::size_t i = begin; i < end; ++i) {\n" << body.str();
    for (std::size_t s = 0; s < prepared_.store_registers.size(); ++s)
      out << "    stores[" << s << "][i] = " << name_[prepared_.store_registers[s]] << ";\n";
    out << "  }\n}\n";
    return out.str();
  }

 private:
  int field_slot(int field, int component) {
    for (std::size_t s = 0; s < bindings_.fields.size(); ++s)
      if (bindings_.fields[s] == std::make_pair(field, component)) return static_cast<int>(s);
    bindings_.fields.emplace_back(field, component);
    return static_cast<int>(bindings_.fields.size()) - 1;
  }

  bool write_instruction(std::size_t k, std::ostringstream& body) {
    const plan::Instruction& in = prepared_.block_code[k];
    const std::string name = numbered("v", k);
    std::string text;
    if (in.op == OpCode::LoadField) {
      text = numbered("f", static_cast<std::size_t>(field_slot(in.field, in.component))) + "[i]";
    } else if (in.op == OpCode::LoadId) {
      text = "static_cast<double>(ids[i])";
    } else {
      std::vector<std::string> operands;
      const std::uint16_t reg[3] = {in.a, in.b, in.c};
      for (int o = 0; o < plan::operand_count(in.op); ++o) {
        if (name_[reg[o]].empty()) return false;
        operands.push_back(name_[reg[o]]);
      }
      const std::optional<std::string> operation = operation_text(in.op, operands);
      if (!operation) return false;  // a data call (or an opcode a pointwise stage cannot hold)
      text = *operation;
    }
    body << "    const double " << name << " = " << text << ";\n";
    name_[in.dst] = name;
    return true;
  }

  const PreparedCode& prepared_;
  NativeBindings& bindings_;
  std::vector<std::string> name_;  ///< per prepared register: the variable it holds now
};

}  // namespace

std::optional<std::string> native_pointwise_source(const PreparedCode& prepared,
                                                   const std::string& function_name,
                                                   NativeBindings& bindings) {
  bindings = NativeBindings{};
  return PointwiseSourceWriter(prepared, bindings).write(function_name);
}

}  // namespace seiche::exec
