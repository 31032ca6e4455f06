#pragma once
/// \file
/// \brief Time integrators: one small class per scheme, selected by the case's
/// `<integrator scheme="...">` through one explicit registry (integrator_registry.cpp, a line per
/// scheme; the keyword, the file and the class share one name). docs/integrators.md describes each.
///
/// An integrator advances every (field, rate) pair the compiled groups declare
/// (plan::GroupPlan::rates) over the particles of the group's set by one step dt, running the
/// groups' bodies as often as its scheme needs. Assignments inside groups apply directly.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seiche/exec/executor.hpp"
#include "seiche/expr/plan.hpp"
#include "seiche/particles/boundary.hpp"
#include "seiche/particles/particle_store.hpp"

namespace seiche::time {

/// \brief What an integrator works on, and the bookkeeping it shares with the driver.
class StepContext {
 public:
  StepContext(const plan::Plan& plan, ParticleStore& store, Executor& executor,
              const GhostBoundary* walls, FieldId velocity_field);

  const plan::Plan& plan() const { return plan_; }
  ParticleStore& store() { return store_; }
  Executor& executor() { return executor_; }

  /// Sets t (slot 0) and dt (slot 1) for the groups that run next.
  void set_time(double t, double dt);
  /// Runs one group (iterated as the plan says) and counts it when it hit its iteration cap.
  void run_group(const plan::GroupPlan& group);
  /// field += scale * rate over the particles of `set` (every component); then, when the field
  /// moves particles (x) or is a support radius, tells the executor and, for x, confines the
  /// particles to the walls.
  void advance(int set, int field, int rate, double scale);
  /// Called after the integrator wrote `field` by other means (e.g. a combination of stages).
  void field_changed(int field);

  /// Group runs of this step that hit their iteration cap without converging, by group name.
  const std::vector<std::string>& capped_groups() const { return capped_groups_; }
  void clear_capped_groups() { capped_groups_.clear(); }

  /// Real particles a wall has pushed back into the water since the run began (each push of
  /// each particle counts once per confinement; periodic wraps do not count).
  std::uint64_t confined_particles() const { return confined_particles_; }
  /// The count a restarted run continues from.
  void set_confined_particles(std::uint64_t count) { confined_particles_ = count; }

 private:
  const plan::Plan& plan_;
  ParticleStore& store_;
  Executor& executor_;
  const GhostBoundary* walls_;
  FieldId velocity_field_;
  std::vector<bool> moves_neighbours_;  ///< per plan field: x or a radius field of a pair stage
  std::vector<std::string> capped_groups_;
  std::uint64_t confined_particles_ = 0;
};

class TimeIntegrator {
 public:
  virtual ~TimeIntegrator() = default;
  /// Advances the state from `t` to `t + dt`.
  virtual void step(StepContext& context, double t, double dt) = 0;
  virtual const char* name() const = 0;
};

struct IntegratorInfo {
  std::string name;         ///< the case keyword, e.g. "symplectic_euler"
  std::string description;  ///< one line, for --help and the docs
  /// The step ends with a combination of stage values (Heun: the mean of the start and the second
  /// stage): each advanced field keeps one start state, so its rates must come from one group, and
  /// an <equation> assigning it would be overwritten. The case reader and the driver check both.
  bool combines_stages = false;
  std::function<std::unique_ptr<TimeIntegrator>()> make;
};

/// Every integrator, in registry order.
const std::vector<IntegratorInfo>& integrator_registry();
/// The registry entry of that keyword, or nullptr when the name is unknown.
const IntegratorInfo* find_integrator(const std::string& name);
/// The integrator of that keyword, or nullptr when the name is unknown.
std::unique_ptr<TimeIntegrator> make_integrator(const std::string& name);

}  // namespace seiche::time
