#pragma once
/// \file
/// \brief The hand-written step of xml_cases/lake_ellipse.xml (groups bed, depth, slopes,
/// momentum, move; symplectic Euler), for the compiled-against-native benchmark
/// (docs/benchmarks.md, "Native cases"). The equations, as the case writes them, are in the
/// comment block of lake_step.cpp: that file is the one place to update when the case changes.
///
/// It does the arithmetic the compiled plan does, on the same store: the same GhostBoundary
/// (rebuilt, refreshed and confining as the executor and the integrator do) and a
/// NeighbourSearch of its own, rebuilt where the executor rebuilds its lists (when positions or
/// the support radius R changed), so the lists are the same, pair for pair.
#include <memory>
#include <vector>

#include "case_harness.hpp"
#include "seiche/particles/neighbour_search.hpp"

namespace seiche::bench {

class NativeLakeStep {
 public:
  explicit NativeLakeStep(CaseHarness& harness);
  /// One step at (harness.time(), harness.time_step()) on `threads` OpenMP threads.
  void step(int threads);
  /// Call when the positions changed outside step() (e.g. a restored state).
  void positions_changed() { lists_valid_ = false; }
  /// Rebuilds the ghosts and the neighbour lists from the current state (what the executor does
  /// iterations + 1 times per step: at the first depth iteration, after each change of R).
  void rebuild_lists(int threads) {
    lists_valid_ = false;
    ensure_lists(threads);
  }
  /// Iterations the depth group took in the last step.
  int depth_iterations() const { return depth_iterations_; }

 private:
  void ensure_lists(int threads);
  void bed(int threads);
  /// The wall images' surface extrapolation r(t) k_v |w| (w . d_j) / (g b_j), d_j = x_j - home_j,
  /// for every particle (0 for real ones, whose home is where they are), into wall_offset_.
  void compute_wall_offsets(int threads);
  /// One depth iteration; returns max |R - R_old| / R.
  double depth_iteration(int threads);
  void slopes(int threads);
  void momentum_and_move(int threads);

  CaseHarness& harness_;
  NeighbourSearch search_;
  bool lists_valid_ = false;
  int depth_iterations_ = 0;
  // Case parameters.
  double g_, manning_, wind_x_, wind_y_, ramp_, wind_coefficient_, wind_speed_, alpha_,
      dissipation_, muscl_, depth_floor_, radius_cap_, ordering_, repulsion_, core_;
  int max_depth_iterations_;
  // Store fields.
  FieldId bed_, depth_, surface_, velocity_, volume_, area_, radius_, initial_radius_,
      number_density_, image_distance_, initial_number_density_, old_radius_, velocity_x_gradient_, velocity_y_gradient_, home_x_, home_y_,
      kernel_sum_, m_xx_, m_xy_, m_yx_, m_yy_, surface_gradient_;
  // Fresh arrays for what a pass writes while other particles read it at j, and per-particle
  // values of j hoisted out of the pair loops (ghosts included).
  std::vector<double> next_area_, next_depth_, next_velocity_[2], next_position_[2], celerity_,
      wall_offset_, grad_operand_[2];
};

}  // namespace seiche::bench
