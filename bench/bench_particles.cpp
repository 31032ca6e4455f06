// Benchmarks of the particles module (issue 3): the cell sort, the reorder of all fields, the
// neighbour-list build and a density sum over the list, on a jittered 2D square lattice of unit
// spacing whose support radius gives about 21, 34 or 50 neighbours (self included); 1e4 to 1e6
// particles; one and two threads. Results and the exact commands: docs/benchmarks.md.
// BM_BasinPairBuild: the ghosts' rebuild and the list inside a disc of about 50k particles with
// no wall, its ellipse wall, or a 500-vertex polygon wall (docs/particles.md, "Polygon walls").
//
// Two ways to run it:
// - as a Google Benchmark binary (every flag of the library), one benchmark after the other;
// - with --interleaved[=ROUNDS] (default 9 rounds): every workload is prepared once, then the
//   rounds time each workload in turn, round-robin, in one process, and the medians per workload
//   are printed with the ratios that matter: cost per particle (or pair) of the largest over the
//   smallest size (linearity), and 1-thread over 2-thread wall time. A load change during the run
//   then hits every size and thread count alike instead of whichever benchmark ran at the time.
//
// Both ways time the same workloads, in steady state as a run sees them: every buffer is grown
// and touched before the clock starts (the solver reuses its arrays every step), and no workload
// changes the lattice another one reads.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <sys/resource.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "seiche/particles/boundary.hpp"
#include "seiche/particles/cell_grid.hpp"
#include "seiche/particles/kernel.hpp"
#include "seiche/particles/neighbour_search.hpp"
#include "seiche/particles/particle_store.hpp"

namespace {

using seiche::FieldId;
using seiche::FieldType;
using seiche::NeighbourSearch;
using seiche::ParticleStore;

/// A store of `count` particles on a jittered square lattice (spacing 1, jitter +-0.2), with a
/// radius field for `neighbours` neighbours (pi R^2 = neighbours), a volume field and eight more
/// scalar arrays standing in for a shallow-water case's fields; sorted by cell.
struct Lattice {
  ParticleStore store{2};
  FieldId radius = -1, volume = -1;
  double support = 0.0, side = 0.0;
  Lattice(std::size_t count, int neighbours) {
    const auto lattice_side =
        static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
    side = static_cast<double>(lattice_side);
    std::mt19937 random(42);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    std::vector<double> positions;
    positions.reserve(2 * count);
    for (std::size_t k = 0; k < count; ++k) {
      positions.push_back(static_cast<double>(k % lattice_side) + jitter(random));
      positions.push_back(static_cast<double>(k / lattice_side) + jitter(random));
    }
    store.add_set("fluid");
    store.append_particles(0, count, positions.data());
    support = std::sqrt(neighbours / M_PI);
    radius = store.add_field("R", FieldType::Scalar);
    volume = store.add_field("V", FieldType::Scalar);
    store.add_field("v", FieldType::Vector);
    for (const char* name : {"b", "z", "A", "eta", "c", "b_new"})
      store.add_field(name, FieldType::Scalar);
    std::fill_n(store.component(radius, 0), count, support);
    std::fill_n(store.component(volume, 0), count, 1.0);
    const double lower[2] = {-1, -1}, upper[2] = {side, side};
    NeighbourSearch search(2);
    search.set_domain(lower, upper);
    search.sort(store, radius);
  }
};

/// One lattice per (count, neighbours), built once for every workload that reads it. No workload
/// writes to it (the reorder permutes its own copy).
const Lattice& lattice(std::size_t count, int neighbours) {
  static std::map<std::pair<std::size_t, int>, std::unique_ptr<Lattice>> cache;
  auto& entry = cache[{count, neighbours}];
  if (!entry) entry = std::make_unique<Lattice>(count, neighbours);
  return *entry;
}

/// rho_i = sum_j V_j W(r_ij, R_i), as the executor evaluates a gather pair sum
/// (src/exec/pair_stage.cpp): per row, the distances into a block, one batched kernel call at the
/// row's radius R_i, then the weighted sum in list order.
void density_sum(const ParticleStore& store, const seiche::NeighbourList& list, FieldId radius,
                 FieldId volume, double* out, int threads) {
  const double* x = store.component(0, 0);
  const double* y = store.component(0, 1);
  const double* R = store.component(radius, 0);
  const double* V = store.component(volume, 0);
  const std::uint64_t* offsets = list.offsets.data();
  const std::uint32_t* neighbours = list.neighbours.data();
  const auto rows = static_cast<std::ptrdiff_t>(list.particle_count());
#pragma omp parallel num_threads(threads)
  {
    constexpr int block = 128;
    double r[block], w[block];
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < rows; ++i) {
      double sum = 0.0;
      for (std::uint64_t first = offsets[i]; first < offsets[i + 1]; first += block) {
        const int n = static_cast<int>(std::min<std::uint64_t>(block, offsets[i + 1] - first));
        const std::uint32_t* j = neighbours + first;
        for (int k = 0; k < n; ++k) {
          const double dx = x[i] - x[j[k]], dy = y[i] - y[j[k]];
          r[k] = std::sqrt(dx * dx + dy * dy);
        }
        seiche::kernel_values_at_radius(seiche::KernelId::WendlandC2, 2, r, R[i], w, n);
        for (int k = 0; k < n; ++k) sum += V[j[k]] * w[k];
      }
      out[i] = sum;
    }
  }
}

// --- the workloads ---------------------------------------------------------------------------

/// One timed operation with its prepared state. `run` is what the clock times; `units` is what
/// the time is divided by (particles, or pairs for the density sum).
struct Workload {
  std::string name;  ///< CellSort, Reorder, NeighbourBuild, DensitySum
  std::size_t particles = 0;
  int neighbours = 0, threads = 1;
  double units = 0.0;
  const char* unit = "particle";
  double mean_neighbours = 0.0;  ///< pairs per particle of the list (0: no list)
  std::function<void()> run;
};

Workload workload(const char* name, std::size_t particles, int neighbours, int threads,
                  double units, const char* unit = "particle") {
  Workload w;
  w.name = name;
  w.particles = particles;
  w.neighbours = neighbours;
  w.threads = threads;
  w.units = units;
  w.unit = unit;
  return w;
}

Workload cell_sort(std::size_t count, int neighbours) {
  const Lattice& l = lattice(count, neighbours);
  auto grid = std::make_shared<seiche::CellGrid>();
  const double* x = l.store.component(0, 0);
  const double* y = l.store.component(0, 1);
  Workload w = workload("CellSort", count, neighbours, 1, static_cast<double>(count));
  w.run = [grid, x, y, side = l.side, support = l.support, count] {
    const double lower[2] = {-1, -1}, upper[2] = {side, side};
    const double* coordinates[3] = {x, y, nullptr};
    grid->layout(2, lower, upper, support, 4 * count + 64);
    grid->sort(coordinates, 0, count);
    benchmark::DoNotOptimize(grid->sorted().data());
  };
  return w;
}

Workload reorder(std::size_t count, int neighbours, int threads) {
  // Its own copy of the lattice: permuting the shared one would change what the others read.
  auto store = std::make_shared<ParticleStore>(lattice(count, neighbours).store);
  // A locality sort moves particles a little: swap neighbours in the order, as after a few steps.
  auto order = std::make_shared<std::vector<std::uint32_t>>(count);
  std::iota(order->begin(), order->end(), 0u);
  for (std::size_t k = 0; k + 1 < count; k += 7) std::swap((*order)[k], (*order)[k + 1]);
  Workload w = workload("Reorder", count, neighbours, threads, static_cast<double>(count));
  w.run = [store, order, threads] {
    const int previous = omp_get_max_threads();
    omp_set_num_threads(threads);
    store->permute(*order);
    omp_set_num_threads(previous);
  };
  return w;
}

Workload neighbour_build(std::size_t count, int neighbours, int threads) {
  const Lattice& l = lattice(count, neighbours);
  auto search = std::make_shared<NeighbourSearch>(2);
  search->set_threads(threads);
  search->build(l.store, l.radius);
  Workload w = workload("NeighbourBuild", count, neighbours, threads, static_cast<double>(count));
  w.mean_neighbours = static_cast<double>(search->list().pair_count()) / count;
  w.run = [search, &l] {
    search->build(l.store, l.radius);
    benchmark::DoNotOptimize(search->list().neighbours.data());
  };
  return w;
}

Workload density(std::size_t count, int neighbours, int threads) {
  const Lattice& l = lattice(count, neighbours);
  auto search = std::make_shared<NeighbourSearch>(2);
  search->build(l.store, l.radius);
  auto out = std::make_shared<std::vector<double>>(count, 0.0);
  const double pairs = static_cast<double>(search->list().pair_count());
  Workload w = workload("DensitySum", count, neighbours, threads, pairs, "pair");
  w.mean_neighbours = pairs / count;
  w.run = [search, out, &l, threads] {
    density_sum(l.store, search->list(), l.radius, l.volume, out->data(), threads);
    benchmark::DoNotOptimize(out->data());
  };
  return w;
}

/// The sizes of issue 3: 1e6 particles at ~21, 34 and 50 neighbours, and 1e4, 1e5 at ~21.
struct Size {
  std::size_t particles;
  int neighbours;
};
constexpr Size kSizes[] = {{10000, 21}, {100000, 21}, {1000000, 21}, {1000000, 34}, {1000000, 50}};

using Factory = Workload (*)(std::size_t, int, int);
Workload cell_sort_any(std::size_t count, int neighbours, int) {
  return cell_sort(count, neighbours);
}

struct Kind {
  const char* name;
  Factory make;
  bool threaded;  ///< also at 2 threads
};
constexpr Kind kKinds[] = {{"CellSort", &cell_sort_any, false},
                           {"Reorder", &reorder, true},
                           {"NeighbourBuild", &neighbour_build, true},
                           {"DensitySum", &density, true}};

// --- Google Benchmark ------------------------------------------------------------------------

void register_google_benchmarks() {
  for (const Kind& kind : kKinds)
    for (int threads : {1, 2}) {
      if (threads == 2 && !kind.threaded) continue;
      for (const Size& size : kSizes) {
        const std::string name = std::string("BM_") + kind.name +
                                 "/particles:" + std::to_string(size.particles) +
                                 "/neighbours:" + std::to_string(size.neighbours) +
                                 "/threads:" + std::to_string(threads);
        const Factory make = kind.make;
        benchmark::RegisterBenchmark(
            name.c_str(),
            [make, size, threads](benchmark::State& state) {
              // Prepared (and warmed: one untimed run) when the benchmark starts, not at
              // registration.
              Workload w = make(size.particles, size.neighbours, threads);
              w.run();
              for (auto _ : state) w.run();
              state.counters[std::string("per_") + w.unit] =
                  benchmark::Counter(w.units, benchmark::Counter::kIsIterationInvariantRate |
                                                  benchmark::Counter::kInvert);
              if (w.mean_neighbours > 0) state.counters["neighbours"] = w.mean_neighbours;
            })
            ->UseRealTime()
            ->Unit(benchmark::kMillisecond);
      }
    }
}

// --- walls: the pair build inside a basin ------------------------------------------------------

/// About 50k particles (jittered unit lattice, ~21 neighbours) filling a disc of radius 126,
/// sorted by cell, and the disc's wall: none, the ellipse (a circle), or a 500-vertex polygon.
/// The timed operation is what the executor does at each full build: the ghosts' rebuild, then
/// the list (for the polygon with its visibility filter).
struct Basin {
  static constexpr double kRadius = 126.0, kCentre = 130.0;
  ParticleStore store{2};
  FieldId radius = -1;
  std::vector<seiche::Boundary> walls;
  Basin(const std::string& wall) {
    std::mt19937 random(42);
    std::uniform_real_distribution<double> jitter(-0.2, 0.2);
    std::vector<double> positions;
    for (int j = 0; j < 260; ++j)
      for (int i = 0; i < 260; ++i) {
        const double x = i + 0.5 + jitter(random), y = j + 0.5 + jitter(random);
        if (std::hypot(x - kCentre, y - kCentre) < kRadius - 0.5) positions.insert(positions.end(), {x, y});
      }
    store.add_set("fluid");
    store.append_particles(0, positions.size() / 2, positions.data());
    radius = store.add_field("R", FieldType::Scalar);
    store.add_field("v", FieldType::Vector);
    std::fill_n(store.component(radius, 0), store.real_count(), std::sqrt(21 / M_PI));
    seiche::Boundary boundary;
    boundary.kind = seiche::Boundary::Kind::Wall;
    if (wall == "ellipse") {
      boundary.shape.kind = seiche::Shape::Kind::Ellipse;
      boundary.shape.centre = {kCentre, kCentre, 0};
      boundary.shape.semi_axes = {kRadius, kRadius, 0};
      walls.push_back(boundary);
    } else if (wall == "polygon") {
      boundary.shape.kind = seiche::Shape::Kind::Polygon;
      for (int k = 0; k < 500; ++k)
        boundary.shape.vertices.push_back({kCentre + kRadius * std::cos(2 * M_PI * k / 500),
                                           kCentre + kRadius * std::sin(2 * M_PI * k / 500)});
      walls.push_back(boundary);
    }
    NeighbourSearch search(2);
    search.set_domain(lower, upper);
    search.sort(store, radius);
  }
  static constexpr double lower[2] = {0, 0}, upper[2] = {260, 260};
};

void register_wall_benchmarks() {
  for (const char* wall : {"none", "ellipse", "polygon"}) {
    const std::string name = std::string("BM_BasinPairBuild/wall:") + wall + "/threads:2";
    benchmark::RegisterBenchmark(name.c_str(), [wall](benchmark::State& state) {
      Basin basin(wall);
      seiche::GhostBoundary ghosts(basin.walls, 2, Basin::lower, Basin::upper);
      NeighbourSearch search(2);
      search.set_domain(Basin::lower, Basin::upper);
      search.set_threads(2);
      search.set_pair_filter(ghosts.pair_filter());
      const auto build = [&] {
        if (!ghosts.empty()) ghosts.rebuild(basin.store, basin.radius);
        search.build(basin.store, basin.radius);
      };
      build();  // warmed: every buffer grown
      for (auto _ : state) build();
      state.counters["particles"] = static_cast<double>(basin.store.real_count());
      state.counters["ghosts"] = static_cast<double>(basin.store.ghost_count());
      state.counters["pairs"] = static_cast<double>(search.list().pair_count());
    })
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(9)
        ->ReportAggregatesOnly(true);
  }
}

// --- the interleaved run -----------------------------------------------------------------------

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Page faults of the process so far (minor and major): a steady-state workload adds none.
long page_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt + usage.ru_majflt;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double load_average() {
  double load = -1.0;
  if (std::FILE* file = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(file, "%lf", &load) != 1) load = -1.0;
    std::fclose(file);
  }
  return load;
}

struct Sampled {
  Workload workload;
  int repeat = 1;  ///< runs per sample, so that a sample lasts about `sample_seconds`
  std::vector<double> wall, cpu;  ///< per unit, in ns, one entry per round
  long faults = 0;                ///< page faults during the timed runs, all rounds
  long runs = 0;
};

const Sampled* find(const std::vector<Sampled>& all, const std::string& name, Size size,
                    int threads) {
  for (const Sampled& s : all)
    if (s.workload.name == name && s.workload.particles == size.particles &&
        s.workload.neighbours == size.neighbours && s.workload.threads == threads)
      return &s;
  return nullptr;
}

int run_interleaved(int rounds, const std::string& only) {
  constexpr double sample_seconds = 0.05;
  std::printf(
      "# bench_particles --interleaved=%d: %d rounds, each timing every workload once "
      "(about %.0f ms each), round-robin; medians over the rounds.\n",
      rounds, rounds, 1e3 * sample_seconds);
  std::printf("# load average at start: %.2f\n", load_average());
  std::fflush(stdout);
  std::vector<Sampled> all;
  for (const Kind& kind : kKinds)
    for (int threads : {1, 2}) {
      if (threads == 2 && !kind.threaded) continue;
      for (const Size& size : kSizes) {
        if (!only.empty() && only != kind.name) continue;
        Sampled s;
        s.workload = kind.make(size.particles, size.neighbours, threads);
        // Warm up (buffers grown and touched), then size the sample from one timed run.
        s.workload.run();
        const double start = wall_seconds();
        s.workload.run();
        const double once = wall_seconds() - start;
        s.repeat = std::max(1, static_cast<int>(std::ceil(sample_seconds / std::max(once, 1e-7))));
        all.push_back(std::move(s));
      }
    }
  for (int round = 0; round < rounds; ++round) {
    // Each round starts one workload later, so that no workload always follows the same one.
    for (std::size_t n = 0; n < all.size(); ++n) {
      Sampled& s = all[(n + round) % all.size()];
      const long faults_start = page_faults();
      const double wall_start = wall_seconds(), cpu_start = process_cpu_seconds();
      for (int k = 0; k < s.repeat; ++k) s.workload.run();
      const double cpu = process_cpu_seconds() - cpu_start, wall = wall_seconds() - wall_start;
      s.faults += page_faults() - faults_start;
      s.runs += s.repeat;
      const double scale = 1e9 / (s.repeat * s.workload.units);
      s.wall.push_back(wall * scale);
      s.cpu.push_back(cpu * scale / s.workload.threads);
    }
  }
  std::printf("# load average at end: %.2f\n\n", load_average());
  std::printf(
      "| benchmark | particles | neighbours | threads | wall (ns/unit) | CPU per thread "
      "(ns/unit) | wall min..max over rounds | page faults per run |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (const Sampled& s : all) {
    const Workload& w = s.workload;
    char neighbours[32];
    if (w.mean_neighbours > 0)
      std::snprintf(neighbours, sizeof neighbours, "%.1f", w.mean_neighbours);
    else
      std::snprintf(neighbours, sizeof neighbours, "~%d", w.neighbours);
    std::printf("| %s (ns/%s) | %.0e | %s | %d | %.2f | %.2f | %.2f..%.2f | %.1f |\n",
                w.name.c_str(), w.unit, static_cast<double>(w.particles), neighbours, w.threads,
                median(s.wall), median(s.cpu), *std::min_element(s.wall.begin(), s.wall.end()),
                *std::max_element(s.wall.begin(), s.wall.end()),
                static_cast<double>(s.faults) / static_cast<double>(s.runs));
  }
  std::printf(
      "\nLinearity at ~21 neighbours: cost per unit, largest / smallest over 1e4, 1e5, "
      "1e6 (target <= 1.25), and 1e6 / 1e4:\n");
  const Size linear[] = {kSizes[0], kSizes[1], kSizes[2]};
  for (const Kind& kind : kKinds)
    for (int threads : {1, 2}) {
      if (threads == 2 && !kind.threaded) continue;
      for (bool use_cpu : {false, true}) {
        if (use_cpu && threads == 2) continue;
        double values[3];
        bool complete = true;
        for (int k = 0; k < 3; ++k) {
          const Sampled* s = find(all, kind.name, linear[k], threads);
          complete = complete && s;
          values[k] = s ? median(use_cpu ? s->cpu : s->wall) : 0.0;
        }
        if (!complete) continue;
        const double largest = *std::max_element(values, values + 3);
        const double smallest = *std::min_element(values, values + 3);
        std::printf("- %s, %d thread%s, %s: %.2f / %.2f / %.2f ns -> max/min %.3f, 1e6/1e4 %.3f\n",
                    kind.name, threads, threads > 1 ? "s" : "", use_cpu ? "CPU" : "wall", values[0],
                    values[1], values[2], largest / smallest, values[2] / values[0]);
      }
    }
  std::printf("\nTwo threads: wall(1 thread) / wall(2 threads), medians of the same rounds:\n");
  for (const Kind& kind : kKinds) {
    if (!kind.threaded || !find(all, kind.name, kSizes[0], 1)) continue;
    std::printf("- %s:", kind.name);
    for (const Size& size : kSizes) {
      const Sampled* one = find(all, kind.name, size, 1);
      const Sampled* two = find(all, kind.name, size, 2);
      std::printf(" %.0e/~%d %.2f;", static_cast<double>(size.particles), size.neighbours,
                  median(one->wall) / median(two->wall));
    }
    std::printf("\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;  // --only=NAME: the interleaved run of one benchmark (for profiling)
  for (int k = 1; k < argc; ++k)
    if (std::strncmp(argv[k], "--only=", 7) == 0) only = argv[k] + 7;
  for (int k = 1; k < argc; ++k) {
    if (std::strncmp(argv[k], "--interleaved", 13) == 0) {
      const char* value = std::strchr(argv[k], '=');
      const int rounds = value ? std::atoi(value + 1) : 9;
      if (rounds < 1) {
        std::fprintf(stderr, "bench_particles: --interleaved=ROUNDS needs ROUNDS >= 1\n");
        return 2;
      }
      return run_interleaved(rounds, only);
    }
  }
  register_google_benchmarks();
  register_wall_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
