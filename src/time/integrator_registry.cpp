#include "seiche/time/heun.hpp"
#include "seiche/time/integrator.hpp"
#include "seiche/time/symplectic_euler.hpp"

namespace seiche::time {

const std::vector<IntegratorInfo>& integrator_registry() {
  static const std::vector<IntegratorInfo> registry = {
      {"symplectic_euler", "first order; each group's rates applied right after it (seed eq. 16)",
       false, [] { return std::make_unique<SymplecticEuler>(); }},
      {"heun", "second order SSP-RK2 (Heun): two stages over all groups", true,
       [] { return std::make_unique<Heun>(); }},
  };
  return registry;
}

const IntegratorInfo* find_integrator(const std::string& name) {
  for (const IntegratorInfo& info : integrator_registry())
    if (info.name == name) return &info;
  return nullptr;
}

std::unique_ptr<TimeIntegrator> make_integrator(const std::string& name) {
  const IntegratorInfo* info = find_integrator(name);
  return info != nullptr ? info->make() : nullptr;
}

}  // namespace seiche::time
