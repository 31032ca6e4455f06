#pragma once
/// \file
/// \brief The particles a run starts from: one store set per ParticleSet of the model, in the
/// model's order, filled with its lattice (particles/lattice.hpp); a set with a Region shape keeps only
/// the candidate points where its compiled region test (Plan::region_tests) is non-zero.
/// The memory check happens before (case/read_case, check_particle_memory).
#include <memory>

#include "seiche/core/diagnostics.hpp"
#include "seiche/core/model.hpp"
#include "seiche/expr/plan.hpp"
#include "seiche/particles/particle_store.hpp"

namespace seiche::time {

/// \brief The store with every set's particles placed (positions only; the executor adds the
/// plan's fields). nullptr, with an error at the set's line, when a set ends up empty.
/// `fill_particles` false: the sets are declared but left empty (a restart appends its own).
std::unique_ptr<ParticleStore> build_particle_store(const Model& model, const plan::Plan& plan,
                                                    bool fill_particles, int threads,
                                                    DiagnosticSink& diagnostics);

}  // namespace seiche::time
