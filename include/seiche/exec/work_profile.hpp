#pragma once
/// \file
/// \brief What the executor records of its work for `seiche run --profile` (docs/cli.md,
/// "Profile"): calls and wall time per kind of work (pair passes, pointwise stages, reductions,
/// neighbour builds and refinements, ghost updates, particle sorting), runs and iterations per
/// group, pairs per pass.
///
/// Counts are always kept (an integer add per stage); wall time only while timing is on, so a
/// run without --profile reads no clock here. A build configured with -DSEICHE_PROFILING=OFF
/// compiles every hook out (`kProfilingCompiled`), which is how its cost is measured
/// (docs/benchmarks.md, "Profile").
///
/// The timed intervals of one kind never overlap one another or those of another kind (a pair
/// pass is timed after its neighbour work and ghost update), so the times of the kinds add up to
/// at most the wall time around them.
#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#ifndef SEICHE_PROFILING
#define SEICHE_PROFILING 1
#endif

namespace seiche::exec {

inline constexpr bool kProfilingCompiled = SEICHE_PROFILING != 0;

using ProfileClock = std::chrono::steady_clock;

/// Calls and the wall time they took (0 while timing is off).
struct Tally {
  std::uint64_t calls = 0;
  double seconds = 0.0;
};

enum class Work : int {
  PairPass,             ///< Stage::Kind::Pair
  Pointwise,            ///< Stage::Kind::Pointwise
  Reduction,            ///< Stage::Kind::Reduction and Scalar
  NeighbourBuild,       ///< a full build of the lists (and of the ghosts)
  NeighbourRefinement,  ///< stale lists filtered (ghosts followed); a refused one is counted too
  GhostUpdate,          ///< the ghosts' copies of the fields a pair pass reads at j
  Sorting,              ///< particles sorted by cell (Executor::reorder)
};
inline constexpr int kWorkKinds = 7;
/// "pair passes", "neighbour builds", ...: the table's row names.
const char* work_name(Work work);

/// One group's runs (each run: one or more iterations of its body).
struct GroupTally {
  std::string name;
  int max_iterations = 1;  ///< the group's cap; 1: not iterated
  std::uint64_t runs = 0, iterations = 0, capped = 0;
  int most_iterations = 0;  ///< the largest number of iterations of one run
  double seconds = 0.0;     ///< inclusive of its stages and their neighbour work
};

struct WorkProfile {
  std::array<Tally, kWorkKinds> work{};
  std::vector<GroupTally> groups;  ///< in the order they first ran
  /// Summed over the pair passes: pairs in the list and the list's particles (rows).
  std::uint64_t pairs = 0, rows = 0;

  Tally& operator[](Work kind) { return work[static_cast<int>(kind)]; }
  const Tally& operator[](Work kind) const { return work[static_cast<int>(kind)]; }
  /// Mean neighbours per particle over the pair passes (self included); 0 without a pass.
  double pairs_per_particle() const {
    return rows > 0 ? static_cast<double>(pairs) / static_cast<double>(rows) : 0.0;
  }
};

/// Adds `calls` calls to `tally` (0: the second part of a call timed in two parts), and while
/// `timing` the wall time from construction to destruction.
class ScopedTally {
 public:
  ScopedTally([[maybe_unused]] Tally& tally, [[maybe_unused]] bool timing,
              [[maybe_unused]] std::uint64_t calls = 1) {
    if constexpr (kProfilingCompiled) {
      tally.calls += calls;
      if (timing) {
        tally_ = &tally;
        start_ = ProfileClock::now();
      }
    }
  }
  ~ScopedTally() {
    if constexpr (kProfilingCompiled)
      if (tally_ != nullptr)
        tally_->seconds += std::chrono::duration<double>(ProfileClock::now() - start_).count();
  }
  ScopedTally(const ScopedTally&) = delete;
  ScopedTally& operator=(const ScopedTally&) = delete;

 private:
  Tally* tally_ = nullptr;
  ProfileClock::time_point start_{};
};

}  // namespace seiche::exec
