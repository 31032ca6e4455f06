#include "seiche/time/failure_check.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace seiche::time {
namespace {

NumericalFailure failure_at(const ParticleStore& store, std::size_t i, std::string what,
                            std::string field) {
  NumericalFailure failure{std::move(what), std::move(field), store.ids()[i], {0, 0, 0}};
  for (int a = 0; a < store.dimension(); ++a)
    failure.position[a] = store.component(store.position(), a)[i];
  return failure;
}

/// The first of the `count` values value_at(i) outside [lower, upper] (a NaN is outside), if any.
/// A counting pass without branches first (it vectorises), then a scan only on a hit.
template <class ValueAt>
std::optional<std::size_t> first_outside(std::size_t count, double lower, double upper,
                                         const ValueAt& value_at) {
  std::size_t outside = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double value = value_at(i);
    outside += !((value >= lower) & (value <= upper));  // `&`, not `&&`: no branch
  }
  if (outside == 0) return std::nullopt;
  for (std::size_t i = 0; i < count; ++i) {
    const double value = value_at(i);
    if (!(value >= lower && value <= upper)) return i;
  }
  return std::nullopt;
}

std::string short_number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// "is above its limit 5 (|v| = 17.3)", "is below its limit 0 (b = -0.2)" or "is not finite".
/// `above`: the value broke the upper bound (else the lower one, or it is not a number).
std::string limit_broken(const std::string& field, bool is_vector, double value, bool above,
                         const FieldBound& limit) {
  if (std::isnan(value)) return "is not finite";
  const std::string shown = (is_vector ? "|" + field + "|" : field) + " = " + short_number(value);
  if (above) return "is above its limit " + short_number(limit.upper) + " (" + shown + ")";
  return "is below its limit " + short_number(limit.lower) + " (" + shown + ")";
}

}  // namespace

std::optional<NumericalFailure> find_limit_violation(const ParticleStore& store,
                                                     const std::vector<FieldBound>& limits) {
  const std::size_t count = store.real_count();
  for (const FieldBound& limit : limits) {
    const std::string& name = store.field_name(limit.field);
    if (store.field_type(limit.field) == FieldType::Scalar) {
      const double* value = store.component(limit.field, 0);
      const auto i = first_outside(count, limit.lower, limit.upper,
                                   [value](std::size_t k) { return value[k]; });
      if (i)
        return failure_at(
            store, *i, limit_broken(name, false, value[*i], value[*i] > limit.upper, limit), name);
      continue;
    }
    // The norm (a tensor's Frobenius norm) against [lower, upper] as the squared norm against the
    // squared bounds: no square root per particle. A negative upper bound admits no norm, a lower
    // one <= 0 excludes none.
    const int components = store.component_count(limit.field);
    const double* const vx = store.component(limit.field, 0);
    const double* const vy = components > 1 ? store.component(limit.field, 1) : nullptr;
    const double* const vz = components > 2 ? store.component(limit.field, 2) : nullptr;
    const double* rest[6] = {};  // a tensor's components 3 to 8
    for (int c = 3; c < components; ++c) rest[c - 3] = store.component(limit.field, c);
    const auto squared_norm = [=](std::size_t k) {  // the branches are loop-invariant
      double sum = vx[k] * vx[k];
      if (vy) sum += vy[k] * vy[k];
      if (vz) sum += vz[k] * vz[k];
      for (int c = 3; c < components; ++c) sum += rest[c - 3][k] * rest[c - 3][k];
      return sum;
    };
    const double lower =
        limit.lower > 0 ? limit.lower * limit.lower : -std::numeric_limits<double>::infinity();
    const double upper = limit.upper >= 0 ? limit.upper * limit.upper : -1.0;
    const auto i = first_outside(count, lower, upper, squared_norm);
    if (i) {
      const double squared = squared_norm(*i);
      double norm = std::isnan(squared) ? squared : 0.0;
      for (int c = 0; c < components && !std::isnan(norm); ++c)
        norm = std::hypot(norm, store.component(limit.field, c)[*i]);
      return failure_at(store, *i, limit_broken(name, true, norm, squared > upper, limit), name);
    }
  }
  return std::nullopt;
}

std::optional<NumericalFailure> find_numerical_failure(const ParticleStore& store,
                                                       const std::vector<FieldId>& state_fields,
                                                       const std::array<double, 3>& domain_lower,
                                                       const std::array<double, 3>& domain_upper,
                                                       const std::vector<FieldBound>& limits) {
  if (auto failure = find_numerical_failure(store, state_fields, domain_lower, domain_upper))
    return failure;
  return find_limit_violation(store, limits);
}

std::optional<NumericalFailure> find_numerical_failure(const ParticleStore& store,
                                                       const std::vector<FieldId>& state_fields,
                                                       const std::array<double, 3>& domain_lower,
                                                       const std::array<double, 3>& domain_upper) {
  const std::size_t count = store.real_count();
  for (FieldId field : state_fields)
    for (int c = 0; c < store.component_count(field); ++c) {
      const double* value = store.component(field, c);
      // A sum is non-finite exactly when some term is (or it overflows): scan only on a hit.
      double total = 0.0;
      for (std::size_t i = 0; i < count; ++i) total += value[i] * 0.0;
      if (std::isfinite(total)) continue;
      for (std::size_t i = 0; i < count; ++i)
        if (!std::isfinite(value[i]))
          return failure_at(store, i, "is not finite", store.field_name(field));
    }
  for (int a = 0; a < store.dimension(); ++a) {
    if (!(domain_lower[a] < domain_upper[a])) continue;
    const double* x = store.component(store.position(), a);
    for (std::size_t i = 0; i < count; ++i)
      if (x[i] < domain_lower[a] || x[i] > domain_upper[a])
        return failure_at(store, i, "left the domain", "x");
  }
  return std::nullopt;
}

namespace {

/// "field 'v' is not finite at particle id 7, position (1, 2)".
std::string describe_particle(const NumericalFailure& failure, int dimension) {
  std::ostringstream text;
  text.precision(10);
  if (failure.field == "x" && failure.what == "left the domain")
    text << "field 'x': particle id " << failure.particle_id << " left the domain";
  else
    text << "field '" << failure.field << "' " << failure.what << " at particle id "
         << failure.particle_id;
  text << ", position (";
  for (int a = 0; a < dimension; ++a) text << (a ? ", " : "") << failure.position[a];
  text << ")";
  return text.str();
}

}  // namespace

std::string describe(const NumericalFailure& failure, std::uint64_t step, double time,
                     int dimension) {
  std::ostringstream text;
  text.precision(10);
  text << "numerical failure at step " << step << ", t = " << time << ": "
       << describe_particle(failure, dimension);
  return text.str();
}

std::string describe_initial(const NumericalFailure& failure, int dimension) {
  return "numerical failure in the initial state (t = 0, after the initial values and the "
         "<initialise> groups): " + describe_particle(failure, dimension);
}

}  // namespace seiche::time
