#pragma once
/// \file
/// \brief The Data1-3 instructions (a call of a data function such as a raster) over a block of
/// lanes, shared by the pointwise, pair and scalar stage loops.
#include <cmath>

#include "register_block.hpp"
#include "seiche/exec/data_failure.hpp"
#include "seiche/exec/executor.hpp"

namespace seiche::exec {

/// Evaluates `in` over `lanes` lanes into its destination. A lane whose arguments are finite but
/// whose value is NaN (the function has no value there) is recorded in context.data_failures
/// with particle `particle_of(lane)`; a NaN argument is left to the non-finite checks.
template <class ParticleOf>
void run_data_call(const plan::Instruction& in, RegisterBlock& registers, int lanes,
                   const StageContext& context, const ParticleOf& particle_of) {
  const int count = plan::operand_count(in.op);
  const double* components[3] = {registers[in.a], count > 1 ? registers[in.b] : nullptr,
                                 count > 2 ? registers[in.c] : nullptr};
  double values[kBlockLanes];  // dst may alias an argument, which the scan below still reads
  (*context.data_functions)[in.slot].function->evaluate(components, lanes, values);
  for (int l = 0; l < lanes; ++l) {
    if (!std::isnan(values[l])) continue;
    DataFailureLog::Entry entry;
    bool finite = true;
    for (int c = 0; c < count; ++c) {
      entry.point[c] = components[c][l];
      finite = finite && std::isfinite(entry.point[c]);
    }
    if (!finite || context.data_failures == nullptr) continue;
    entry.function = in.slot;
    entry.particle = particle_of(l);
    context.data_failures->record(entry);
    break;  // later lanes of the block hold higher particle indices (or the same one)
  }
  double* dst = registers[in.dst];
  for (int l = 0; l < lanes; ++l) dst[l] = values[l];
}

}  // namespace seiche::exec
