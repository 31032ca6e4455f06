/// \file
/// \brief Global reductions (minimum, maximum, sum, mean over a particle set), deterministic for
/// any thread count: the set is cut into fixed chunks of kChunkParticles, each chunk is reduced
/// in particle order, then the chunk results are reduced in chunk order by one thread.
#include <omp.h>

#include <algorithm>
#include <limits>

#include "particle_block.hpp"
#include "register_block.hpp"
#include "stage_runners.hpp"

namespace seiche::exec {
namespace {

constexpr std::size_t kChunkParticles = 8 * kBlockLanes;

/// Minimum and maximum propagate NaN (a non-finite time step must not hide behind a finite one).
double combine(plan::ReductionKind kind, double accumulated, double value) {
  switch (kind) {
    case plan::ReductionKind::Minimum:
      return (value < accumulated || value != value) ? value : accumulated;
    case plan::ReductionKind::Maximum:
      return (value > accumulated || value != value) ? value : accumulated;
    case plan::ReductionKind::Sum:
    case plan::ReductionKind::Mean:
      return accumulated + value;
  }
  return accumulated;
}

double identity(plan::ReductionKind kind) {
  switch (kind) {
    case plan::ReductionKind::Minimum:
      return std::numeric_limits<double>::infinity();
    case plan::ReductionKind::Maximum:
      return -std::numeric_limits<double>::infinity();
    default:
      return 0.0;
  }
}

}  // namespace

void run_reduction_stage(const plan::Stage& stage, const PreparedCode& prepared,
                         StageContext& context) {
  const ResolvedLoads loads = resolve_loads(prepared.block_code, context);
  const std::size_t set_begin = context.store.set_begin(stage.set);
  const std::size_t set_end = context.store.set_end(stage.set);
  const std::size_t count = set_end - set_begin;
  const std::size_t chunks = (count + kChunkParticles - 1) / kChunkParticles;
  const plan::ReductionKind kind = stage.reduction;
  std::vector<double> chunk_result(chunks, identity(kind));

#pragma omp parallel num_threads(stage_threads(prepared, context.threads, count))
  {
    std::size_t chunk_begin = 0, chunk_end = 0;
    slice(0, chunks, omp_get_thread_num(), omp_get_num_threads(), chunk_begin, chunk_end);
    RegisterBlock registers(prepared.register_count);
    fill_uniforms(prepared, context, registers);
    for (std::size_t c = chunk_begin; c < chunk_end; ++c) {
      const std::size_t end = std::min(set_end, set_begin + (c + 1) * kChunkParticles);
      double accumulated = identity(kind);
      for (std::size_t first = set_begin + c * kChunkParticles; first < end; first += kBlockLanes) {
        const int lanes = static_cast<int>(std::min<std::size_t>(kBlockLanes, end - first));
        run_particle_block(prepared, loads, context, registers, first, lanes);
        const double* values = registers[prepared.reduction_register];
        for (int l = 0; l < lanes; ++l) accumulated = combine(kind, accumulated, values[l]);
      }
      chunk_result[c] = accumulated;
    }
  }

  double result = identity(kind);
  for (double value : chunk_result) result = combine(kind, result, value);
  if (kind == plan::ReductionKind::Mean)
    result =
        count > 0 ? result / static_cast<double>(count) : std::numeric_limits<double>::quiet_NaN();
  context.scalars[stage.reduction_slot] = result;
}

}  // namespace seiche::exec
