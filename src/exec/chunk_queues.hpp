#pragma once
/// \file
/// \brief Chunks of a parallel loop dealt out to threads with affinity: each thread takes its
/// own contiguous block of chunks from the front, and once it has none left takes the last
/// chunks of the others' blocks.
///
/// Why the blocks: a thread that computes the same particles pass after pass keeps their fields
/// in its own core's cache, and the neighbours it reads at j are mostly its own particles
/// (the store is sorted by cell). Chunks dealt out first-come-first-served send every field
/// written in one pass to the other core's cache in the next: on the flagship the pair passes
/// take about a quarter more processor time that way (docs/benchmarks.md, "Threads").
/// Why the stealing: a thread that the system deschedules (another program on the cores) does
/// not hold the others up at the barrier; they finish its block from the back.
#include <atomic>
#include <cstdint>
#include <vector>

namespace seiche::exec {

class ChunkQueues {
 public:
  /// `chunks` chunks in `threads` blocks of consecutive chunks (block t: the t-th share).
  ChunkQueues(int chunks, int threads) : blocks_(static_cast<std::size_t>(threads)) {
    for (int t = 0; t < threads; ++t) {
      const auto first = static_cast<std::uint32_t>(std::int64_t{chunks} * t / threads);
      const auto last = static_cast<std::uint32_t>(std::int64_t{chunks} * (t + 1) / threads);
      blocks_[static_cast<std::size_t>(t)].range.store(pack(first, last), std::memory_order_relaxed);
    }
  }

  /// The next chunk for thread `thread`: its own block's first, else another block's last;
  /// -1 when every chunk is taken.
  int next(int thread) {
    const int own = take_front(blocks_[static_cast<std::size_t>(thread)]);
    if (own >= 0) return own;
    const int count = static_cast<int>(blocks_.size());
    for (int k = 1; k < count; ++k) {
      const int stolen = take_back(blocks_[static_cast<std::size_t>((thread + k) % count)]);
      if (stolen >= 0) return stolen;
    }
    return -1;
  }

 private:
  /// One block's chunks [first, last), packed in one word so that a take is one compare-exchange.
  struct alignas(64) Block {  // a cache line each: threads take from their own without sharing
    std::atomic<std::uint64_t> range{0};
  };

  static std::uint64_t pack(std::uint32_t first, std::uint32_t last) {
    return (std::uint64_t{first} << 32) | last;
  }

  static int take_front(Block& block) {
    std::uint64_t range = block.range.load(std::memory_order_relaxed);
    for (;;) {
      const auto first = static_cast<std::uint32_t>(range >> 32), last = static_cast<std::uint32_t>(range);
      if (first >= last) return -1;
      if (block.range.compare_exchange_weak(range, pack(first + 1, last), std::memory_order_relaxed))
        return static_cast<int>(first);
    }
  }

  static int take_back(Block& block) {
    std::uint64_t range = block.range.load(std::memory_order_relaxed);
    for (;;) {
      const auto first = static_cast<std::uint32_t>(range >> 32), last = static_cast<std::uint32_t>(range);
      if (first >= last) return -1;
      if (block.range.compare_exchange_weak(range, pack(first, last - 1), std::memory_order_relaxed))
        return static_cast<int>(last - 1);
    }
  }

  std::vector<Block> blocks_;
};

}  // namespace seiche::exec
