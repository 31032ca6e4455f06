#pragma once
/// \file
/// \brief The hand-written step of xml_cases/heat_2d.xml, for the compiled-against-native
/// benchmark (docs/benchmarks.md, "Native cases"). The case's one group and its integrator:
///   diffuse:   dT/dt = kappa laplace(T),
///              laplace(T)_i = 2 sum_j V_j (T_i - T_j) F_ij(R_i)      (seed eq. 8, Brookshaw 1985)
///   symplectic Euler: T <- T + dt dT/dt
/// (the group `exact` only feeds the output, so a step does not run it). The particles never
/// move, so the executor's neighbour list stays valid and is used as it is.
#include <vector>

#include "case_harness.hpp"

namespace seiche::bench {

class NativeHeatStep {
 public:
  explicit NativeHeatStep(CaseHarness& harness);
  /// One step at (harness.time(), harness.time_step()) on `threads` OpenMP threads.
  void step(int threads);

 private:
  CaseHarness& harness_;
  double kappa_;
  FieldId temperature_, volume_, radius_;
  std::vector<double> next_temperature_;
};

}  // namespace seiche::bench
