/// \file
/// \brief The small helpers of plan.hpp: opcode arity and names, field lookup.
#include "seiche/expr/plan.hpp"

namespace seiche::plan {

int operand_count(OpCode op) {
  switch (op) {
    case OpCode::Constant: case OpCode::LoadField: case OpCode::LoadFieldJ: case OpCode::LoadId:
    case OpCode::LoadScalar: return 0;
    case OpCode::KernelValue: case OpCode::KernelGradientFactor: return 2;
    case OpCode::Add: case OpCode::Subtract: case OpCode::Multiply: case OpCode::Divide:
    case OpCode::Power: case OpCode::Less: case OpCode::LessEqual: case OpCode::Greater:
    case OpCode::GreaterEqual: case OpCode::Equal: case OpCode::NotEqual: case OpCode::And:
    case OpCode::Or: case OpCode::Minimum: case OpCode::Maximum: case OpCode::Atan2: case OpCode::Minmod: return 2;
    case OpCode::Select: return 3;
    case OpCode::Data2: return 2;
    case OpCode::Data3: return 3;
    default: return 1;
  }
}

const char* opcode_name(OpCode op) {
  switch (op) {
    case OpCode::Constant: return "const";
    case OpCode::LoadField: return "load";
    case OpCode::LoadFieldJ: return "load_j";
    case OpCode::LoadId: return "id";
    case OpCode::LoadScalar: return "scalar";
    case OpCode::KernelValue: return "W";
    case OpCode::KernelGradientFactor: return "F";
    case OpCode::Add: return "add";
    case OpCode::Subtract: return "sub";
    case OpCode::Multiply: return "mul";
    case OpCode::Divide: return "div";
    case OpCode::Power: return "pow";
    case OpCode::Negate: return "neg";
    case OpCode::Less: return "lt";
    case OpCode::LessEqual: return "le";
    case OpCode::Greater: return "gt";
    case OpCode::GreaterEqual: return "ge";
    case OpCode::Equal: return "eq";
    case OpCode::NotEqual: return "ne";
    case OpCode::And: return "and";
    case OpCode::Or: return "or";
    case OpCode::Select: return "select";
    case OpCode::Minimum: return "min";
    case OpCode::Maximum: return "max";
    case OpCode::Abs: return "abs";
    case OpCode::Sign: return "sign";
    case OpCode::Rint: return "rint";
    case OpCode::Sqrt: return "sqrt";
    case OpCode::Exp: return "exp";
    case OpCode::Log: return "ln";
    case OpCode::Log2: return "log2";
    case OpCode::Log10: return "log10";
    case OpCode::Sin: return "sin";
    case OpCode::Cos: return "cos";
    case OpCode::Tan: return "tan";
    case OpCode::Asin: return "asin";
    case OpCode::Acos: return "acos";
    case OpCode::Atan: return "atan";
    case OpCode::Sinh: return "sinh";
    case OpCode::Cosh: return "cosh";
    case OpCode::Tanh: return "tanh";
    case OpCode::Asinh: return "asinh";
    case OpCode::Acosh: return "acosh";
    case OpCode::Atanh: return "atanh";
    case OpCode::Atan2: return "atan2";
    case OpCode::Minmod: return "minmod";
    case OpCode::Data1:
    case OpCode::Data2:
    case OpCode::Data3: return "data";
  }
  return "?";
}

std::vector<const Program*> plan_programs(const Plan& plan) {
  std::vector<const Program*> programs;
  for (const Program& program : plan.region_tests) programs.push_back(&program);
  for (const auto* groups : {&plan.initial, &plan.groups})
    for (const GroupPlan& group : *groups) {
      programs.push_back(&group.body);
      programs.push_back(&group.until);
    }
  programs.push_back(&plan.time_step);
  programs.push_back(&plan.output_only);
  for (const auto& [name, program] : plan.diagnostics) programs.push_back(&program);
  return programs;
}

int Plan::find_field(const std::string& name) const {
  for (std::size_t k = 0; k < fields.size(); ++k)
    if (fields[k].name == name) return static_cast<int>(k);
  return -1;
}

}  // namespace seiche::plan
