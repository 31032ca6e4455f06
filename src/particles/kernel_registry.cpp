/// \file
/// \brief The kernel registry: one line per kernel (its file kernel_<name>.cpp gives the entry),
/// and the dispatch from (kernel, dimension) to the batch loop, made once per call, outside it.
#include <array>

#include "kernel_batch.hpp"

namespace seiche {
namespace {

using kernel_detail::KernelEntry;

const std::array<KernelEntry, 4>& entries() {
  // Indexed by KernelId: keep the order of the enum.
  static const std::array<KernelEntry, 4> table = {
      kernel_detail::wendland_c2_entry(),
      kernel_detail::wendland_c4_entry(),
      kernel_detail::cubic_spline_entry(),
      kernel_detail::quintic_spline_entry(),
  };
  return table;
}

const KernelEntry& entry(KernelId id) {
  return entries()[static_cast<int>(id)];
}

}  // namespace

const std::vector<KernelInfo>& kernel_registry() {
  static const std::vector<KernelInfo> infos = [] {
    std::vector<KernelInfo> list;
    for (const KernelEntry& e : entries()) list.push_back({e.id, e.name, e.description});
    return list;
  }();
  return infos;
}

bool find_kernel(const std::string& name, KernelId& id) {
  for (const KernelInfo& info : kernel_registry()) {
    if (info.name == name) {
      id = info.id;
      return true;
    }
  }
  return false;
}

const std::string& kernel_name(KernelId id) {
  return kernel_registry()[static_cast<int>(id)].name;
}

void kernel_values(KernelId kernel, int dimension, const double* r, const double* support_radius,
                   double* out, int count) {
  entry(kernel).values[dimension - 1](r, support_radius, out, count);
}

void kernel_gradient_factors(KernelId kernel, int dimension, const double* r,
                             const double* support_radius, double* out, int count) {
  entry(kernel).gradient_factors[dimension - 1](r, support_radius, out, count);
}

void kernel_values_at_radius(KernelId kernel, int dimension, const double* r, double support_radius,
                             double* out, int count) {
  entry(kernel).values_at_radius[dimension - 1](r, support_radius, out, count);
}

void kernel_gradient_factors_at_radius(KernelId kernel, int dimension, const double* r,
                                       double support_radius, double* out, int count) {
  entry(kernel).gradient_factors_at_radius[dimension - 1](r, support_radius, out, count);
}

double kernel_value(KernelId kernel, int dimension, double r, double support_radius) {
  double out;
  kernel_values(kernel, dimension, &r, &support_radius, &out, 1);
  return out;
}

double kernel_gradient_factor(KernelId kernel, int dimension, double r, double support_radius) {
  double out;
  kernel_gradient_factors(kernel, dimension, &r, &support_radius, &out, 1);
  return out;
}

}  // namespace seiche
