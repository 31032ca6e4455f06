/// \file
/// \brief Pointwise stages: each instruction a loop over a block of consecutive particles.
#include <omp.h>

#include <algorithm>
#include <cstring>

#include "data_call.hpp"
#include "particle_block.hpp"
#include "register_block.hpp"
#include "stage_runners.hpp"

namespace seiche::exec {

void fill_uniforms(const PreparedCode& prepared, const StageContext& context,
                   RegisterBlock& registers) {
  for (const auto& [reg, value] : prepared.constants)
    std::fill(registers[reg], registers[reg] + kBlockLanes, value);
  for (const auto& [reg, slot] : prepared.scalar_loads)
    std::fill(registers[reg], registers[reg] + kBlockLanes, context.scalars[slot]);
}

void run_particle_block(const PreparedCode& prepared, const ResolvedLoads& loads,
                        const StageContext& context, RegisterBlock& registers, std::size_t first,
                        int lanes) {
  using plan::OpCode;
  const std::vector<plan::Instruction>& code = prepared.block_code;
  for (std::size_t k = 0; k < code.size(); ++k) {
    const plan::Instruction& in = code[k];
    if (run_arithmetic(in, registers, lanes)) continue;
    double* dst = registers[in.dst];
    switch (in.op) {
      case OpCode::LoadField:
        std::memcpy(dst, loads.source[k] + first, sizeof(double) * static_cast<std::size_t>(lanes));
        break;
      case OpCode::LoadId: {
        const std::uint64_t* ids = context.store.ids() + first;
        for (int l = 0; l < lanes; ++l) dst[l] = static_cast<double>(ids[l]);
        break;
      }
      case OpCode::LoadScalar:
        std::fill(dst, dst + lanes, context.scalars[in.slot]);
        break;
      case OpCode::Data1:
      case OpCode::Data2:
      case OpCode::Data3:
        run_data_call(in, registers, lanes, context, [first](int l) { return first + l; });
        break;
      default:  // excluded by check_stage
        break;
    }
  }
}

ResolvedLoads resolve_loads(const std::vector<plan::Instruction>& code, StageContext& context) {
  ResolvedLoads loads;
  loads.source.assign(code.size(), nullptr);
  for (std::size_t k = 0; k < code.size(); ++k) {
    const plan::Instruction& in = code[k];
    if (in.op == plan::OpCode::LoadField || in.op == plan::OpCode::LoadFieldJ)
      loads.source[k] = context.store.component(context.store_field[in.field], in.component);
  }
  return loads;
}

int stage_threads(const PreparedCode& prepared, int threads, std::size_t count) {
  if (prepared.calls_data) return threads;
  const std::size_t wanted = std::max<std::size_t>(1, count / kParticlesPerThread);
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), wanted));
}

void run_pointwise_stage(const plan::Stage& stage, const PreparedCode& prepared,
                         StageContext& context) {
  const ResolvedLoads loads = resolve_loads(prepared.block_code, context);
  std::vector<double*> targets;
  for (const plan::Store& store : stage.stores)
    targets.push_back(context.store.component(context.store_field[store.field], store.component));
  const std::size_t set_begin = context.store.set_begin(stage.set);
  const std::size_t set_end = context.store.set_end(stage.set);

#pragma omp parallel num_threads(stage_threads(prepared, context.threads, set_end - set_begin))
  {
    std::size_t begin = 0, end = 0;
    slice(set_begin, set_end, omp_get_thread_num(), omp_get_num_threads(), begin, end);
    RegisterBlock registers(prepared.register_count);
    fill_uniforms(prepared, context, registers);
    for (std::size_t first = begin; first < end; first += kBlockLanes) {
      const int lanes = static_cast<int>(std::min<std::size_t>(kBlockLanes, end - first));
      run_particle_block(prepared, loads, context, registers, first, lanes);
      for (std::size_t s = 0; s < stage.stores.size(); ++s)
        std::memcpy(targets[s] + first, registers[prepared.store_registers[s]],
                    sizeof(double) * static_cast<std::size_t>(lanes));
    }
  }
}

}  // namespace seiche::exec
