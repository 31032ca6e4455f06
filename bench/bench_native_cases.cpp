/// \file
/// \brief Compiled against native, whole cases (docs/benchmarks.md, "Native cases"): one time
/// step of xml_cases/heat_2d.xml and of lake_ellipse (bench/native/lake_ellipse_components.xml:
/// xml_cases/lake_ellipse.xml on the per-component form of its model) as `seiche run` takes it (the
/// case reader, the compiler, the executor over Plan::groups, symplectic Euler), against the
/// hand-written C++ of the same equations (bench/native/heat_step.cpp, lake_step.cpp) on the
/// same store: the same particles in the same cell order, the same neighbour lists and ghosts.
///
/// Each case is loaded at a default and a large size, stepped a few times (so that the state is
/// not the trivial initial one) and sorted by cell; then one compiled and one native step from
/// that state must agree to 1e-12 of each field's scale, or every benchmark of the case fails
/// (SkipWithError) with the field that differs. A lake step moves the particles, so each timed
/// lake step starts from the saved state (restored with the timer paused) with stale lists, as
/// every step of a run does; the heat particles never move and the heat state simply advances.
///
///   bench_native_cases --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
///   bench_native_cases --tiny --benchmark_min_time=0 (the smoke test: small cases, one pass)
///   bench_native_cases --startup=xml_cases/lake_ellipse.xml --set=dx=2.47 [--startup-threads=2]
///                      [--startup-out=DIR]   (where start-up time goes: startup_profile.hpp)
///
/// --perturb-native changes the native result slightly before the check (to test the check).
/// The exit status is 1 when a case cannot be set up or its compiled and native steps disagree.
///
/// "Time" is wall time, "CPU" the process CPU time of all threads; after the runs, a table of
/// compiled / native ratios (medians when repeated) is printed.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "native/case_harness.hpp"
#include "native/heat_step.hpp"
#include "native/lake_step.hpp"
#include "native/startup_profile.hpp"

namespace seiche::bench {
namespace {

/// Largest difference allowed between compiled and native, relative to the field's scale.
constexpr double kAgreement = 1e-12;
/// --perturb-native: the native result is changed by 1e-9 of its scale at one particle before
/// the comparison, so that a test can see the check fail.
bool perturb_native = false;

struct CaseSize {
  std::string case_name;  ///< file stem under xml_cases/
  std::string label;      ///< "dx=0.02"
  CaseOverrides overrides;
  int warm_up_steps;
};

/// A loaded case with both steps, checked once.
struct Scene {
  std::unique_ptr<CaseHarness> harness;
  std::unique_ptr<NativeHeatStep> heat;
  std::unique_ptr<NativeLakeStep> lake;
  std::string error;
  Agreement agreement;
  std::size_t particles = 0, pairs = 0;
  int depth_iterations = 0;

  bool moves() const { return lake != nullptr; }
  void native_step(int threads) { heat ? heat->step(threads) : lake->step(threads); }
  void restore() {
    harness->restore(moves());
    if (lake) lake->positions_changed();
  }
};

std::vector<std::string> compared_fields(const std::string& case_name) {
  if (case_name == "heat_2d") return {"T"};
  return {"x",   "v", "home_x", "home_y", "z",   "b",   "A",  "R",   "R_old",
          "eta", "S", "Mxx",    "Mxy",    "Myx", "Myy", "ge", "gvx", "gvy"};
}

std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void build(Scene& s, const CaseSize& size) {
  // The lake on the per-component form of its model, which lake_step.cpp writes by hand.
  const std::string path = std::string(SEICHE_SOURCE_DIR) + (size.case_name == "heat_2d"
                                                                 ? "/xml_cases/heat_2d.xml"
                                                                 : "/bench/native/lake_ellipse_components.xml");
  s.harness = CaseHarness::load(path, size.overrides, s.error);
  if (!s.harness) return;
  try {
    if (size.case_name == "heat_2d")
      s.heat = std::make_unique<NativeHeatStep>(*s.harness);
    else
      s.lake = std::make_unique<NativeLakeStep>(*s.harness);
  } catch (const std::exception& problem) {
    s.error = std::string("the native step does not fit the case: ") + problem.what();
    return;
  }
  omp_set_num_threads(2);
  s.harness->warm_up(size.warm_up_steps);
  s.harness->save();
  const std::vector<std::string> fields = compared_fields(size.case_name);
  s.restore();
  s.harness->compiled_step(2);
  const FieldCapture compiled = capture(*s.harness, fields);
  s.particles = s.harness->store().real_count();
  s.pairs = s.harness->executor().pair_count();
  s.restore();
  s.native_step(2);
  FieldCapture native = capture(*s.harness, fields);
  if (perturb_native) {
    std::vector<double>& first = native.values.front();
    double scale = 0.0;
    for (double value : first) scale = std::max(scale, std::abs(value));
    first[first.size() / 2] += 1e-9 * scale;
  }
  if (s.lake) s.depth_iterations = s.lake->depth_iterations();
  s.restore();
  s.agreement = compare(compiled, native);
  std::fprintf(stderr,
               "%s %s: %zu particles, %.1f pairs each, max |compiled - native| / scale: %s\n",
               size.case_name.c_str(), size.label.c_str(), s.particles,
               static_cast<double>(s.pairs) / static_cast<double>(s.particles),
               s.agreement.describe().c_str());
  if (!(s.agreement.worst <= kAgreement))
    s.error = "compiled and native differ in " + s.agreement.worst_field + " by " +
              number_text(s.agreement.worst) + " of its scale, most at particle " +
              std::to_string(s.agreement.worst_particle) + ": " +
              number_text(s.agreement.worst_compiled) + " against " +
              number_text(s.agreement.worst_native);
}

std::map<std::string, std::unique_ptr<Scene>>& scenes() {
  static std::map<std::string, std::unique_ptr<Scene>> loaded;
  return loaded;
}

Scene& scene(const CaseSize& size) {
  std::unique_ptr<Scene>& slot = scenes()[size.case_name + "/" + size.label];
  if (!slot) {
    slot = std::make_unique<Scene>();
    build(*slot, size);
  }
  return *slot;
}

enum class Side { Compiled, Native, Lists };
const char* side_name(Side side) {
  switch (side) {
    case Side::Compiled:
      return "Compiled";
    case Side::Native:
      return "Native";
    case Side::Lists:
      return "Lists";
  }
  return "";
}

void measure(benchmark::State& state, const CaseSize* size, Side side) {
  Scene& s = scene(*size);
  if (!s.error.empty()) {
    state.SkipWithError(s.error.c_str());
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  omp_set_num_threads(threads);  // any OpenMP region without its own count (ghosts, sorting)
  s.restore();
  for (auto _ : state) {
    if (s.moves()) {
      state.PauseTiming();
      s.restore();
      state.ResumeTiming();
    }
    switch (side) {
      case Side::Compiled:
        s.harness->compiled_step(threads);
        break;
      case Side::Native:
        s.native_step(threads);
        break;
      case Side::Lists:
        s.lake->rebuild_lists(threads);
        break;
    }
    benchmark::ClobberMemory();
  }
  s.restore();
  using benchmark::Counter;
  const double particles = static_cast<double>(s.particles);
  state.counters["particles"] = particles;
  state.counters["pairs_per_particle"] = static_cast<double>(s.pairs) / particles;
  state.counters["per_particle"] =
      Counter(particles, Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["max_rel_diff"] = s.agreement.worst;
  if (s.lake) {
    state.counters["depth_iterations"] = s.depth_iterations;
    // The executor rebuilds ghosts and lists at the first depth iteration and after each change
    // of R (every iteration), so a step rebuilds them iterations + 1 times.
    state.counters["list_builds"] = s.depth_iterations + 1;
  }
}

/// The console output, then a table of compiled / native per case and thread count.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const bool median = run.run_type == Run::RT_Aggregate && run.aggregate_name == "median";
      const bool single = run.run_type == Run::RT_Iteration && run.repetitions <= 1;
      if (!median && !single) continue;
      const std::string& name = run.run_name.function_name;  // case/label/Side
      const std::size_t cut = name.rfind('/');
      Entry& entry = entries_[name.substr(0, cut) + " " + run.run_name.args];
      const std::string side = name.substr(cut + 1);
      Times& times = side == "Compiled" ? entry.compiled
                     : side == "Native" ? entry.native
                                        : entry.lists;
      times = {run.GetAdjustedRealTime(), run.GetAdjustedCPUTime(), true};
      const auto particles = run.counters.find("particles");
      if (particles != run.counters.end()) entry.particles = particles->second.value;
      const auto builds = run.counters.find("list_builds");
      if (builds != run.counters.end()) entry.list_builds = builds->second.value;
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\ncompiled / native (ms per step; medians when repeated)\n");
    std::printf(
        "(lake: 'lists' = ghosts + neighbour lists, built 'builds' times per step on both\n"
        "sides; 'x w/o lists' = the ratio of the wall times with those builds taken out)\n");
    std::printf("%-34s %9s %10s %10s %7s %10s %10s %7s %8s %6s %12s\n", "case threads", "particles",
                "wall comp", "wall nat", "wall x", "cpu comp", "cpu nat", "cpu x", "lists",
                "builds", "x w/o lists");
    for (const auto& [key, e] : entries_) {
      if (!e.compiled.set || !e.native.set) continue;
      std::printf("%-34s %9.0f %10.3f %10.3f %7.2f %10.3f %10.3f %7.2f", key.c_str(), e.particles,
                  e.compiled.wall, e.native.wall, e.compiled.wall / e.native.wall, e.compiled.cpu,
                  e.native.cpu, e.compiled.cpu / e.native.cpu);
      if (e.lists.set) {
        const double lists = e.list_builds * e.lists.wall;
        std::printf(" %8.3f %6.0f %12.2f", e.lists.wall, e.list_builds,
                    (e.compiled.wall - lists) / (e.native.wall - lists));
      }
      std::printf("\n");
    }
  }

 private:
  struct Times {
    double wall = 0, cpu = 0;
    bool set = false;
  };
  struct Entry {
    Times compiled, native, lists;
    double particles = 0, list_builds = 0;
  };
  std::map<std::string, Entry> entries_;
};

/// The sizes: each case at its default and near 1e5 (heat) / 4.5e4 (lake) particles, with
/// dx = sqrt(pi a c / N) for the ellipse of semi-axes 700 and 1250 m; --tiny: a few hundred.
std::vector<CaseSize> case_sizes(bool tiny) {
  if (tiny)
    return {{"heat_2d", "dx=0.06", {{{"dx", "0.06"}}}, 2},
            {"lake_ellipse", "dx=80", {{{"dx", "80"}}}, 5}};
  return {{"heat_2d", "default", {}, 5},
          {"heat_2d", "dx=0.0038", {{{"dx", "0.0038"}}}, 5},
          {"lake_ellipse", "default", {}, 20},
          {"lake_ellipse", "dx=7.82", {{{"dx", "7.82"}}}, 20}};
}

}  // namespace

/// The cases that could not be set up or whose two steps disagree, one line each.
std::string failed_cases() {
  std::string lines;
  for (const auto& [name, s] : scenes())
    if (!s->error.empty()) lines += name + ": " + s->error + "\n";
  return lines;
}

}  // namespace seiche::bench

int main(int argc, char** argv) {
  using seiche::bench::Side;
  bool tiny = false;
  std::string startup_case, startup_out = "out/bench/native_startup";
  int startup_threads = 2;
  seiche::CaseOverrides startup_sets;
  auto value_of = [](const char* argument, const char* flag) -> const char* {
    const std::size_t length = std::strlen(flag);
    return std::strncmp(argument, flag, length) == 0 ? argument + length : nullptr;
  };
  int kept = 1;
  for (int k = 1; k < argc; ++k) {
    if (const char* value = value_of(argv[k], "--startup="))
      startup_case = value;
    else if (const char* value = value_of(argv[k], "--startup-out="))
      startup_out = value;
    else if (const char* value = value_of(argv[k], "--startup-threads="))
      startup_threads = std::atoi(value);
    else if (const char* value = value_of(argv[k], "--set=")) {
      const auto assignment = seiche::split_override(value);
      if (!assignment) {
        std::fprintf(stderr, "--set needs NAME=VALUE, got '%s'\n", value);
        return 1;
      }
      startup_sets.sets.push_back(*assignment);
    } else if (std::strcmp(argv[k], "--tiny") == 0)
      tiny = true;
    else if (std::strcmp(argv[k], "--perturb-native") == 0)
      seiche::bench::perturb_native = true;
    else
      argv[kept++] = argv[k];
  }
  argc = kept;
  if (!startup_case.empty())
    return seiche::bench::profile_startup(startup_case, startup_sets, startup_out, startup_threads);
  static const std::vector<seiche::bench::CaseSize> sizes = seiche::bench::case_sizes(tiny);
  for (const seiche::bench::CaseSize& size : sizes)
    for (int threads : {1, 2})
      for (Side side : {Side::Compiled, Side::Native, Side::Lists}) {
        if (side == Side::Lists && size.case_name != "lake_ellipse") continue;  // heat never moves
        const std::string name = size.case_name + "/" + size.label + "/" + side_name(side);
        benchmark::RegisterBenchmark(name.c_str(), seiche::bench::measure, &size, side)
            ->Arg(threads)
            ->ArgName("threads")
            ->UseRealTime()
            ->MeasureProcessCPUTime()
            ->Unit(benchmark::kMillisecond);
      }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  seiche::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  // A disagreement already marks its benchmarks as errors; the exit status says it too.
  const std::string failures = seiche::bench::failed_cases();
  if (!failures.empty()) std::fprintf(stderr, "failed:\n%s", failures.c_str());
  return failures.empty() ? 0 : 1;
}
