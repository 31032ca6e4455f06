/// \file
/// \brief The kernel registry: one line per built-in kernel (its file kernel_<name>.cpp gives the
/// entry), register_kernel for kernels defined elsewhere, and the dispatch from (kernel,
/// dimension) to the batch loop, made once per call, outside it.
#include <stdexcept>
#include <string>

#include "seiche/particles/kernel_definition.hpp"

namespace seiche {
namespace {

using kernel_detail::KernelEntry;

/// The kernels, indexed by KernelId: the built-in ones in the order of the enum, then those
/// added by register_kernel.
struct Registry {
  std::vector<KernelEntry> entries;
  std::vector<KernelInfo> infos;
  void add(KernelEntry entry) {
    entry.id = static_cast<KernelId>(entries.size());
    entries.push_back(entry);
    infos.push_back({entry.id, entry.name, entry.description});
  }
};

Registry& registry() {
  static Registry table = [] {
    Registry built_in;
    // One line per kernel file (kernel_<name>.cpp), in the order of the KernelId enum.
    built_in.add(kernel_detail::wendland_c2_entry());
    built_in.add(kernel_detail::wendland_c4_entry());
    built_in.add(kernel_detail::cubic_spline_entry());
    built_in.add(kernel_detail::quintic_spline_entry());
    return built_in;
  }();
  return table;
}

const KernelEntry& entry(KernelId id) {
  return registry().entries[static_cast<std::size_t>(id)];
}

}  // namespace

const kernel_detail::KernelEntry& kernel_detail::kernel_entry(KernelId id) {
  return entry(id);
}

const std::vector<KernelInfo>& kernel_registry() {
  return registry().infos;
}

KernelId register_kernel(const kernel_detail::KernelEntry& kernel) {
  KernelId existing;
  if (find_kernel(kernel.name, existing))
    throw std::logic_error(std::string("kernel '") + kernel.name + "' is registered twice");
  registry().add(kernel);
  return registry().infos.back().id;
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
  return kernel_registry()[static_cast<std::size_t>(id)].name;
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
