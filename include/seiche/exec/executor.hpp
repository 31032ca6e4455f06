#pragma once
/// \file
/// \brief Runs the Programs of a Plan over a ParticleStore.
///
/// The executor owns the runtime side of neighbour operators: it builds neighbour lists when a
/// pair stage needs them and positions or radii changed since the last build, refreshes ghost
/// particles before a pair stage reads fields at j, and evaluates every stage in gather form
/// (each particle writes only itself, into fresh arrays swapped in after the stage), OpenMP over
/// particles. Results are bitwise identical for any thread count.
///
/// Neighbour lists use a skin (neighbour_search.hpp): a full build makes candidate lists and
/// candidate ghosts with a margin; writing positions or the radius field only marks the lists
/// stale, and the next pair stage refines them (ghosts moved with GhostBoundary::follow, lists
/// filtered) when the candidates are still valid, else rebuilds. Either way the lists and ghosts
/// equal those of a fresh build, so results do not depend on the skin. The environment variable
/// SEICHE_NEIGHBOUR_SKIN sets the skin fraction (0 turns the skin off: every change rebuilds
/// without candidates, as before the skin); SEICHE_NEIGHBOUR_STATS=1 prints the counts of full
/// builds and refinements to stderr when the executor ends.
///
/// The evaluation itself sits behind `Backend`, so a native (generated C++) backend can follow
/// the bytecode one. Compile once, run many: each stage of the plan is checked and prepared by the
/// backend at its first run and kept for every later one (a program that is not the plan's is
/// prepared at each run).
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "seiche/exec/data_failure.hpp"
#include "seiche/exec/work_profile.hpp"
#include "seiche/expr/plan.hpp"
#include "seiche/particles/boundary.hpp"
#include "seiche/particles/neighbour_search.hpp"
#include "seiche/particles/particle_store.hpp"

namespace seiche {

/// What a backend needs to run one stage.
struct StageContext {
  ParticleStore& store;
  const NeighbourList* neighbours;      ///< pair stages only (lists of the store's real particles)
  const std::vector<int>& store_field;  ///< plan field index -> store FieldId
  std::vector<double>& scalars;         ///< scalar slots
  int threads;                          ///< OpenMP threads; <= 0: OpenMP's default
  /// The plan's data functions (Data1-3 instructions) and where a lane without a value is
  /// recorded (data_failure.hpp); null when the plan calls none.
  const std::vector<plan::PlanDataFunction>* data_functions = nullptr;
  exec::DataFailureLog* data_failures = nullptr;
};

/// What a backend keeps of one stage between its runs (made once, by Backend::prepare).
struct PreparedStage {
  virtual ~PreparedStage() = default;
};

class Backend {
 public:
  virtual ~Backend() = default;
  /// Checks `stage` (a malformed one throws std::logic_error) and does once what does not change
  /// from run to run (for the bytecode: register renumbering, hoisting, superinstructions). The
  /// context names the store and fields the stage will run on.
  virtual std::unique_ptr<PreparedStage> prepare(const plan::Stage& stage,
                                                 const StageContext& context) = 0;
  /// Evaluates a stage `prepare` made ready and writes its stores (fields: into fresh arrays then
  /// swapped in; a reduction: into its scalar slot).
  virtual void run(const plan::Stage& stage, const PreparedStage& prepared,
                   StageContext& context) = 0;
  /// prepare, then run: for a stage that runs once.
  void run(const plan::Stage& stage, StageContext& context) {
    run(stage, *prepare(stage, context), context);
  }
  virtual const char* name() const = 0;
};

/// The register-bytecode backend: each instruction is a loop over a block of particles or pairs.
/// Pointwise code follows muparser's semantics (comparisons give 1/0, `&&`/`||` test non-zero,
/// sign(0) = 0, rint(v) = floor(v + 0.5)); a pair store is summed over j in list order; sums of
/// reductions are taken over fixed chunks, so every result is the same for any thread count.
/// A malformed stage (e.g. a kernel op in a pointwise stage) throws std::logic_error.
std::unique_ptr<Backend> make_bytecode_backend();

/// How make_native_backend went.
struct NativeBackendReport {
  int native_stages = 0;    ///< pair stages that run generated code
  int bytecode_stages = 0;  ///< pair stages left to the bytecode (a data function call)
  int native_pointwise_stages = 0;    ///< pointwise stages that run generated code
  int bytecode_pointwise_stages = 0;  ///< pointwise stages left to the bytecode (data calls)
  int hoisted_values = 0;  ///< values of j alone computed once per particle, not once per pair
  int guarded_summands = 0;  ///< summands `c ? a : b` whose a is computed only where c holds
  bool from_cache = false;  ///< the library was compiled by an earlier run
  double compile_seconds = 0.0;
  std::string library;  ///< the shared library's path
  std::string failure;  ///< why there is no native backend (empty when there is one)
};

/// The native backend: every pair and pointwise stage of `plan` written out as C++
/// (src/exec/native_source.hpp), compiled once with the system compiler into a cached shared
/// library and loaded; reduction and scalar stages, and stages that call a data function, run on
/// the bytecode. Its values are bitwise those of the bytecode backend. With no pair stage to
/// write, nothing is compiled and every stage runs on the bytecode. Null, with report.failure
/// saying why, when the library cannot be built or loaded.
std::unique_ptr<Backend> make_native_backend(const plan::Plan& plan, NativeBackendReport& report);

class Executor {
 public:
  /// Adds the plan's fields to `store` (which holds the particles' positions already).
  Executor(const plan::Plan& plan, ParticleStore& store, GhostBoundary* ghosts,
           const double* domain_lower, const double* domain_upper, int threads);
  ~Executor();

  /// Runs the stages of `program` in order. Throws exec::DataFunctionFailure after a stage in
  /// which a data function (a raster) had no value at a particle (data_failure.hpp).
  void run(const plan::Program& program);
  /// Runs one group: its body, then its `until` test, repeated until the test's result is
  /// non-zero or max_iterations bodies ran; returns the number of iterations, and sets
  /// `converged` (true when the group is not iterated, false when the cap was hit).
  int run_group(const plan::GroupPlan& group, bool& converged);

  double scalar(int slot) const { return scalars_[slot]; }
  void set_scalar(int slot, double value) { scalars_[slot] = value; }
  /// Plan field index -> store FieldId.
  int store_field(int plan_field) const { return store_field_[plan_field]; }

  /// Tells the executor that positions (or radii) changed outside a stage, e.g. in the
  /// integrator: the lists are refined (or rebuilt) before the next pair stage.
  void positions_changed() { mark_stale(); }
  /// Sorts particles by cell for locality (call every k steps); the next pair stage rebuilds.
  void reorder();

  /// The neighbour skin as a fraction of the largest radius (NeighbourSearch::set_skin_fraction);
  /// <= 0 turns the skin off. Takes effect at the next full build.
  void set_neighbour_skin(double fraction);
  double neighbour_skin() const { return skin_fraction_; }
  /// How the lists were brought up to date so far: full builds and refinements.
  std::uint64_t neighbour_builds() const { return neighbour_builds_; }
  std::uint64_t neighbour_refinements() const { return neighbour_refinements_; }

  /// Replaces the evaluation backend (e.g. by a native one); the bytecode backend by default.
  void set_backend(std::unique_ptr<Backend> backend);
  /// How many stage preparations ran so far (once per stage of the plan that ran).
  std::uint64_t stage_preparations() const { return stage_preparations_; }
  const Backend& backend() const { return *backend_; }

  const NeighbourList& neighbours() const { return search_.list(); }
  std::size_t pair_count() const { return search_.list().pair_count(); }
  int threads() const { return threads_; }
  /// Threads for the following stages and neighbour builds (<= 0: OpenMP's default).
  void set_threads(int threads);

  /// The work done since the last reset_profile (work_profile.hpp): counts always, wall times
  /// while timing is on.
  const exec::WorkProfile& profile() const { return profile_; }
  void reset_profile() {
    profile_ = {};
    profiled_groups_.clear();
  }
  /// Times every stage, neighbour update, ghost update, sort and group run from now on.
  void set_timing(bool on) { timing_ = on && exec::kProfilingCompiled; }
  bool timing() const { return timing_; }

 private:
  /// Brings ghosts and neighbour lists up to date for `radius_field` (a plan field): nothing
  /// when current, a refinement when stale and the candidates are still valid, else a build.
  void ensure_neighbours(int radius_field);
  /// Refines stale lists; false when the candidates are no longer valid.
  bool refine_neighbours(FieldId radius);
  void build_neighbours(FieldId radius);
  void mark_stale() {
    if (neighbours_ == NeighbourState::Current) neighbours_ = NeighbourState::Stale;
  }
  /// Runs one stage with its kept preparation (made at its first run).
  void run_stage(const plan::Stage& stage, StageContext& context);
  /// The radius field of the first pair stage of the plan's groups (for sorting), or -1.
  int first_radius_field() const;
  /// run_group without the profile's bookkeeping.
  int iterate_group(const plan::GroupPlan& group, bool& converged);
  /// Updates the ghosts' copies of the fields `stage` reads at j.
  void refresh_ghosts(const plan::Stage& stage);
  /// The tally of `group` in profile_ (added at its first run).
  exec::GroupTally& group_tally(const plan::GroupPlan& group);
  /// Records one run of `group` that took `iterations` and `seconds` (0 while not timing).
  void count_group_run(const plan::GroupPlan& group, int iterations, bool converged,
                       double seconds);

  const plan::Plan& plan_;
  ParticleStore& store_;
  GhostBoundary* ghosts_;
  NeighbourSearch search_;
  std::unique_ptr<Backend> backend_;
  /// Every stage of plan_, with its preparation by backend_ (null until the stage first runs).
  std::unordered_map<const plan::Stage*, std::unique_ptr<PreparedStage>> prepared_;
  std::uint64_t stage_preparations_ = 0;
  /// Throws DataFunctionFailure for the failure the last stage recorded, if any.
  void throw_data_failure();

  std::vector<int> store_field_;
  std::vector<double> scalars_;
  exec::DataFailureLog data_failures_;
  /// Invalid: build before use. Stale: positions or radii changed since the lists were made
  /// (refine or build). Current: the lists and ghosts fit the store.
  enum class NeighbourState { Invalid, Stale, Current };
  NeighbourState neighbours_ = NeighbourState::Invalid;
  int neighbours_radius_field_ = -1;
  double skin_fraction_ = NeighbourSearch::default_skin_fraction;
  bool skin_in_use_ = false;  ///< the last build made candidates
  std::uint64_t neighbour_builds_ = 0, neighbour_refinements_ = 0;
  bool print_neighbour_stats_ = false;
  exec::WorkProfile profile_;
  std::vector<const plan::GroupPlan*> profiled_groups_;  ///< profile_.groups[k] is of this group
  bool timing_ = false;
  int threads_;
};

}  // namespace seiche
