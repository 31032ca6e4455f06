#pragma once
/// \file
/// \brief The simulation driver: from a Model and its compiled Plan, places the particles, runs
/// the initial groups, then advances time step by step (integrator, time-step control landing on
/// every output time, reordering, wall confinement, failure check) and writes the output
/// (run_output.hpp), the checkpoints and run.log.
///
///     auto simulation = seiche::time::Simulation::create(model, plan, options, diagnostics);
///     if (!simulation) { print(diagnostics); return 2; }
///     seiche::time::RunResult result = simulation->run(&observer);
///
/// One step from t (docs/integrators.md): reorder every `reorder_every` steps; keep a copy of the
/// state (the last good state, written if the step fails); run Plan::time_step with t in slot 0;
/// cap by the integrator's max_time_step; fail on a step that is not a number, infinite, negative
/// or below 1e-12 of the end time; shorten to land on the
/// next output time or stop time; the integrator advances; check the state; write a frame when t
/// is an output time.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "seiche/core/diagnostics.hpp"
#include "seiche/core/model.hpp"
#include "seiche/exec/executor.hpp"
#include "seiche/expr/plan.hpp"
#include "seiche/io/run_log.hpp"
#include "seiche/particles/boundary.hpp"
#include "seiche/particles/particle_store.hpp"
#include "seiche/time/backend_choice.hpp"
#include "seiche/time/failure_check.hpp"
#include "seiche/time/integrator.hpp"
#include "seiche/time/output_schedule.hpp"
#include "seiche/time/run_output.hpp"
#include "seiche/time/run_profile.hpp"

namespace seiche::io {
struct Checkpoint;
}  // namespace seiche::io

namespace seiche::time {

struct RunOptions {
  std::string output_directory;  ///< created if missing
  double stop_time = 0.0;        ///< --end-time; 0: the case's end time
  std::int64_t max_steps = -1;   ///< --max-steps: steps this run may take; -1: no limit
  int threads = 1;               ///< OpenMP threads of the run (set with omp_set_num_threads)
  std::string restart_file;      ///< --restart: continue from this checkpoint
  int checkpoint_every = -1;     ///< --checkpoint-every: frames; -1: the case's checkpoint_every
  int keep_checkpoints = 2;      ///< --keep-checkpoints: the newest this run keeps; 0: all
  std::string case_hash;         ///< of the case and model text and --set values (case_hash)
  /// (path relative to the case's folder, hash of the bytes) of every data file the case read;
  /// checkpoints record them, and a restart on changed data is refused naming the file.
  std::vector<std::pair<std::string, std::string>> data_files;
  std::vector<std::string> log_header;  ///< lines run.log starts with (version, command line...)
  int reorder_every = 20;        ///< sort particles by cell every this many steps (0: never)
  /// --profile: time the phases and kinds of work (run_profile.hpp); run.log gets the table.
  bool profile = false;
  /// --backend: how the stages are evaluated (backend_choice.hpp).
  BackendRequest backend = BackendRequest::Auto;
};

enum class RunStatus {
  Finished,           ///< reached the case's end time
  StoppedAtEndTime,   ///< reached --end-time
  StoppedAtMaxSteps,  ///< took --max-steps steps
  NumericalFailure,   ///< exit code 3
};

struct RunResult {
  RunStatus status = RunStatus::Finished;
  std::string message;  ///< for a failure: step, time, field, particle id and position
  double time = 0.0;
  std::uint64_t step = 0;
  std::string last_checkpoint;
};

class Simulation;

/// \brief Hooks for progress display and tests; every call happens on the driver's thread.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void on_step(const Simulation&) {}
  virtual void on_frame(const Simulation&, const std::string& /*frame_file*/) {}
  virtual void on_warning(const std::string& /*text*/) {}
};

class Simulation {
 public:
  /// Places the particles (or restores them from options.restart_file), builds the boundary and
  /// executor, runs the initial groups (not on a restart), opens the output folder and run.log.
  /// nullptr with errors in `diagnostics` (a checkpoint of another case, a set without particles,
  /// an output folder that cannot be created, an unknown integrator ...).
  static std::unique_ptr<Simulation> create(Model model, plan::Plan plan, const RunOptions& options,
                                            DiagnosticSink& diagnostics);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs to the stop time, the step limit or a failure; writes the last frame and a checkpoint.
  /// An initial state that already fails the check writes neither (last_checkpoint is empty).
  RunResult run(RunObserver* observer = nullptr);

  double time() const { return time_; }
  double last_step() const { return dt_; }
  std::uint64_t step() const { return step_; }
  const OutputSchedule& schedule() const { return schedule_; }
  const Model& model() const { return model_; }
  const plan::Plan& plan() const { return plan_; }
  const ParticleStore& store() const { return *store_; }
  /// The store field of a plan field name, -1 when there is none.
  FieldId field(const std::string& name) const;
  const RunOutput& output() const { return *output_; }
  std::uint64_t capped_iterations() const { return capped_iterations_; }
  /// The last run's profile (run_profile.hpp): wall time, steps and counts always, the times of
  /// phases and work with RunOptions::profile.
  const RunProfile& profile() const { return profile_; }

 private:
  Simulation(Model model, plan::Plan plan, const RunOptions& options);
  /// The run's set-up, in this order: the steps below; false (with errors) when the run
  /// cannot start.
  bool set_up(DiagnosticSink& diagnostics);
  /// The integrator scheme, its needs of the plan, the end time and --end-time.
  void check_integrator(DiagnosticSink& diagnostics);
  /// Reads --restart's checkpoint (false when it cannot be read); an error when it belongs to
  /// another case.
  bool read_restart_checkpoint(std::optional<io::Checkpoint>& checkpoint,
                               DiagnosticSink& diagnostics) const;
  /// The particle store (filled unless restarting), walls, executor, step context and the
  /// fields the integrator advances.
  bool build_engine(bool fill_particles, DiagnosticSink& diagnostics);
  /// An error for each particle set that places particles outside the walls (a wall would move
  /// them at the first step).
  bool check_particles_inside_walls(DiagnosticSink& diagnostics) const;
  /// The checkpoint's particles, time, step and counters.
  bool restore_state(const io::Checkpoint& checkpoint, int& frames_written,
                     DiagnosticSink& diagnostics);
  /// The case's <limit>s as field bounds.
  bool read_limits(DiagnosticSink& diagnostics);
  /// The output folder's writer and run.log (appended to when restarting, `checkpoint` the
  /// restart's, whose extra entries the tracks continue from; nullptr for a fresh run).
  bool open_output(int frames_written, const io::Checkpoint* checkpoint, DiagnosticSink& diagnostics);
  /// run.log's header: case, threads, integrator, particle sets, plan, warnings.
  void log_run_header(bool restart, const DiagnosticSink& diagnostics);
  /// run() without its profile.
  RunResult run_or_fail_in_output(RunObserver* observer);
  /// run_or_fail_in_output without the catch of a data function's failure in the output-only
  /// fields.
  RunResult run_steps(RunObserver* observer);
  /// The initial values and <initialise> groups; false (with an error) when a data function
  /// has no value at a particle.
  bool run_initial_groups(DiagnosticSink& diagnostics);
  /// The evaluation backend (RunOptions::backend), with the steps the run is expected to take at
  /// its first time step; false (with an error) when --backend native cannot be built.
  bool install_backend(DiagnosticSink& diagnostics);
  std::optional<double> requested_step(std::string& problem);
  /// The state at t = 0 checked as after a step, and the fields given an <initial> value too
  /// (the limits on any of these fields with them).
  std::optional<NumericalFailure> find_initial_failure() const;
  void write_frame(RunObserver* observer);
  std::string write_checkpoint();
  void log(const std::string& text);
  void note_capped_groups(RunObserver* observer);
  /// The tally of `phase`, timed with --profile; `calls` 0 for the second part of one call.
  exec::ScopedTally time_phase(Phase phase, std::uint64_t calls = 1) {
    return exec::ScopedTally(profile_[phase], profile_.timed, calls);
  }
  /// Starts the run's clock and the executor's profile.
  void start_profile();
  /// Stops the clock, takes the executor's profile and logs the summary (and the table).
  void finish_profile(std::uint64_t steps);

  Model model_;
  plan::Plan plan_;
  RunOptions options_;
  OutputSchedule schedule_;
  std::unique_ptr<ParticleStore> store_;
  std::unique_ptr<GhostBoundary> walls_;
  std::unique_ptr<Executor> executor_;
  std::unique_ptr<TimeIntegrator> integrator_;
  std::unique_ptr<StepContext> context_;
  std::unique_ptr<RunOutput> output_;
  std::unique_ptr<io::RunLog> log_;
  std::vector<FieldId> state_fields_;
  std::vector<FieldBound> limits_;  ///< the case's <limit>s, checked after every step
  double time_ = 0.0;
  double dt_ = 0.0;
  std::uint64_t step_ = 0;
  std::uint64_t capped_iterations_ = 0;
  std::uint64_t capped_warnings_logged_ = 0;
  RunProfile profile_;
  exec::ProfileClock::time_point run_start_{};
  std::string backend_line_;  ///< run.log's line about the backend
};

/// \brief "finished at the end time", "stopped by --max-steps", ... for messages and the log.
const char* describe(RunStatus status);

}  // namespace seiche::time
