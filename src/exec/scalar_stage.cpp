/// \file
/// \brief Scalar stages: code over no particle, run once in one lane, its register stored into a
/// scalar slot (the time step after the reductions that feed it, a convergence test).
#include "data_call.hpp"
#include "register_block.hpp"
#include "stage_runners.hpp"

namespace seiche::exec {

void run_scalar_stage(const plan::Stage& stage, StageContext& context) {
  RegisterBlock registers(stage.register_count);
  for (const plan::Instruction& in : stage.code) {
    if (run_arithmetic(in, registers, 1)) continue;
    if (in.op == plan::OpCode::LoadScalar) registers[in.dst][0] = context.scalars[in.slot];
    if (in.op == plan::OpCode::Data1 || in.op == plan::OpCode::Data2 || in.op == plan::OpCode::Data3)
      run_data_call(in, registers, 1, context, [](int) { return DataFailureLog::kNoParticle; });
  }
  context.scalars[stage.reduction_slot] = registers[stage.reduction_register][0];
}

}  // namespace seiche::exec
