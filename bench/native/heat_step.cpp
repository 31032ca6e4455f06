#include "heat_step.hpp"

#include <cmath>
#include <cstdint>

#include "wendland_c2_2d.hpp"

namespace seiche::bench {

NativeHeatStep::NativeHeatStep(CaseHarness& harness)
    : harness_(harness),
      kappa_(harness.parameter("kappa")),
      temperature_(harness.field("T")),
      volume_(harness.field("V")),
      radius_(harness.field("R")) {}

void NativeHeatStep::step(int threads) {
  namespace kernel = wendland_c2_2d;
  ParticleStore& store = harness_.store();
  const NeighbourList& list = harness_.executor().neighbours();
  const std::uint64_t* offsets = list.offsets.data();
  const std::uint32_t* neighbours = list.neighbours.data();
  const double *x = store.component(store.position(), 0), *y = store.component(store.position(), 1);
  const double *temperature = store.component(temperature_, 0),
               *volume = store.component(volume_, 0), *radius = store.component(radius_, 0);
  next_temperature_.resize(store.size());
  double* next = next_temperature_.data();
  const double rate_scale = harness_.time_step() * kappa_ * 2.0;
  const long n = static_cast<long>(store.real_count());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], ti = temperature[i];
    const double inverse_radius = 1.0 / radius[i];
    const double gradient_scale = kernel::gradient_scale(inverse_radius);
    double sum = 0.0;
    for (std::uint64_t p = offsets[i]; p < offsets[i + 1]; ++p) {
      const std::uint32_t j = neighbours[p];
      const double dx = xi - x[j], dy = yi - y[j];
      const double t = kernel::support_fraction(std::sqrt(dx * dx + dy * dy), inverse_radius);
      sum += volume[j] * (ti - temperature[j]) * (gradient_scale * kernel::gradient_over_q(t));
    }
    next[i] = ti + rate_scale * sum;
  }
  // Gather form: the new values go in after the pass (numerics of the executor, style.md rule 6).
  store.component_array(temperature_, 0).swap(next_temperature_);
}

}  // namespace seiche::bench
