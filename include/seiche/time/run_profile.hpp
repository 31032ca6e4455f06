#pragma once
/// \file
/// \brief The profile of one run (`seiche run --profile`, docs/cli.md "Profile"): the run's wall
/// time, steps and steps per second, and where the time went, seen two ways:
/// - phases of the driver: each group (inclusive of its stages and their neighbour work), the
///   integrator's own updates, the time-step control, the state checks, particle sorting and the
///   output; they add up to the run's wall time but for what no phase covers ("not timed");
/// - kinds of work, wherever they run (exec/work_profile.hpp): pair passes, pointwise stages,
///   reductions, neighbour builds and refinements, ghost updates, particle sorting.
/// Without --profile only counts are kept (and the run's wall time): profile_summary is then the
/// one line run.log gets.
#include <array>
#include <cstdint>
#include <string>

#include "seiche/exec/work_profile.hpp"

namespace seiche::time {

enum class Phase : int {
  Integrator,       ///< TimeIntegrator::step: the groups, and the integrator's own updates
  TimeStepControl,  ///< Plan::time_step and the checks of the requested step
  Checks,           ///< the copy of the last good state and the failure check after the step
  Sorting,          ///< particles sorted by cell every reorder_every steps
  Output,           ///< frames (with their output-only fields and diagnostics) and checkpoints
};
inline constexpr int kPhases = 5;

struct RunProfile {
  exec::WorkProfile work;  ///< the executor's, over this run
  std::array<exec::Tally, kPhases> phases{};
  double wall_seconds = 0.0;  ///< Simulation::run, first frame to last checkpoint
  std::uint64_t steps = 0;    ///< steps of this run (a restart counts from its checkpoint)
  std::size_t particles = 0;  ///< real particles
  int threads = 1;
  bool timed = false;  ///< --profile: the phases and kinds of work were timed

  exec::Tally& operator[](Phase phase) { return phases[static_cast<int>(phase)]; }
  const exec::Tally& operator[](Phase phase) const { return phases[static_cast<int>(phase)]; }
  double steps_per_second() const { return wall_seconds > 0.0 ? steps / wall_seconds : 0.0; }
  /// The integrator's own updates: its phase less the groups run inside it.
  double integrator_own_seconds() const;
};

/// "run: 10203 steps in 70.2 s wall (145 steps/s), 28.4 pairs per particle, ..." (one line).
std::string profile_summary(const RunProfile& profile);
/// The table --profile prints (several lines, ending in a newline).
std::string profile_table(const RunProfile& profile);

}  // namespace seiche::time
