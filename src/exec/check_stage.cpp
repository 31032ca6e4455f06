/// \file
/// \brief Validation of a stage before it runs: a plan the executor cannot run is a compiler bug,
/// reported with the stage's description and the instruction's index.
#include <stdexcept>
#include <string>

#include "prepared_code.hpp"
#include "stage_runners.hpp"

namespace seiche::exec {
namespace {

[[noreturn]] void fail(const plan::Stage& stage, std::size_t index, const std::string& what) {
  throw std::logic_error("malformed plan stage '" + stage.description + "', instruction " +
                         std::to_string(index) + ": " + what);
}

void check_field(const plan::Stage& stage, std::size_t index, int field, int component,
                 const StageContext& context) {
  if (field < 0 || field >= static_cast<int>(context.store_field.size()))
    fail(stage, index, "field index " + std::to_string(field) + " out of range");
  const FieldId id = context.store_field[field];
  if (component < 0 || component >= context.store.component_count(id))
    fail(stage, index, "component " + std::to_string(component) + " out of range");
}

}  // namespace

void check_stage(const plan::Stage& stage, const StageContext& context) {
  using plan::OpCode;
  const bool pair = stage.kind == plan::Stage::Kind::Pair;
  const auto in_range = [&](int reg) { return reg >= 0 && reg < stage.register_count; };
  for (std::size_t k = 0; k < stage.code.size(); ++k) {
    const plan::Instruction& in = stage.code[k];
    if (!in_range(in.dst)) fail(stage, k, "destination register out of range");
    const int operands = operand_count_of(in.op);
    if ((operands > 0 && !in_range(in.a)) || (operands > 1 && !in_range(in.b)) ||
        (operands > 2 && !in_range(in.c)))
      fail(stage, k, "operand register out of range");
    const bool pair_only = in.op == OpCode::LoadFieldJ || in.op == OpCode::KernelValue ||
                           in.op == OpCode::KernelGradientFactor;
    if (pair_only && !pair) fail(stage, k, "neighbour instruction outside a pair stage");
    const bool particle_load = in.op == OpCode::LoadField || in.op == OpCode::LoadId;
    if (particle_load && stage.kind == plan::Stage::Kind::Scalar)
      fail(stage, k, "particle load in a scalar stage");
    if (in.op == OpCode::LoadField || in.op == OpCode::LoadFieldJ)
      check_field(stage, k, in.field, in.component, context);
    const bool data = in.op == OpCode::Data1 || in.op == OpCode::Data2 || in.op == OpCode::Data3;
    if (data && (context.data_functions == nullptr || in.slot < 0 ||
                 in.slot >= static_cast<int>(context.data_functions->size())))
      fail(stage, k, "data function " + std::to_string(in.slot) + " out of range");
    if (in.op == OpCode::LoadScalar &&
        (in.slot < 0 || in.slot >= static_cast<int>(context.scalars.size())))
      fail(stage, k, "scalar slot out of range");
  }
  if (stage.kind != plan::Stage::Kind::Scalar &&
      (stage.set < 0 || stage.set >= context.store.set_count()))
    fail(stage, 0, "particle set out of range");
  if (stage.kind == plan::Stage::Kind::Reduction || stage.kind == plan::Stage::Kind::Scalar) {
    if (!in_range(stage.reduction_register)) fail(stage, 0, "reduction register out of range");
    if (stage.reduction_slot < 0 ||
        stage.reduction_slot >= static_cast<int>(context.scalars.size()))
      fail(stage, 0, "reduction slot out of range");
    return;
  }
  for (const plan::Store& store : stage.stores) {
    if (!in_range(store.reg)) fail(stage, 0, "store register out of range");
    check_field(stage, 0, store.field, store.component, context);
  }
}

}  // namespace seiche::exec
