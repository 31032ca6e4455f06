#pragma once
/// \file
/// \brief A shipped case set up as `seiche run` sets it up (case reader with --set overrides,
/// compiler, particle store, wall ghosts, executor, symplectic Euler, initial groups), without
/// output or run.log, so that a benchmark can time one compiled step and a hand-written one on
/// the very same particles, sorted data, neighbour lists and ghosts.
///
///     auto harness = CaseHarness::load("xml_cases/heat_2d.xml", {{{"dx", "0.01"}}}, error);
///     harness->warm_up(20);          // case steps, so that the state is not the trivial one
///     harness->save();               // the state every timed step starts from
///     harness->compiled_step(2);     // Plan::groups once at (time, dt), rates applied
///     harness->restore();
#include <memory>
#include <string>
#include <vector>

#include "seiche/case/case_reader.hpp"
#include "seiche/core/model.hpp"
#include "seiche/exec/executor.hpp"
#include "seiche/expr/plan.hpp"
#include "seiche/particles/boundary.hpp"
#include "seiche/particles/particle_store.hpp"
#include "seiche/time/integrator.hpp"

namespace seiche::bench {

/// Wall seconds of each start-up phase of load(), in the order a run takes them.
struct StartupTimes {
  /// "read case", "compile", "fill particles", "executor", "initial group 'g' (k iterations)"
  std::vector<std::pair<std::string, double>> phases;
};

class CaseHarness {
 public:
  /// nullptr with the diagnostics in `error` when the case does not read, compile or fill.
  /// With `times`, the wall time of each phase is recorded there.
  static std::unique_ptr<CaseHarness> load(const std::string& path, const CaseOverrides& overrides,
                                           std::string& error, StartupTimes* times = nullptr);

  ParticleStore& store() { return *store_; }
  Executor& executor() { return *executor_; }
  /// The case's walls, nullptr when it has none (the executor is then given none either).
  GhostBoundary* walls() { return walls_->empty() ? nullptr : walls_.get(); }
  const Model& model() const { return model_; }
  const plan::Plan& plan() const { return plan_; }

  /// The value of a case parameter (after --set); throws std::out_of_range when there is none.
  double parameter(const std::string& name) const;
  /// The store field of a plan field; throws std::out_of_range when the plan has none.
  FieldId field(const std::string& name) const;
  /// The plan's group of that name; throws std::out_of_range when there is none.
  const plan::GroupPlan& group(const std::string& name) const;

  /// The time and step the timed steps run at (set by warm_up, kept by the steps).
  double time() const { return time_; }
  double time_step() const { return dt_; }

  /// `steps` steps as a run takes them: the case's time step, then the symplectic Euler step,
  /// t advanced; then the particles are sorted by cell (as a run does every 20 steps) and the
  /// time step of the reached state is computed. steps = 0 only sorts and computes dt.
  void warm_up(int steps);
  /// One compiled step at (time(), time_step()): every group of Plan::groups once, in order, each
  /// followed by its rates (symplectic Euler, seed eq. 16), as `seiche run` steps.
  void compiled_step(int threads);

  /// Keeps / puts back every field of the real particles. With `positions_moved`, restore() tells
  /// the executor that the positions changed (its lists and ghosts are rebuilt by the next pair
  /// stage, as after a step that moved the particles); a case whose particles never move passes
  /// false and keeps its lists.
  void save();
  void restore(bool positions_moved);

 private:
  CaseHarness() = default;
  void compute_time_step();

  Model model_;
  plan::Plan plan_;
  std::unique_ptr<ParticleStore> store_;
  std::unique_ptr<GhostBoundary> walls_;
  std::unique_ptr<Executor> executor_;
  std::unique_ptr<time::StepContext> context_;
  std::unique_ptr<time::TimeIntegrator> integrator_;
  std::vector<std::vector<double>> saved_;  ///< per field component, real particles
  double time_ = 0.0, dt_ = 0.0;
};

/// Field values of the real particles, one array per (field, component), for comparisons.
struct FieldCapture {
  std::vector<std::string> names;  ///< "v.x", "b", ...
  std::vector<std::vector<double>> values;
};
FieldCapture capture(CaseHarness& harness, const std::vector<std::string>& fields);

/// The largest |a - b| over particles divided by the field's scale max |b|, per captured array,
/// and the worst of them.
struct Agreement {
  std::vector<std::pair<std::string, double>> per_field;
  double worst = 0.0;
  std::string worst_field;
  std::size_t worst_particle = 0;  ///< store index where worst_field differs most
  double worst_compiled = 0.0, worst_native = 0.0;
  std::string describe() const;
};
Agreement compare(const FieldCapture& compiled, const FieldCapture& native);

}  // namespace seiche::bench
