/// \brief ChunkQueues (src/exec/chunk_queues.hpp): every chunk is dealt out exactly once, each
/// thread gets its own block first and in order, and an idle thread finishes the others' blocks
/// from the back.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <vector>

#include "../src/exec/chunk_queues.hpp"

namespace seiche::exec {
namespace {

std::vector<int> drain(ChunkQueues& queues, int thread) {
  std::vector<int> taken;
  for (int chunk = queues.next(thread); chunk >= 0; chunk = queues.next(thread))
    taken.push_back(chunk);
  return taken;
}

TEST(ChunkQueues, OneThreadTakesEveryChunkInOrderOfItsBlockThenTheOthersFromTheBack) {
  ChunkQueues queues(10, 3);  // blocks [0, 3), [3, 6), [6, 10)
  const std::vector<int> taken = drain(queues, 1);
  const std::vector<int> expected = {3, 4, 5, 9, 8, 7, 6, 2, 1, 0};
  EXPECT_EQ(taken, expected);
}

TEST(ChunkQueues, AThreadWithAnEmptyBlockStealsAndTheOwnerStopsShort) {
  ChunkQueues queues(4, 2);  // blocks [0, 2), [2, 4)
  EXPECT_EQ(queues.next(0), 0);
  EXPECT_EQ(queues.next(1), 2);
  EXPECT_EQ(queues.next(1), 3);
  EXPECT_EQ(queues.next(1), 1);  // thread 1 is done with its block: the last of block 0
  EXPECT_EQ(queues.next(0), -1);  // so thread 0 finds its block empty, and thread 1's too
  EXPECT_EQ(queues.next(1), -1);
}

TEST(ChunkQueues, MoreThreadsThanChunksLeavesSomeBlocksEmpty) {
  ChunkQueues queues(2, 4);
  std::vector<int> taken = drain(queues, 3);
  std::sort(taken.begin(), taken.end());
  EXPECT_EQ(taken, (std::vector<int>{0, 1}));
}

TEST(ChunkQueues, ThreadsTogetherTakeEveryChunkExactlyOnce) {
  constexpr int kChunks = 4000, kThreads = 2;
  for (int round = 0; round < 20; ++round) {
    ChunkQueues queues(kChunks, kThreads);
    std::vector<int> times_taken(kChunks, 0);
    std::vector<std::vector<int>> by_thread(kThreads);
#pragma omp parallel num_threads(kThreads)
    by_thread[static_cast<std::size_t>(omp_get_thread_num())] = drain(queues, omp_get_thread_num());
    for (const std::vector<int>& taken : by_thread)
      for (int chunk : taken) ++times_taken[static_cast<std::size_t>(chunk)];
    EXPECT_TRUE(std::all_of(times_taken.begin(), times_taken.end(), [](int n) { return n == 1; }))
        << "round " << round;
    // A thread's own chunks come first, in increasing order.
    const std::vector<int>& first = by_thread[0];
    const auto own_end = std::find_if(first.begin(), first.end(), [](int c) { return c >= kChunks / 2; });
    EXPECT_TRUE(std::is_sorted(first.begin(), own_end));
  }
}

}  // namespace
}  // namespace seiche::exec
