#pragma once
/// \file
/// \brief What every pair-stage runner shares (the bytecode's block loops in pair_stage.cpp, the
/// native backend's generated functions in native_stages.cpp): where the sums go, and the
/// parallel loop over chunks of particles.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "chunk_queues.hpp"
#include "prepared_code.hpp"
#include "seiche/exec/executor.hpp"
#include "stage_runners.hpp"

namespace seiche::exec {

/// Gather form: a store into a field the stage reads goes to a fresh array (results[s]), copied
/// in after every particle is done; a field the stage does not read is summed in place.
struct PairTargets {
  const NeighbourList* list = nullptr;
  std::size_t set_begin = 0, set_end = 0;
  std::vector<double*> field;  ///< per store: the field array
  std::vector<bool> fresh;     ///< per store: summed into results[s] first
};

/// The targets of `stage`'s stores; sizes `results`. Throws std::logic_error without lists that
/// cover the stage's particle set.
PairTargets pair_targets(const plan::Stage& stage, const PreparedCode& prepared,
                         StageContext& context, std::vector<std::vector<double>>& results);

/// The first particle of chunk `part` of `parts`: chunks hold about equal numbers of pairs.
std::size_t balanced_start(const std::vector<std::uint64_t>& offsets, std::size_t set_begin,
                           std::size_t set_end, int part, int parts);

/// Chunks of a pair pass per thread with more than one thread (chunk_queues.hpp).
constexpr int kPairChunksPerThread = 16;

/// Runs a pair stage chunk by chunk: `make_runner()` is called once per thread and returns a
/// callable `runner(begin, end, sums)` that writes every store s of the particles [begin, end)
/// into sums[s][i]. Chunks hold about equal pair counts. Each thread takes its own block of
/// consecutive chunks first, the same particles in every pass, and then helps with the others'
/// (ChunkQueues): the fields stay in the cache of the core that uses them, and a thread that
/// the system deschedules does not hold the others up at the barrier. A particle's sum is made
/// within one chunk, in list order, so the rounding is the same for any chunking and thread
/// count. Then the fresh arrays are copied into their fields.
template <class MakeRunner>
void run_pair_chunks(const PairTargets& targets, StageContext& context,
                     std::vector<std::vector<double>>& results, const MakeRunner& make_runner) {
  const std::size_t store_count = targets.field.size();
  const std::vector<std::uint64_t>& offsets = targets.list->offsets;
  const int chunks = context.threads <= 1 ? 1 : kPairChunksPerThread * context.threads;
  ChunkQueues queues(chunks, std::max(context.threads, 1));
#pragma omp parallel num_threads(context.threads)
  {
    const int part = omp_get_thread_num(), parts = omp_get_num_threads();
    std::vector<double*> sums(store_count);
    for (std::size_t s = 0; s < store_count; ++s)  // indexed by particle
      sums[s] = targets.fresh[s] ? results[s].data() - targets.set_begin : targets.field[s];
    auto runner = make_runner();
    for (int chunk = queues.next(part); chunk >= 0; chunk = queues.next(part)) {
      const std::size_t begin =
          balanced_start(offsets, targets.set_begin, targets.set_end, chunk, chunks);
      const std::size_t end =
          balanced_start(offsets, targets.set_begin, targets.set_end, chunk + 1, chunks);
      if (end > begin) runner(begin, end, sums.data());
    }
#pragma omp barrier
    // Every sum is final: copy each thread's slice back.
    std::size_t copy_begin = 0, copy_end = 0;
    slice(targets.set_begin, targets.set_end, part, parts, copy_begin, copy_end);
    for (std::size_t s = 0; s < store_count; ++s)
      if (targets.fresh[s])
        std::copy(sums[s] + copy_begin, sums[s] + copy_end, targets.field[s] + copy_begin);
  }
}

}  // namespace seiche::exec
