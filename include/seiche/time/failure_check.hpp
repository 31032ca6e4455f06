#pragma once
/// \file
/// \brief The once-per-step check for a numerical failure (product.md exit code 3): a non-finite
/// value in a state field (the position and every field the integrator advances), a particle
/// outside the domain box, or a value outside a case's `<limit>` (the value of a scalar field, the
/// norm of a vector field). One pass over each of those arrays, no allocation: cheap next to a
/// neighbour pass.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "seiche/particles/particle_store.hpp"

namespace seiche::time {

struct NumericalFailure {
  std::string what;   ///< "is not finite", "left the domain", "is above its limit 5 (|v| = 17.3)"
  std::string field;  ///< the field's name ("x" for the domain test)
  std::uint64_t particle_id = 0;
  std::array<double, 3> position{0, 0, 0};
};

/// \brief The first failure among the real particles, fields checked in the order given (each
/// with all its components), then the domain box [lower, upper] on every axis where
/// lower < upper. nullopt when the state is sound.
std::optional<NumericalFailure> find_numerical_failure(const ParticleStore& store,
                                                       const std::vector<FieldId>& state_fields,
                                                       const std::array<double, 3>& domain_lower,
                                                       const std::array<double, 3>& domain_upper);

/// A case's `<limit>` on one store field: every real particle's value (a vector's norm |v|) must
/// lie in [lower, upper]. An infinite bound is no bound (a NaN still fails it).
struct FieldBound {
  FieldId field = -1;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

/// \brief The same checks, then every limit in the order given: the first particle of the first
/// limit it breaks (a value above `upper`, below `lower`, or not a number).
std::optional<NumericalFailure> find_numerical_failure(const ParticleStore& store,
                                                       const std::vector<FieldId>& state_fields,
                                                       const std::array<double, 3>& domain_lower,
                                                       const std::array<double, 3>& domain_upper,
                                                       const std::vector<FieldBound>& limits);

/// \brief The first real particle outside one of `limits`, limits taken in order; nullopt when
/// every particle is within all of them.
std::optional<NumericalFailure> find_limit_violation(const ParticleStore& store,
                                                     const std::vector<FieldBound>& limits);

/// \brief "step 12, t = 0.5: field 'v' is not finite at particle id 7, position (1, 2)".
std::string describe(const NumericalFailure& failure, std::uint64_t step, double time,
                     int dimension);

/// \brief The same for the state at t = 0, before the first step: "numerical failure in the
/// initial state (t = 0, ...): field 'q' is not finite at particle id 2, position (-0.375)".
std::string describe_initial(const NumericalFailure& failure, int dimension);

}  // namespace seiche::time
