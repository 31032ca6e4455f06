#include "seiche/time/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "seiche/io/atomic_file.hpp"
#include "seiche/io/checkpoint.hpp"
#include "seiche/time/particle_setup.hpp"

namespace seiche::time {
namespace {

/// A time step below this fraction of the end time is a collapse (product.md, exit code 3).
constexpr double kCollapsedStepFraction = 1e-12;
/// Capped-iteration warnings shown on the terminal; the log gets a few more, then a summary.
constexpr std::uint64_t kWarningsShown = 3;
constexpr std::uint64_t kWarningsLogged = 20;

/// Why a requested time step cannot be taken: not a number, infinite, negative, or collapsed.
std::string unusable_step(double requested, double end_time) {
  const std::string source = "the time step (the value of <time_step>) is ";
  if (std::isnan(requested)) return source + "nan: not a number";
  if (std::isinf(requested)) return source + (requested > 0 ? "infinite" : "-inf");
  if (requested < 0.0) return source + "negative: " + number_text(requested);
  return "the time step collapsed to " + number_text(requested) + " (below 1e-12 of the end time " +
         number_text(end_time) + ")";
}

}  // namespace

const char* describe(RunStatus status) {
  switch (status) {
    case RunStatus::Finished: return "finished at the end time";
    case RunStatus::StoppedAtEndTime: return "stopped at --end-time";
    case RunStatus::StoppedAtMaxSteps: return "stopped by --max-steps";
    case RunStatus::NumericalFailure: return "stopped by a numerical failure";
  }
  return "stopped";
}

Simulation::Simulation(Model model, plan::Plan plan, const RunOptions& options)
    : model_(std::move(model)),
      plan_(std::move(plan)),
      options_(options),
      schedule_(model_.integrator.end_time, model_.output.frames, options.stop_time) {}

Simulation::~Simulation() = default;

std::unique_ptr<Simulation> Simulation::create(Model model, plan::Plan plan,
                                               const RunOptions& options,
                                               DiagnosticSink& diagnostics) {
  std::unique_ptr<Simulation> simulation(new Simulation(std::move(model), std::move(plan), options));
  if (!simulation->set_up(diagnostics)) return nullptr;
  return simulation;
}

FieldId Simulation::field(const std::string& name) const {
  const int k = plan_.find_field(name);
  return k >= 0 ? executor_->store_field(k) : FieldId{-1};
}

bool Simulation::set_up(DiagnosticSink& diagnostics) {
  // Every OpenMP region of the run (executor, neighbour search, ...) uses the run's thread count.
  if (options_.threads > 0) omp_set_num_threads(options_.threads);
  check_integrator(diagnostics);
  std::optional<io::Checkpoint> checkpoint;
  const bool restart = !options_.restart_file.empty();
  if (restart && !read_restart_checkpoint(checkpoint, diagnostics)) return false;
  if (diagnostics.has_errors()) return false;
  if (!build_engine(!restart, diagnostics)) return false;
  int frames_written = 0;
  if (restart && !restore_state(*checkpoint, frames_written, diagnostics)) return false;
  if (!read_limits(diagnostics)) return false;
  // The initial state before anything is written: a data function (a raster) without a value
  // there is an invalid case (exit code 2), and the output folder is not made.
  if (!restart && !run_initial_groups(diagnostics)) return false;
  if (!install_backend(diagnostics)) return false;
  if (!open_output(frames_written, checkpoint ? &*checkpoint : nullptr, diagnostics)) return false;
  log_run_header(restart, diagnostics);
  if (!restart) note_capped_groups(nullptr);
  return true;
}

void Simulation::check_integrator(DiagnosticSink& diagnostics) {
  const Integrator& settings = model_.integrator;
  integrator_ = make_integrator(settings.scheme);
  if (!integrator_) {
    std::vector<std::string> names;
    for (const IntegratorInfo& info : integrator_registry()) names.push_back(info.name);
    diagnostics.error(settings.where, "unknown integrator scheme '" + settings.scheme +
                                          "'; allowed are " + join_alternatives(names));
  }
  const IntegratorInfo* scheme = find_integrator(settings.scheme);
  if (scheme != nullptr && scheme->combines_stages) {
    // One start state per advanced field (IntegratorInfo::combines_stages): rates in two groups
    // would be ambiguous.
    std::vector<std::pair<int, int>> advanced;  // (set, field)
    for (const plan::GroupPlan& group : plan_.groups)
      for (const auto& [target, rate] : group.rates) {
        const std::pair<int, int> key{group.set, target};
        if (std::find(advanced.begin(), advanced.end(), key) != advanced.end())
          diagnostics.error(settings.where, "scheme '" + settings.scheme +
                                                "' needs each field's rate in one group; '" +
                                                plan_.fields[target].name + "' has rates in several");
        advanced.push_back(key);
      }
  }
  if (plan_.time_step.result_slot < 0 && !(settings.max_time_step > 0.0))
    diagnostics.error(settings.where, "the integrator needs a time_step expression or max_dt");
  if (!(settings.end_time > 0.0))
    diagnostics.error(settings.where, "the integrator's end_time must be positive");
  else if (options_.stop_time > settings.end_time)
    diagnostics.error({"command line", 0, 0},
                      "--end-time " + number_text(options_.stop_time) + " is after the case's end "
                      "time " + number_text(settings.end_time) + " (end_time of <integrator>, " +
                          file_and_line(settings.where) +
                          "); a run stops at its end time");
}

bool Simulation::read_restart_checkpoint(std::optional<io::Checkpoint>& checkpoint,
                                         DiagnosticSink& diagnostics) const {
  try {
    checkpoint = io::read_checkpoint(options_.restart_file);
  } catch (const io::IoError& error) {
    diagnostics.error({options_.restart_file, 0, 0}, error.what());
    return false;
  }
  for (const std::string& mismatch :
       io::restart_mismatches(*checkpoint, options_.case_hash, options_.data_files))
    diagnostics.error({options_.restart_file, 0, 0}, mismatch);
  return true;
}

bool Simulation::build_engine(bool fill_particles, DiagnosticSink& diagnostics) {
  try {
    store_ = build_particle_store(model_, plan_, fill_particles, options_.threads, diagnostics);
  } catch (const exec::DataFunctionFailure& failure) {  // a region test sampling a raster
    diagnostics.error(failure.declared_at, std::string(failure.what()) +
                                               " (in a particle set's <region> test)");
    return false;
  }
  if (!store_) return false;
  walls_ = std::make_unique<GhostBoundary>(model_.boundaries, model_.dimension,
                                           model_.domain_lower.data(), model_.domain_upper.data());
  executor_ = std::make_unique<Executor>(plan_, *store_, walls_->empty() ? nullptr : walls_.get(),
                                         model_.domain_lower.data(), model_.domain_upper.data(),
                                         options_.threads);
  if (fill_particles && !check_particles_inside_walls(diagnostics)) return false;
  // The wall confinement reflects the normal part of the velocity the case names (<sph velocity>).
  FieldId velocity = model_.sph.velocity_field.empty() ? FieldId{-1} : field(model_.sph.velocity_field);
  if (velocity >= 0 && store_->field_type(velocity) != FieldType::Vector) velocity = -1;
  context_ = std::make_unique<StepContext>(plan_, *store_, *executor_, walls_.get(), velocity);
  state_fields_ = {store_->position()};
  for (const plan::GroupPlan& group : plan_.groups)
    for (const auto& [target, rate] : group.rates) {
      const FieldId id = executor_->store_field(target);
      if (std::find(state_fields_.begin(), state_fields_.end(), id) == state_fields_.end())
        state_fields_.push_back(id);
    }
  return true;
}

bool Simulation::check_particles_inside_walls(DiagnosticSink& diagnostics) const {
  if (walls_->empty()) return true;
  const int d = model_.dimension;
  for (int s = 0; s < store_->set_count(); ++s) {
    std::size_t outside = 0, first = 0;
    double beyond = 0.0;
    for (std::size_t k = store_->set_begin(s); k < store_->set_end(s); ++k) {
      double point[3] = {0, 0, 0};
      for (int a = 0; a < d; ++a) point[a] = store_->component(store_->position(), a)[k];
      const double distance = walls_->wall_distance(point);
      if (!(distance > 0.0)) continue;
      if (outside++ == 0) {
        first = k;
        beyond = distance;
      }
    }
    if (outside == 0) continue;
    std::string position;
    for (int a = 0; a < d; ++a)
      position += (a ? ", " : "") + number_text(store_->component(store_->position(), a)[first]);
    const auto set = std::find_if(model_.particle_sets.begin(), model_.particle_sets.end(),
                                  [&](const ParticleSet& p) { return p.name == store_->set_name(s); });
    diagnostics.error(set != model_.particle_sets.end() ? set->where : SourceLocation{model_.file, 0, 0},
                      "particle set '" + store_->set_name(s) + "' places " + std::to_string(outside) +
                          " of its " + std::to_string(store_->set_end(s) - store_->set_begin(s)) +
                          " particles outside the walls (the first, id " +
                          std::to_string(store_->ids()[first]) + " at (" + position + "), " +
                          number_text(beyond) +
                          " beyond); the first step would push them onto the wall. Fill the "
                          "basin only: the wall's shape, or a <region> inside it");
  }
  return !diagnostics.has_errors();
}

bool Simulation::restore_state(const io::Checkpoint& checkpoint, int& frames_written,
                               DiagnosticSink& diagnostics) {
  try {
    io::restore_checkpoint(checkpoint, *store_);
  } catch (const io::IoError& error) {
    diagnostics.error({options_.restart_file, 0, 0}, error.what());
    return false;
  }
  executor_->positions_changed();
  time_ = checkpoint.time;
  dt_ = checkpoint.dt;
  step_ = checkpoint.step;
  frames_written = checkpoint.output_index;
  for (const auto& [key, value] : checkpoint.extra)
    if (key == "capped_iterations") capped_iterations_ = std::stoull(value);
    else if (key == "confined_particles") context_->set_confined_particles(std::stoull(value));
  return true;
}

bool Simulation::read_limits(DiagnosticSink& diagnostics) {
  for (const FieldLimit& limit : model_.limits) {
    FieldBound bound;
    bound.field = limit.field == "x" ? store_->position() : field(limit.field);
    if (limit.min) bound.lower = *limit.min;
    if (limit.max) bound.upper = *limit.max;
    if (bound.field < 0) {
      diagnostics.error(limit.where, "field '" + limit.field + "' of <limit> is not a field of the run");
      return false;
    }
    limits_.push_back(bound);
  }
  return true;
}

bool Simulation::open_output(int frames_written, const io::Checkpoint* checkpoint,
                             DiagnosticSink& diagnostics) {
  const bool restart = checkpoint != nullptr;
  try {
    output_ = std::make_unique<RunOutput>(
        model_, plan_, *store_, *executor_, options_.output_directory, frames_written,
        restart ? checkpoint->extra : std::vector<std::pair<std::string, std::string>>{});
    log_ = std::make_unique<io::RunLog>(options_.output_directory + "/run.log",
                                        restart ? io::RunLog::Mode::Append
                                                : io::RunLog::Mode::Truncate);
  } catch (const io::IoError& error) {
    diagnostics.error({options_.output_directory, 0, 0}, error.what());
    return false;
  }
  return true;
}

void Simulation::log_run_header(bool restart, const DiagnosticSink& diagnostics) {
  const Integrator& settings = model_.integrator;
  for (const std::string& line : options_.log_header) log(line);
  log("case: " + model_.file + " (hash " + options_.case_hash + ")");
  for (const auto& [file, hash] : options_.data_files) log("data file: " + file + " (hash " + hash + ")");
  log("threads: " + std::to_string(options_.threads));
  log("integrator: " + settings.scheme + ", end time " + number_text(settings.end_time) +
      (schedule_.stop_time() < settings.end_time
           ? ", stopping at --end-time " + number_text(schedule_.stop_time())
           : std::string()));
  for (int s = 0; s < store_->set_count(); ++s)
    log("particle set '" + store_->set_name(s) + "': " +
        std::to_string(store_->set_end(s) - store_->set_begin(s)) + " particles");
  log(backend_line_);
  log("plan:\n" + plan_.describe());
  for (const auto& [column, reason] : output_->absent_diagnostics())
    log("diagnostics.csv: column " + column + " is empty: " + reason);
  if (restart)
    log("restart from " + options_.restart_file + " at step " + std::to_string(step_) +
        ", t = " + number_text(time_));
  for (const Diagnostic& d : diagnostics.all())
    if (d.severity == Severity::Warning) log(format(d));
}

bool Simulation::run_initial_groups(DiagnosticSink& diagnostics) {
  context_->set_time(0.0, 0.0);
  try {
    for (const plan::GroupPlan& group : plan_.initial) context_->run_group(group);
  } catch (const exec::DataFunctionFailure& failure) {
    diagnostics.error(failure.declared_at,
                      std::string(failure.what()) + " (t = 0, in the initial values or the "
                                                    "<initialise> groups)");
    return false;
  }
  return true;
}

bool Simulation::install_backend(DiagnosticSink& diagnostics) {
  std::string problem;
  const std::optional<double> step = requested_step(problem);
  double steps = step ? std::max(schedule_.stop_time() - time_, 0.0) / *step : 0.0;
  if (options_.max_steps >= 0) steps = std::min(steps, static_cast<double>(options_.max_steps));
  backend_line_ = choose_backend(options_.backend, steps * static_cast<double>(store_->real_count()),
                                 plan_, *executor_, diagnostics);
  return !diagnostics.has_errors();
}

void Simulation::log(const std::string& text) {
  if (log_) log_->line(text);
}

void Simulation::note_capped_groups(RunObserver* observer) {
  for (const std::string& name : context_->capped_groups()) {
    ++capped_iterations_;
    const std::string text = "warning: step " + std::to_string(step_) + ", t = " +
                             number_text(time_) + ": group '" + name +
                             "' hit its iteration cap without converging";
    if (capped_iterations_ <= kWarningsLogged) log(text);
    if (observer && capped_iterations_ <= kWarningsShown)
      observer->on_warning(capped_iterations_ == kWarningsShown
                               ? text + " (further ones are counted in diagnostics.csv)"
                               : text);
  }
  context_->clear_capped_groups();
}

std::optional<double> Simulation::requested_step(std::string& problem) {
  const exec::ScopedTally timer = time_phase(Phase::TimeStepControl);
  const double cap = model_.integrator.max_time_step;
  double requested = cap;
  if (plan_.time_step.result_slot >= 0) {
    executor_->run(plan_.time_step);
    requested = executor_->scalar(plan_.time_step.result_slot);
    if (cap > 0.0 && requested > cap) requested = cap;
  }
  if (std::isfinite(requested) && requested > kCollapsedStepFraction * model_.integrator.end_time)
    return requested;
  problem = "numerical failure at step " + std::to_string(step_ + 1) + ", t = " +
            number_text(time_) + ": " + unusable_step(requested, model_.integrator.end_time);
  return std::nullopt;
}

std::optional<NumericalFailure> Simulation::find_initial_failure() const {
  std::vector<FieldId> fields = state_fields_;
  for (const ParticleSet& set : model_.particle_sets)
    for (const Equation& initial : set.initial_values) {
      const FieldId id = field(initial.field);
      if (id >= 0 && std::find(fields.begin(), fields.end(), id) == fields.end()) fields.push_back(id);
    }
  // A limit on a field the steps compute (no rate, no initial value) holds from step 1 on.
  std::vector<FieldBound> limits;
  for (const FieldBound& limit : limits_)
    if (std::find(fields.begin(), fields.end(), limit.field) != fields.end()) limits.push_back(limit);
  return find_numerical_failure(*store_, fields, model_.domain_lower, model_.domain_upper, limits);
}

void Simulation::write_frame(RunObserver* observer) {
  const exec::ScopedTally timer = time_phase(Phase::Output);
  context_->set_time(time_, dt_);
  output_->write_frame(time_, step_, dt_, capped_iterations_, context_->confined_particles());
  const std::string file = output_->directory() + "/" +
                           io::numbered_file_name(model_.name, output_->frames_written() - 1, ".vtp");
  log("frame " + std::to_string(output_->frames_written() - 1) + " at t = " + number_text(time_) +
      ", step " + std::to_string(step_));
  if (observer) observer->on_frame(*this, file);
}

std::string Simulation::write_checkpoint() {
  const exec::ScopedTally timer = time_phase(Phase::Output);
  const io::RunClock clock{time_, dt_, step_, output_->frames_written()};
  const std::string path = output_->write_checkpoint(
      options_.case_hash, options_.data_files, clock,
      {{"capped_iterations", std::to_string(capped_iterations_)},
       {"confined_particles", std::to_string(context_->confined_particles())}});
  log("checkpoint " + path);
  for (const std::string& removed : output_->prune_checkpoints(path, options_.keep_checkpoints))
    log("checkpoint " + removed + " removed (--keep-checkpoints " +
        std::to_string(options_.keep_checkpoints) + ")");
  return path;
}

void Simulation::start_profile() {
  profile_ = RunProfile{};
  profile_.timed = options_.profile && exec::kProfilingCompiled;
  profile_.particles = store_->real_count();
  profile_.threads = executor_->threads();
  executor_->reset_profile();
  executor_->set_timing(profile_.timed);
  run_start_ = exec::ProfileClock::now();
}

void Simulation::finish_profile(std::uint64_t steps) {
  profile_.wall_seconds =
      std::chrono::duration<double>(exec::ProfileClock::now() - run_start_).count();
  profile_.steps = steps;
  profile_.work = executor_->profile();
  executor_->set_timing(false);
  log(profile_summary(profile_));
  if (profile_.timed) log("profile:\n" + profile_table(profile_));
}

RunResult Simulation::run(RunObserver* observer) {
  const std::uint64_t first_step = step_;
  start_profile();
  RunResult result = run_or_fail_in_output(observer);
  finish_profile(step_ - first_step);
  return result;
}

RunResult Simulation::run_or_fail_in_output(RunObserver* observer) {
  try {
    return run_steps(observer);
  } catch (const exec::DataFunctionFailure& failure) {
    // A data function without a value in a field computed for the output only (the steps
    // succeeded, so the state is good: it is checkpointed, but no frame can be made).
    RunResult result;
    result.status = RunStatus::NumericalFailure;
    result.message = "numerical failure at step " + std::to_string(step_) + ", t = " +
                     number_text(time_) + ", computing the output: " + failure.what();
    log("error: " + result.message);
    result.last_checkpoint = write_checkpoint();
    result.time = time_;
    result.step = step_;
    return result;
  }
}

RunResult Simulation::run_steps(RunObserver* observer) {
  RunResult result;
  const bool restarted = !options_.restart_file.empty();
  if (!restarted) {
    if (const std::optional<NumericalFailure> failure = find_initial_failure()) {
      result.status = RunStatus::NumericalFailure;
      result.message = describe_initial(*failure, model_.dimension);
      log("error: " + result.message);
      log("no frame or checkpoint written: there is no good state to write");
      return result;
    }
    write_frame(observer);
  }
  std::int64_t steps_taken = 0;
  std::uint64_t last_checkpoint_step = static_cast<std::uint64_t>(-1);
  const int checkpoint_every =
      options_.checkpoint_every >= 0 ? options_.checkpoint_every : model_.output.checkpoint_every;
  // The last good state, written instead of the failed one if a step fails: one buffer, refilled
  // every step (fill_checkpoint reuses its arrays).
  io::Checkpoint last_good;

  while (true) {
    if (time_ >= schedule_.stop_time()) {
      result.status = schedule_.stop_time() < schedule_.end_time() ? RunStatus::StoppedAtEndTime
                                                                   : RunStatus::Finished;
      break;
    }
    if (options_.max_steps >= 0 && steps_taken >= options_.max_steps) {
      result.status = RunStatus::StoppedAtMaxSteps;
      break;
    }
    if (options_.reorder_every > 0 && step_ % options_.reorder_every == 0) {
      const exec::ScopedTally timer = time_phase(Phase::Sorting);
      executor_->reorder();
    }
    {
      const exec::ScopedTally timer = time_phase(Phase::Checks);
      io::fill_checkpoint(*store_, options_.case_hash, {time_, dt_, step_, 0}, last_good);
    }

    context_->set_time(time_, dt_);
    std::string problem;
    std::optional<NumericalFailure> failure;
    bool state_changed = false;
    double new_time = time_, dt = 0.0;
    try {
      const std::optional<double> requested = requested_step(problem);
      if (requested) {
        const double target = schedule_.next_landing(time_);
        const LandedStep landed = land_step(time_, *requested, target);
        dt = landed.dt;
        state_changed = true;
        {
          const exec::ScopedTally timer = time_phase(Phase::Integrator);
          integrator_->step(*context_, time_, dt);
        }
        note_capped_groups(observer);
        new_time = landed.lands ? target : time_ + dt;
        const exec::ScopedTally timer = time_phase(Phase::Checks, 0);
        failure = find_numerical_failure(*store_, state_fields_, model_.domain_lower,
                                         model_.domain_upper, limits_);
        if (failure) problem = describe(*failure, step_ + 1, new_time, model_.dimension);
      }
    } catch (const exec::DataFunctionFailure& data_failure) {
      problem = "numerical failure in step " + std::to_string(step_ + 1) + " (from t = " +
                number_text(time_) + "): " + data_failure.what();
    }
    if (!problem.empty()) {
      if (failure || state_changed) {
        io::restore_checkpoint(last_good, *store_);
        executor_->positions_changed();
      }
      log("error: " + problem);
      log("writing the last good state, t = " + number_text(time_) + ", step " +
          std::to_string(step_));
      if (output_->last_frame_time() != time_) write_frame(observer);
      result.last_checkpoint = write_checkpoint();
      result.status = RunStatus::NumericalFailure;
      result.message = problem;
      result.time = time_;
      result.step = step_;
      return result;
    }
    time_ = new_time;
    dt_ = dt;
    ++step_;
    ++steps_taken;
    context_->set_time(time_, dt_);
    output_->after_step(step_, time_);
    if (observer) observer->on_step(*this);
    if (schedule_.is_output_time(time_)) {
      write_frame(observer);
      const int frame = output_->frames_written() - 1;
      if (checkpoint_every > 0 && frame % checkpoint_every == 0) {
        result.last_checkpoint = write_checkpoint();
        last_checkpoint_step = step_;
      }
    }
  }
  if (output_->last_frame_time() != time_) write_frame(observer);
  if (last_checkpoint_step != step_) result.last_checkpoint = write_checkpoint();
  log(std::string(describe(result.status)) + " at t = " + number_text(time_) + " after step " +
      std::to_string(step_) + " (" + std::to_string(steps_taken) + " steps in this run)");
  if (capped_iterations_ > 0)
    log("warning: " + std::to_string(capped_iterations_) +
        " group runs hit their iteration cap without converging");
  result.time = time_;
  result.step = step_;
  return result;
}

}  // namespace seiche::time
