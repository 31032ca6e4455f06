/// \file
/// \brief Compiled against native: the bytecode backend against hand-written C++ for the same
/// work, on the same sorted particles and neighbour lists (1e6 particles in 2D, about 21
/// neighbours each, Wendland C2, R = 2.6 dx):
///   1. a pointwise expression: the semi-implicit friction update (docs/numerics.md, "Time
///      stepping"), v_new = (v + dt a) / (1 + dt g n^2 |v| / b^(4/3));
///   2. the seed's depth summation with the bed correction (Xia et al. 2013; docs/numerics.md,
///      "Depth"), b_i = sum_j V_j W_ij + sum_j (z_j - z_i) A_j W_ij, W at R_i;
///   3. its momentum pair sum, free-surface form (docs/numerics.md trap 1) plus a Monaghan-type
///      artificial viscosity (Monaghan 1992, eq. 4.1, with depth in place of density):
///      a_i = -sum_j A_j [g (eta_j - eta_i) + Pi_ij] grad_i W_ij,
///      Pi_ij = -alpha cbar_ij mu_ij / bbar_ij if v_ij . x_ij < 0 else 0,
///      mu_ij = h_i v_ij . x_ij / (r_ij^2 + 0.01 h_i^2), h_i = R_i / 2.
/// The compiled side runs hand-built plan stages shaped as expr/'s lowering emits them (two
/// sums into temporaries plus a pointwise add for 2.); the native side is the loop a
/// performance engineer writes: per-particle values hoisted out of the neighbour loop, the
/// kernel inlined with 1/R computed once per particle, sums in list order (the project's
/// determinism rule, so no reassociation), OpenMP static over particles.
/// Each benchmark checks once that both sides agree to 1e-12 before it is timed.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "seiche/exec/executor.hpp"
#include "seiche/expr/compiler.hpp"
#include "seiche/particles/neighbour_search.hpp"

namespace seiche {
namespace {

constexpr int kSide = 1000;  // kSide^2 = 1e6 particles, spacing 1
constexpr double kGravity = 9.81;
constexpr double kManning = 0.02;
constexpr double kTimeStep = 0.05;
constexpr double kViscosityAlpha = 0.5;

/// The case's fields, in the order of `kFieldNames` (x is the position).
enum Field {
  X,
  Volume,
  Radius,
  Bed,
  Area,
  Depth,
  Surface,
  Velocity,
  Celerity,
  DepthOut,
  Acceleration,
  VelocityOut,
  FieldCount
};
const char* const kFieldNames[FieldCount] = {"x",   "V", "R", "z",     "A", "b",
                                             "eta", "v", "c", "b_new", "a", "v_new"};

/// The three equations as a case writes them, one group each, compiled by expr::compile_model.
const char* const kEquations[3] = {
    "v_new = (v + dt*a) / (1 + dt*g*n^2*norm(v)/b^(4/3))",
    "b_new = sum(V_j*W(R_i)) + sum((z_j - z_i)*A_j*W(R_i))",
    "a = -sum(A_j*(g*(eta_j - eta_i) + (dot(v_i - v_j, r_ij) < 0 ? "
    "-alpha*0.5*(c_i + c_j)*(0.5*R_i*dot(v_i - v_j, r_ij)/(dot(r_ij, r_ij) + "
    "0.01*(0.5*R_i)^2))/(0.5*(b_i + b_j))"
    " : 0))*gradW(R_i))",
};

}  // namespace

/// Equation k alone, so that each compiled program is that equation's work (the compiler fuses
/// equations of one case into shared stages).
Model bench_model(int only) {
  Model model;
  model.name = "compiled_vs_native";
  model.file = "bench.xml";
  model.dimension = 2;
  for (int f = 1; f < FieldCount; ++f) {
    const bool vector = f == Velocity || f == Acceleration || f == VelocityOut;
    model.fields.push_back({kFieldNames[f], vector ? FieldType::Vector : FieldType::Scalar, {}});
  }
  ParticleSet set;
  set.name = "water";
  model.particle_sets.push_back(set);
  const std::pair<const char*, double> parameters[] = {
      {"g", kGravity}, {"n", kManning}, {"alpha", kViscosityAlpha}};
  for (const auto& [name, value] : parameters)
    model.parameters.push_back(constant_parameter(name, value, std::to_string(value)));
  for (int k = only; k <= only; ++k) {
    EquationGroup group;
    group.name = "equation" + std::to_string(k);
    Equation equation;
    equation.field = std::string(kEquations[k]).substr(0, std::string(kEquations[k]).find(' '));
    const std::string text = kEquations[k];
    equation.expression = {text.substr(text.find(" = ") + 3), {"bench.xml", k + 1, 1}};
    group.equations.push_back(equation);
    model.groups.push_back(group);
  }
  model.output.fields = {
      std::string(kEquations[only]).substr(0, std::string(kEquations[only]).find(' '))};
  model.domain_upper = {kSide + 1.0, kSide + 1.0, 0};
  model.domain_lower = {-1, -1, 0};
  return model;
}

namespace {

struct Scene {
  ParticleStore store{2};
  plan::Plan plans[3];
  std::unique_ptr<Executor> executors[3];
  std::size_t particles = 0, pairs = 0;
  std::string error;

  double* field(int f, int c = 0) { return store.component(store.find_field(kFieldNames[f]), c); }
  const NeighbourList& list() const { return executors[1]->neighbours(); }
  /// Everything the compiled plan of equation k runs per step.
  void run_compiled(int k, int threads) {
    executors[k]->set_threads(threads);
    for (const plan::GroupPlan& group : plans[k].groups) executors[k]->run(group.body);
    executors[k]->run(plans[k].output_only);
  }
};

Scene& scene() {
  static Scene* built = [] {
    auto* s = new Scene;
    ParticleStore& store = s->store;
    store.add_set("water");
    std::mt19937 generator(11);
    std::uniform_real_distribution<double> jitter(-0.15, 0.15);
    std::vector<double> positions;
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x)
        positions.insert(positions.end(), {x + jitter(generator), y + jitter(generator)});
    store.append_particles(0, positions.size() / 2, positions.data());
    for (int k = 0; k < 3; ++k) {
      DiagnosticSink diagnostics;
      const Model model = bench_model(k);
      auto compiled = expr::compile_model(model, diagnostics);
      if (!compiled) {
        s->error = "compile_model failed: " + diagnostics.format_all();
        return s;
      }
      s->plans[k] = std::move(*compiled);
      s->executors[k] = std::make_unique<Executor>(
          s->plans[k], store, nullptr, model.domain_lower.data(), model.domain_upper.data(), 2);
      s->executors[k]->set_scalar(plan::kTimeStepSlot, kTimeStep);
    }
    for (std::size_t i = 0; i < store.size(); ++i)
      s->field(Radius)[i] = 2.6 * (1.0 + 0.02 * std::sin(0.37 * i));
    s->executors[1]->reorder();  // sorted by cell, as a run keeps them
    for (std::size_t i = 0; i < store.size(); ++i) {
      const double x = s->field(X, 0)[i], y = s->field(X, 1)[i];
      s->field(Volume)[i] = 2.0 * (1.0 + 0.1 * std::sin(0.01 * x));
      s->field(Bed)[i] = -2.0 + 1e-3 * x + 5e-4 * std::cos(0.02 * y);
      s->field(Depth)[i] = -s->field(Bed)[i] + 0.01 * std::sin(0.05 * (x + y));
      s->field(Area)[i] = s->field(Volume)[i] / s->field(Depth)[i];
      s->field(Surface)[i] = s->field(Depth)[i] + s->field(Bed)[i];
      s->field(Velocity, 0)[i] = 0.2 * std::sin(0.03 * y);
      s->field(Velocity, 1)[i] = 0.1 * std::cos(0.02 * x);
      s->field(Celerity)[i] = std::sqrt(kGravity * s->field(Depth)[i]);
      s->field(Acceleration, 0)[i] = 1e-3 * std::cos(0.1 * x);
      s->field(Acceleration, 1)[i] = -1e-3 * std::sin(0.1 * y);
    }
    s->run_compiled(1, 2);  // builds the neighbour lists the native loops use too
    s->particles = store.real_count();
    s->pairs = s->list().pair_count();
    return s;
  }();
  return *built;
}

// ---- native: hand-written loops ---------------------------------------------------------------

void friction_native(Scene& s, int threads) {
  const double *vx = s.field(Velocity, 0), *vy = s.field(Velocity, 1), *b = s.field(Depth);
  const double *ax = s.field(Acceleration, 0), *ay = s.field(Acceleration, 1);
  double *out_x = s.field(VelocityOut, 0), *out_y = s.field(VelocityOut, 1);
  const double dt = kTimeStep, coefficient = dt * kGravity * kManning * kManning;
  const long n = static_cast<long>(s.particles);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const double speed = std::sqrt(vx[i] * vx[i] + vy[i] * vy[i]);
    const double denominator = 1.0 + coefficient * speed / std::pow(b[i], 4.0 / 3.0);
    out_x[i] = (vx[i] + dt * ax[i]) / denominator;
    out_y[i] = (vy[i] + dt * ay[i]) / denominator;
  }
}

/// Wendland C2 in 2D (docs/numerics.md "Kernel"): W = 7/(pi R^2) t^4 (2q + 1), q = 2r/R,
/// t = (1 - q/2)_+; F = (1/r) dW/dr = -5 * 4 * 7/(pi R^4) t^3.
constexpr double kWendland2D = 7.0 / std::numbers::pi;

void depth_native(Scene& s, int threads) {
  const NeighbourList& list = s.list();
  const std::uint64_t* offsets = list.offsets.data();
  const std::uint32_t* neighbours = list.neighbours.data();
  const double *x = s.field(X, 0), *y = s.field(X, 1), *radius = s.field(Radius);
  const double *volume = s.field(Volume), *bed = s.field(Bed), *area = s.field(Area);
  double* out = s.field(DepthOut);
  const long n = static_cast<long>(s.particles);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], zi = bed[i];
    const double inverse_radius = 1.0 / radius[i];
    const double scale = kWendland2D * inverse_radius * inverse_radius;
    double sum_volume = 0.0, sum_bed = 0.0;
    for (std::uint64_t p = offsets[i]; p < offsets[i + 1]; ++p) {
      const std::uint32_t j = neighbours[p];
      const double dx = xi - x[j], dy = yi - y[j];
      const double q = 2.0 * std::sqrt(dx * dx + dy * dy) * inverse_radius;
      const double t = std::max(1.0 - 0.5 * q, 0.0);
      const double w = scale * (t * t * t * t * (2.0 * q + 1.0));
      sum_volume += volume[j] * w;
      sum_bed += (bed[j] - zi) * area[j] * w;
    }
    out[i] = sum_volume + sum_bed;
  }
}

void momentum_native(Scene& s, int threads) {
  const NeighbourList& list = s.list();
  const std::uint64_t* offsets = list.offsets.data();
  const std::uint32_t* neighbours = list.neighbours.data();
  const double *x = s.field(X, 0), *y = s.field(X, 1), *radius = s.field(Radius);
  const double *area = s.field(Area), *eta = s.field(Surface), *b = s.field(Depth),
               *c = s.field(Celerity);
  const double *vx = s.field(Velocity, 0), *vy = s.field(Velocity, 1);
  double *out_x = s.field(Acceleration, 0), *out_y = s.field(Acceleration, 1);
  const long n = static_cast<long>(s.particles);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], etai = eta[i], bi = b[i], ci = c[i], vxi = vx[i],
                 vyi = vy[i];
    const double inverse_radius = 1.0 / radius[i];
    const double inverse_squared = inverse_radius * inverse_radius;
    const double gradient_scale = -20.0 * kWendland2D * inverse_squared * inverse_squared;
    const double h = 0.5 * radius[i], softening = 0.01 * h * h;
    double sum_x = 0.0, sum_y = 0.0;
    for (std::uint64_t p = offsets[i]; p < offsets[i + 1]; ++p) {
      const std::uint32_t j = neighbours[p];
      const double dx = xi - x[j], dy = yi - y[j];
      const double squared = dx * dx + dy * dy;
      const double q = 2.0 * std::sqrt(squared) * inverse_radius;
      const double t = std::max(1.0 - 0.5 * q, 0.0);
      const double factor = gradient_scale * (t * t * t);
      const double approach = (vxi - vx[j]) * dx + (vyi - vy[j]) * dy;
      const double mu = h * approach / (squared + softening);
      const double viscous = -kViscosityAlpha * (0.5 * (ci + c[j])) * mu / (0.5 * (bi + b[j]));
      const double pi = approach < 0.0 ? viscous : 0.0;
      const double weight = -(area[j] * (kGravity * (eta[j] - etai) + pi) * factor);
      sum_x += weight * dx;
      sum_y += weight * dy;
    }
    out_x[i] = sum_x;
    out_y[i] = sum_y;
  }
}

// ---- the benchmarks ---------------------------------------------------------------------------

using Runner = void (*)(Scene&, int);

void compiled_friction(Scene& s, int threads) {
  s.run_compiled(0, threads);
}
void compiled_depth(Scene& s, int threads) {
  s.run_compiled(1, threads);
}
void compiled_momentum(Scene& s, int threads) {
  s.run_compiled(2, threads);
}

/// Runs both sides once and compares the fields they write; an error message when they differ.
std::string disagreement(Runner compiled, Runner native, std::vector<std::pair<int, int>> outputs) {
  Scene& s = scene();
  std::vector<std::vector<double>> results[2];
  for (int side = 0; side < 2; ++side) {
    (side == 0 ? compiled : native)(s, 2);
    for (const auto& [f, c] : outputs)
      results[side].emplace_back(s.field(f, c), s.field(f, c) + s.particles);
  }
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    // Sums that cancel (a gradient of a nearly flat field) are compared against the field's scale.
    double scale = 0;
    for (double value : results[1][k]) scale = std::max(scale, std::abs(value));
    for (std::size_t i = 0; i < s.particles; ++i) {
      const double a = results[0][k][i], b = results[1][k][i];
      if (!(std::abs(a - b) <= 1e-12 * scale))
        return "compiled and native differ at particle " + std::to_string(i) + ": " +
               std::to_string(a) + " vs " + std::to_string(b);
    }
  }
  return {};
}

void measure(benchmark::State& state, Runner runner, bool pair_stage) {
  Scene& s = scene();
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    runner(s, threads);
    benchmark::ClobberMemory();
  }
  const double particles = static_cast<double>(s.particles), pairs = static_cast<double>(s.pairs);
  using benchmark::Counter;
  // Inverted rates: seconds per particle and per pair (printed with SI prefixes, e.g. 15.7n).
  state.counters["per_particle"] =
      Counter(particles, Counter::kIsIterationInvariantRate | Counter::kInvert);
  if (pair_stage) {
    state.counters["per_pair"] =
        Counter(pairs, Counter::kIsIterationInvariantRate | Counter::kInvert);
    state.counters["PIPS"] = Counter(pairs, Counter::kIsIterationInvariantRate);
    state.counters["pairs_per_particle"] = pairs / particles;
  }
}

void check_or_skip(benchmark::State& state, Runner compiled, Runner native,
                   std::vector<std::pair<int, int>> outputs) {
  if (!scene().error.empty()) {
    state.SkipWithError(scene().error.c_str());
    return;
  }
  static std::string cache[3];
  static bool checked[3] = {false, false, false};
  const int key = compiled == compiled_friction ? 0 : (compiled == compiled_depth ? 1 : 2);
  if (!checked[key]) cache[key] = disagreement(compiled, native, outputs), checked[key] = true;
  if (!cache[key].empty()) state.SkipWithError(cache[key].c_str());
}

const std::vector<std::pair<int, int>> kFrictionOutputs = {{VelocityOut, 0}, {VelocityOut, 1}};
const std::vector<std::pair<int, int>> kDepthOutputs = {{DepthOut, 0}};
const std::vector<std::pair<int, int>> kMomentumOutputs = {{Acceleration, 0}, {Acceleration, 1}};

void BM_Pointwise_Compiled(benchmark::State& state) {
  check_or_skip(state, compiled_friction, friction_native, kFrictionOutputs);
  measure(state, compiled_friction, false);
}
void BM_Pointwise_Native(benchmark::State& state) {
  measure(state, friction_native, false);
}
void BM_DepthSum_Compiled(benchmark::State& state) {
  check_or_skip(state, compiled_depth, depth_native, kDepthOutputs);
  measure(state, compiled_depth, true);
}
void BM_DepthSum_Native(benchmark::State& state) {
  measure(state, depth_native, true);
}
void BM_MomentumSum_Compiled(benchmark::State& state) {
  check_or_skip(state, compiled_momentum, momentum_native, kMomentumOutputs);
  measure(state, compiled_momentum, true);
}
void BM_MomentumSum_Native(benchmark::State& state) {
  measure(state, momentum_native, true);
}

#define SEICHE_THREADS \
  ->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMillisecond)
BENCHMARK(BM_Pointwise_Compiled) SEICHE_THREADS;
BENCHMARK(BM_Pointwise_Native) SEICHE_THREADS;
BENCHMARK(BM_DepthSum_Compiled) SEICHE_THREADS;
BENCHMARK(BM_DepthSum_Native) SEICHE_THREADS;
BENCHMARK(BM_MomentumSum_Compiled) SEICHE_THREADS;
BENCHMARK(BM_MomentumSum_Native) SEICHE_THREADS;

}  // namespace
}  // namespace seiche

int main(int argc, char** argv) {
  // --describe prints the compiled plan the "Compiled" benchmarks run.
  for (int k = 1; k < argc; ++k)
    if (std::string(argv[k]) == "--describe") {
      seiche::DiagnosticSink diagnostics;
      for (int equation = 0; equation < 3; ++equation) {
        const auto plan = seiche::expr::compile_model(seiche::bench_model(equation), diagnostics);
        std::printf("%s\n", plan ? plan->describe().c_str() : diagnostics.format_all().c_str());
      }
      return 0;
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
