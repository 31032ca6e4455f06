/// \file
/// \brief The executor: maps plan fields to store fields, keeps neighbour lists and ghosts up to
/// date for the pair stages, runs programs stage by stage and iterates groups.
#include "seiche/exec/executor.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace seiche {
namespace {

FieldId field_for(const plan::PlanField& field, int index, ParticleStore& store) {
  if (index == 0) return store.position();
  const FieldId existing = store.find_field(field.name);
  if (existing < 0) return store.add_field(field.name, field.type);
  if (store.field_type(existing) != field.type)
    throw std::logic_error("plan field '" + field.name +
                           "' exists in the particle store with another type");
  return existing;
}

/// The store fields of the plan's Role::WallImage fields, for the ghost code to fill.
GhostBoundary::ImageFields image_fields(const plan::Plan& plan, const std::vector<int>& store_field) {
  GhostBoundary::ImageFields fields;
  for (std::size_t k = 0; k < plan.fields.size(); ++k) {
    if (plan.fields[k].role != plan::PlanField::Role::WallImage) continue;
    const std::string& name = plan.fields[k].name;
    if (name == plan::kImageReflectedField) fields.reflected = store_field[k];
    else if (name == plan::kImageOffsetField) fields.offset = store_field[k];
    else if (name == plan::kImageSourceIdField) fields.source_id = store_field[k];
    else throw std::logic_error("unknown wall-image field '" + name + "'");
  }
  return fields;
}

exec::Work work_of(plan::Stage::Kind kind) {
  switch (kind) {
    case plan::Stage::Kind::Pair: return exec::Work::PairPass;
    case plan::Stage::Kind::Pointwise: return exec::Work::Pointwise;
    case plan::Stage::Kind::Reduction:
    case plan::Stage::Kind::Scalar: return exec::Work::Reduction;
  }
  return exec::Work::Pointwise;
}

}  // namespace

Executor::Executor(const plan::Plan& plan, ParticleStore& store, GhostBoundary* ghosts,
                   const double* domain_lower, const double* domain_upper, int threads)
    : plan_(plan),
      store_(store),
      ghosts_(ghosts),
      search_(store.dimension()),
      backend_(make_bytecode_backend()),
      scalars_(std::max<std::size_t>(plan.scalars.size(), 2), 0.0),
      threads_(threads > 0 ? threads : omp_get_max_threads()) {
  if (plan.dimension != store.dimension())
    throw std::logic_error("plan and particle store differ in dimension");
  for (std::size_t k = 0; k < plan.fields.size(); ++k)
    store_field_.push_back(field_for(plan.fields[k], static_cast<int>(k), store));
  if (ghosts_ != nullptr) {
    ghosts_->set_image_fields(image_fields(plan, store_field_));
    search_.set_pair_filter(ghosts_->pair_filter());  // visibility across polygon walls
  }
  for (const plan::Program* program : plan::plan_programs(plan))
    for (const plan::Stage& stage : program->stages) prepared_.emplace(&stage, nullptr);
  search_.set_domain(domain_lower, domain_upper);
  search_.set_threads(threads_);
  // Debugging and measuring knobs (executor.hpp).
  if (const char* skin = std::getenv("SEICHE_NEIGHBOUR_SKIN"); skin != nullptr && *skin != 0) {
    char* end = nullptr;
    const double fraction = std::strtod(skin, &end);
    if (end != skin && std::isfinite(fraction)) set_neighbour_skin(fraction);
  }
  if (const char* stats = std::getenv("SEICHE_NEIGHBOUR_STATS"); stats != nullptr)
    print_neighbour_stats_ = *stats != 0 && std::string(stats) != "0";
}

Executor::~Executor() {
  if (print_neighbour_stats_)
    std::fprintf(stderr, "neighbour lists: %llu full builds, %llu refinements (skin %g)\n",
                 static_cast<unsigned long long>(neighbour_builds_),
                 static_cast<unsigned long long>(neighbour_refinements_), skin_fraction_);
}

void Executor::set_neighbour_skin(double fraction) {
  skin_fraction_ = fraction > 0.0 ? fraction : 0.0;
  search_.set_skin_fraction(skin_fraction_);
}

bool Executor::refine_neighbours(FieldId radius) {
  if (!skin_in_use_) return false;
  const bool with_ghosts = ghosts_ != nullptr && !ghosts_->empty();
  // The ghosts' other fields: refresh_ghosts fills what each pair stage reads at j.
  if (with_ghosts && !ghosts_->follow(store_, radius, 0.0, GhostBoundary::Fill::PositionAndRadius))
    return false;
  return search_.refine(store_, radius, with_ghosts ? ghosts_->candidate_points() : ImagePoints{});
}

void Executor::build_neighbours(FieldId radius) {
  const bool with_ghosts = ghosts_ != nullptr && !ghosts_->empty();
  skin_in_use_ = skin_fraction_ > 0.0;
  if (!skin_in_use_) {
    if (with_ghosts) ghosts_->rebuild(store_, radius);
    search_.build(store_, radius);
    return;
  }
  const double skin = search_.skin_width(store_, radius);
  if (with_ghosts) ghosts_->rebuild(store_, radius, 0.0, skin);
  search_.build_candidates(store_, radius,
                           with_ghosts ? ghosts_->candidate_points() : ImagePoints{}, skin);
}

void Executor::ensure_neighbours(int radius_field) {
  if (radius_field < 0 || radius_field >= static_cast<int>(store_field_.size()))
    throw std::logic_error("pair stage without a valid support-radius field");
  const bool same_radius = neighbours_radius_field_ == radius_field;
  if (neighbours_ == NeighbourState::Current && same_radius) return;
  const FieldId radius = store_field_[radius_field];
  bool refined = false;
  if (neighbours_ == NeighbourState::Stale && same_radius) {
    const exec::ScopedTally tally(profile_[exec::Work::NeighbourRefinement], timing_);
    refined = refine_neighbours(radius);
  }
  if (refined) {
    ++neighbour_refinements_;
  } else {
    const exec::ScopedTally tally(profile_[exec::Work::NeighbourBuild], timing_);
    build_neighbours(radius);
    ++neighbour_builds_;
  }
  neighbours_ = NeighbourState::Current;
  neighbours_radius_field_ = radius_field;
}

void Executor::refresh_ghosts(const plan::Stage& stage) {
  if (ghosts_ == nullptr || ghosts_->empty() || store_.ghost_count() == 0) return;
  std::vector<FieldId> refresh;
  for (const auto& [field, component] : stage.fields_read_at_j) {
    (void)component;  // ghosts are refreshed whole fields (vectors reflect as a whole)
    const FieldId id = store_field_.at(field);
    if (std::find(refresh.begin(), refresh.end(), id) == refresh.end()) refresh.push_back(id);
  }
  if (refresh.empty()) return;
  const exec::ScopedTally tally(profile_[exec::Work::GhostUpdate], timing_);
  ghosts_->refresh(store_, refresh);
}

void Executor::run(const plan::Program& program) {
  for (const plan::Stage& stage : program.stages) {
    const NeighbourList* list = nullptr;
    if (stage.kind == plan::Stage::Kind::Pair) {
      ensure_neighbours(stage.radius_field);
      refresh_ghosts(stage);
      list = &search_.list();
      if constexpr (exec::kProfilingCompiled) {
        profile_.pairs += list->pair_count();
        profile_.rows += list->particle_count();
      }
    }
    StageContext context{store_, list, store_field_, scalars_, threads_, &plan_.data_functions,
                         &data_failures_};
    run_stage(stage, context);
    throw_data_failure();
    for (const plan::Store& written : stage.stores)
      if (written.field == 0 || written.field == neighbours_radius_field_) mark_stale();
  }
}

void Executor::run_stage(const plan::Stage& stage, StageContext& context) {
  const exec::ScopedTally tally(profile_[work_of(stage.kind)], timing_);
  const auto kept = prepared_.find(&stage);
  if (kept == prepared_.end()) {  // not a stage of the plan: nothing to keep it for
    backend_->run(stage, context);
    return;
  }
  if (!kept->second) {
    kept->second = backend_->prepare(stage, context);
    ++stage_preparations_;
  }
  backend_->run(stage, *kept->second, context);
}

void Executor::set_backend(std::unique_ptr<Backend> backend) {
  backend_ = std::move(backend);
  for (auto& [stage, prepared] : prepared_) prepared.reset();  // the new backend prepares anew
}

void Executor::throw_data_failure() {
  const std::optional<exec::DataFailureLog::Entry> failure = data_failures_.take();
  if (!failure) return;
  const plan::PlanDataFunction& data = plan_.data_functions.at(failure->function);
  std::ostringstream text;
  text.precision(10);
  text << data.function->describe() << " has no value";
  if (failure->particle != exec::DataFailureLog::kNoParticle) {
    text << " for particle id " << store_.ids()[failure->particle] << " at position (";
    for (int a = 0; a < store_.dimension(); ++a)
      text << (a ? ", " : "") << store_.component(store_.position(), a)[failure->particle];
    text << ")";
  }
  text << ": " << data.function->why_undefined(failure->point.data());
  throw exec::DataFunctionFailure(text.str(), data.where);
}

int Executor::run_group(const plan::GroupPlan& group, bool& converged) {
  const exec::ProfileClock::time_point start =
      timing_ ? exec::ProfileClock::now() : exec::ProfileClock::time_point{};
  const int iterations = iterate_group(group, converged);
  const double seconds =
      timing_ ? std::chrono::duration<double>(exec::ProfileClock::now() - start).count() : 0.0;
  count_group_run(group, iterations, converged, seconds);
  return iterations;
}

exec::GroupTally& Executor::group_tally(const plan::GroupPlan& group) {
  for (std::size_t k = 0; k < profiled_groups_.size(); ++k)
    if (profiled_groups_[k] == &group) return profile_.groups[k];
  profiled_groups_.push_back(&group);  // in the order the groups first run
  exec::GroupTally& tally = profile_.groups.emplace_back();
  tally.name = group.name;
  tally.max_iterations = group.until.empty() ? 1 : std::max(group.max_iterations, 1);
  return tally;
}

void Executor::count_group_run(const plan::GroupPlan& group, int iterations, bool converged,
                               double seconds) {
  if constexpr (!exec::kProfilingCompiled) return;
  exec::GroupTally& tally = group_tally(group);
  ++tally.runs;
  tally.iterations += static_cast<std::uint64_t>(iterations);
  if (!converged) ++tally.capped;
  tally.most_iterations = std::max(tally.most_iterations, iterations);
  tally.seconds += seconds;
}

int Executor::iterate_group(const plan::GroupPlan& group, bool& converged) {
  converged = true;
  if (group.until.empty()) {
    run(group.body);
    return 1;
  }
  const int cap = std::max(group.max_iterations, 1);
  for (int iteration = 1; iteration <= cap; ++iteration) {
    run(group.body);
    run(group.until);
    if (group.until.result_slot >= 0 && scalars_[group.until.result_slot] != 0.0) return iteration;
  }
  converged = false;
  return cap;
}

void Executor::set_threads(int threads) {
  threads_ = threads > 0 ? threads : omp_get_max_threads();
  search_.set_threads(threads_);
}

void Executor::reorder() {
  const exec::ScopedTally tally(profile_[exec::Work::Sorting], timing_);
  int radius_field = neighbours_radius_field_;
  if (radius_field < 0) radius_field = first_radius_field();
  search_.sort(store_, radius_field >= 0 ? store_field_[radius_field] : -1);
  neighbours_ = NeighbourState::Invalid;
}

int Executor::first_radius_field() const {
  const auto scan = [](const plan::Program& program) {
    for (const plan::Stage& stage : program.stages)
      if (stage.kind == plan::Stage::Kind::Pair && stage.radius_field >= 0)
        return stage.radius_field;
    return -1;
  };
  for (const plan::GroupPlan& group : plan_.groups)
    if (const int field = scan(group.body); field >= 0) return field;
  for (const plan::GroupPlan& group : plan_.initial)
    if (const int field = scan(group.body); field >= 0) return field;
  return -1;
}

}  // namespace seiche
