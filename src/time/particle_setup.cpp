#include "seiche/time/particle_setup.hpp"

#include <vector>

#include "seiche/particles/lattice.hpp"
#include "seiche/exec/executor.hpp"

namespace seiche::time {
namespace {

std::vector<double> flatten(const std::vector<LatticePoint>& points, int dimension) {
  std::vector<double> flat;
  flat.reserve(points.size() * dimension);
  for (const LatticePoint& p : points)
    for (int a = 0; a < dimension; ++a) flat.push_back(p[a]);
  return flat;
}

/// Keeps the candidate points where the set's region test stores a non-zero value. The test is a
/// pointwise program over set `set_index`, so it runs on a scratch store holding the candidates
/// in that set alone.
std::vector<double> keep_inside_region(const Model& model, const plan::Plan& plan, int set_index,
                                       const std::vector<double>& candidates, int threads) {
  const int dimension = model.dimension;
  ParticleStore scratch(dimension);
  for (const ParticleSet& set : model.particle_sets) scratch.add_set(set.name);
  const std::size_t count = candidates.size() / dimension;
  scratch.append_particles(set_index, count, candidates.data());
  Executor executor(plan, scratch, nullptr, model.domain_lower.data(), model.domain_upper.data(),
                    threads);
  executor.run(plan.region_tests[set_index]);
  const double* inside = scratch.component(executor.store_field(plan.region_field), 0);
  const std::size_t begin = scratch.set_begin(set_index);
  std::vector<double> kept;
  for (std::size_t k = 0; k < count; ++k)
    if (inside[begin + k] != 0.0)
      kept.insert(kept.end(), candidates.begin() + k * dimension,
                  candidates.begin() + (k + 1) * dimension);
  return kept;
}

}  // namespace

std::unique_ptr<ParticleStore> build_particle_store(const Model& model, const plan::Plan& plan,
                                                    bool fill_particles, int threads,
                                                    DiagnosticSink& diagnostics) {
  auto store = std::make_unique<ParticleStore>(model.dimension);
  for (const ParticleSet& set : model.particle_sets) store->add_set(set.name);
  if (!fill_particles) return store;
  for (std::size_t s = 0; s < model.particle_sets.size(); ++s) {
    const ParticleSet& set = model.particle_sets[s];
    std::vector<double> positions = flatten(lattice_positions(model, s), model.dimension);
    const bool has_region_test = s < plan.region_tests.size() && !plan.region_tests[s].empty() &&
                                 plan.region_field >= 0;
    if (set.shape.kind == Shape::Kind::Region && has_region_test)
      positions = keep_inside_region(model, plan, static_cast<int>(s), positions, threads);
    const std::size_t count = positions.size() / model.dimension;
    if (count == 0) {
      diagnostics.error(set.where, "particle set '" + set.name + "' holds no particle: its shape " +
                                       "contains no lattice point at spacing " +
                                       std::to_string(set.spacing));
      continue;
    }
    store->append_particles(static_cast<int>(s), count, positions.data());
  }
  if (diagnostics.has_errors()) return nullptr;
  return store;
}

}  // namespace seiche::time
