#include "case_harness.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "seiche/expr/compiler.hpp"
#include "seiche/time/particle_setup.hpp"

namespace seiche::bench {

namespace {

/// Records the wall time since the last mark as a phase.
class PhaseClock {
 public:
  explicit PhaseClock(StartupTimes* times) : times_(times), last_(omp_get_wtime()) {}
  void mark(const std::string& phase) {
    const double now = omp_get_wtime();
    if (times_) times_->phases.emplace_back(phase, now - last_);
    last_ = now;
  }

 private:
  StartupTimes* times_;
  double last_;
};

}  // namespace

std::unique_ptr<CaseHarness> CaseHarness::load(const std::string& path,
                                               const CaseOverrides& overrides, std::string& error,
                                               StartupTimes* times) {
  PhaseClock clock(times);
  DiagnosticSink diagnostics;
  std::optional<Model> model = read_case(path, overrides, diagnostics);
  clock.mark("read case");
  std::optional<plan::Plan> plan;
  if (model) plan = expr::compile_model(*model, diagnostics);
  clock.mark("compile");
  if (!model || !plan) {
    error = diagnostics.format_all();
    return nullptr;
  }
  std::unique_ptr<CaseHarness> harness(new CaseHarness);
  harness->model_ = std::move(*model);
  harness->plan_ = std::move(*plan);
  const Model& m = harness->model_;
  const int threads = std::max(1, omp_get_max_threads());
  // The same construction as time::Simulation::set_up.
  harness->store_ = time::build_particle_store(m, harness->plan_, true, threads, diagnostics);
  clock.mark("fill particles");
  if (!harness->store_) {
    error = diagnostics.format_all();
    return nullptr;
  }
  harness->walls_ = std::make_unique<GhostBoundary>(m.boundaries, m.dimension,
                                                    m.domain_lower.data(), m.domain_upper.data());
  harness->executor_ =
      std::make_unique<Executor>(harness->plan_, *harness->store_, harness->walls(),
                                 m.domain_lower.data(), m.domain_upper.data(), threads);
  FieldId velocity = harness->plan_.find_field("v") >= 0 ? harness->field("v") : FieldId{-1};
  if (velocity >= 0 && harness->store_->field_type(velocity) != FieldType::Vector) velocity = -1;
  harness->context_ = std::make_unique<time::StepContext>(
      harness->plan_, *harness->store_, *harness->executor_, harness->walls_.get(), velocity);
  harness->integrator_ = time::make_integrator(m.integrator.scheme);
  if (!harness->integrator_ || m.integrator.scheme != "symplectic_euler") {
    error = path + ": the benchmark follows symplectic Euler; the case asks for '" +
            m.integrator.scheme + "'";
    return nullptr;
  }
  clock.mark("executor");
  harness->context_->set_time(0.0, 0.0);
  for (const plan::GroupPlan& group : harness->plan_.initial) {
    bool converged = true;
    const int iterations = harness->executor_->run_group(group, converged);
    clock.mark("initial group '" + group.name + "' (" + std::to_string(iterations) +
               (iterations == 1 ? " iteration)" : " iterations)"));
  }
  return harness;
}

double CaseHarness::parameter(const std::string& name) const {
  for (const Parameter& p : model_.parameters)
    if (p.name == name) return p.value;
  throw std::out_of_range("the case has no parameter '" + name + "'");
}

FieldId CaseHarness::field(const std::string& name) const {
  const int k = plan_.find_field(name);
  if (k < 0) throw std::out_of_range("the plan has no field '" + name + "'");
  return executor_->store_field(k);
}

const plan::GroupPlan& CaseHarness::group(const std::string& name) const {
  for (const plan::GroupPlan& g : plan_.groups)
    if (g.name == name) return g;
  throw std::out_of_range("the plan has no group '" + name + "'");
}

void CaseHarness::compute_time_step() {
  context_->set_time(time_, dt_);
  executor_->run(plan_.time_step);
  dt_ = executor_->scalar(plan_.time_step.result_slot);
  const double cap = model_.integrator.max_time_step;
  if (cap > 0.0 && dt_ > cap) dt_ = cap;
}

void CaseHarness::warm_up(int steps) {
  for (int k = 0; k < steps; ++k) {
    if (k % 20 == 0) executor_->reorder();
    compute_time_step();
    integrator_->step(*context_, time_, dt_);
    time_ += dt_;
  }
  executor_->reorder();
  compute_time_step();
  context_->set_time(time_, dt_);
}

void CaseHarness::compiled_step(int threads) {
  executor_->set_threads(threads);
  integrator_->step(*context_, time_, dt_);
}

void CaseHarness::save() {
  saved_.clear();
  const std::size_t n = store_->real_count();
  for (FieldId f = 0; f < store_->field_count(); ++f)
    for (int c = 0; c < store_->component_count(f); ++c)
      saved_.emplace_back(store_->component(f, c), store_->component(f, c) + n);
}

void CaseHarness::restore(bool positions_moved) {
  std::size_t k = 0;
  for (FieldId f = 0; f < store_->field_count(); ++f)
    for (int c = 0; c < store_->component_count(f); ++c, ++k)
      std::copy(saved_[k].begin(), saved_[k].end(), store_->component(f, c));
  if (positions_moved) executor_->positions_changed();
}

FieldCapture capture(CaseHarness& harness, const std::vector<std::string>& fields) {
  static const char* const axes[3] = {"x", "y", "z"};
  ParticleStore& store = harness.store();
  FieldCapture result;
  for (const std::string& name : fields) {
    const FieldId f = harness.field(name);
    const int components = store.component_count(f);
    for (int c = 0; c < components; ++c) {
      result.names.push_back(components == 1 ? name : name + "." + axes[c]);
      result.values.emplace_back(store.component(f, c), store.component(f, c) + store.real_count());
    }
  }
  return result;
}

Agreement compare(const FieldCapture& compiled, const FieldCapture& native) {
  Agreement agreement;
  for (std::size_t k = 0; k < compiled.values.size(); ++k) {
    const std::vector<double>&a = compiled.values[k], &b = native.values[k];
    double scale = 0.0, difference = 0.0;
    std::size_t where = 0;
    for (std::size_t i = 0; i < b.size(); ++i) scale = std::max(scale, std::abs(b[i]));
    for (std::size_t i = 0; i < b.size(); ++i) {
      const double d = std::isnan(a[i] - b[i]) ? INFINITY : std::abs(a[i] - b[i]);
      if (d > difference) difference = d, where = i;
    }
    const double relative = scale > 0.0 ? difference / scale : difference;
    agreement.per_field.emplace_back(compiled.names[k], relative);
    if (!(relative <= agreement.worst)) {
      agreement.worst = relative;
      agreement.worst_field = compiled.names[k];
      agreement.worst_particle = where;
      agreement.worst_compiled = a[where];
      agreement.worst_native = b[where];
    }
  }
  return agreement;
}

std::string Agreement::describe() const {
  std::ostringstream text;
  text.precision(3);
  for (const auto& [name, relative] : per_field) text << name << " " << relative << "  ";
  return text.str();
}

}  // namespace seiche::bench
