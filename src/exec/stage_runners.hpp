#pragma once
/// \file
/// \brief The three stage loops of the bytecode backend (one file each): pointwise stages,
/// fused pair passes over the neighbour list, and deterministic global reductions.
#include <vector>

#include "prepared_code.hpp"
#include "seiche/exec/executor.hpp"

namespace seiche::exec {

/// Runs a Pointwise stage over the particles of its set. Each block's stores are written after
/// all of the block's code ran; a particle reads only itself, so no other block sees them early.
void run_pointwise_stage(const plan::Stage& stage, const PreparedCode& prepared,
                         StageContext& context);

/// Runs a Pair stage: the code runs per pair (blocks of pairs cut from the CSR list), each store's
/// register is summed over the neighbours j of i in list order into `results` (one array per
/// store), then copied into the fields once every particle is done (gather form).
void run_pair_stage(const plan::Stage& stage, const PreparedCode& prepared, StageContext& context,
                    std::vector<std::vector<double>>& results);

/// Runs a Reduction stage: the register over the set, reduced into the scalar slot. Sums are
/// taken per fixed chunk of particles, then over the chunks in order, so the rounding does not
/// depend on the thread count.
void run_reduction_stage(const plan::Stage& stage, const PreparedCode& prepared,
                         StageContext& context);

/// Runs a Scalar stage: its code once, in one lane, into scalar `reduction_slot`.
void run_scalar_stage(const plan::Stage& stage, StageContext& context);

/// Throws std::logic_error when `stage` is malformed (an opcode its kind does not allow, a
/// register or field out of range). A malformed plan is a compiler bug, not a user error. Run once
/// per stage, when the backend prepares it.
void check_stage(const plan::Stage& stage, const StageContext& context);

/// Threads for a pointwise or reduction stage over `count` particles: one per
/// kParticlesPerThread, at least one, at most `threads`. Below that, waking another thread costs
/// more than its share of the work (the flagship's pointwise stages, 4408 particles of about 15
/// operations: 25 us on one thread, 39 us on two). A stage that calls a data function (a raster,
/// the fetch) takes every thread: its cost per particle is not a few operations. The results do
/// not depend on the thread count.
constexpr std::size_t kParticlesPerThread = 8192;
int stage_threads(const PreparedCode& prepared, int threads, std::size_t count);

/// The particle range [begin, end) of `part` of `parts` equal slices of [first, last).
inline void slice(std::size_t first, std::size_t last, int part, int parts, std::size_t& begin,
                  std::size_t& end) {
  const std::size_t count = last - first;
  begin = first + count * static_cast<std::size_t>(part) / static_cast<std::size_t>(parts);
  end = first + count * static_cast<std::size_t>(part + 1) / static_cast<std::size_t>(parts);
}

}  // namespace seiche::exec
