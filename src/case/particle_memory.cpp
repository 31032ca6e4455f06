// How many particles a case makes, what they cost in memory, and whether that fits: all decided
// before a single particle is allocated.
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "seiche/case/case_reader.hpp"
#include "seiche/particles/lattice.hpp"

namespace seiche {

std::size_t estimate_particle_count(const Model& model) {
  const std::size_t most = std::numeric_limits<std::size_t>::max();
  std::size_t total = 0;
  for (const ParticleSet& set : model.particle_sets) {
    const std::size_t count =
        lattice_point_count(set, model.dimension, model.domain_lower, model.domain_upper);
    total = count > most - total ? most : total + count;
  }
  return total;
}

std::size_t estimate_bytes_per_particle(const Model& model) {
  // x (dimension components) and id, then every declared field.
  std::size_t components = static_cast<std::size_t>(model.dimension) + 1;
  for (const FieldDecl& field : model.fields)
    components += static_cast<std::size_t>(component_count(field.type, model.dimension));
  const std::size_t field_bytes = 4 * 8 * components;  // state, fresh results, integrator, ghosts
  const std::size_t neighbour_bytes = 64 * 4;          // a neighbour list of 64 uint32 indices
  const std::size_t sort_bytes = 4 * 8;                // cell index, permutation, offsets
  return field_bytes + neighbour_bytes + sort_bytes;
}

std::size_t available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    if (line.rfind("MemAvailable:", 0) == 0) {
      std::istringstream fields(line.substr(13));
      double kilobytes = 0;
      if (fields >> kilobytes) return static_cast<std::size_t>(kilobytes * 1024);
    }
  }
  const long pages = sysconf(_SC_AVPHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page_size > 0) return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page_size);
  return 0;
}

bool check_particle_memory(const Model& model, std::size_t available_bytes,
                           DiagnosticSink& diagnostics) {
  if (available_bytes == 0) return true;
  const double particles = static_cast<double>(estimate_particle_count(model));
  const double bytes_each = static_cast<double>(estimate_bytes_per_particle(model));
  const double needed = particles * bytes_each;
  if (needed <= static_cast<double>(available_bytes)) return true;
  std::ostringstream message;
  message.precision(3);
  message << "the case would make about " << particles << " particles, needing about "
          << needed / 1e9 << " GB (" << bytes_each << " bytes each), but only "
          << static_cast<double>(available_bytes) / 1e9
          << " GB of memory is available; use a coarser spacing (e.g. --set dx=...)";
  const SourceLocation where =
      model.particle_sets.empty() ? SourceLocation{model.file, 0, 0} : model.particle_sets.front().where;
  diagnostics.error({where.file, where.line, 0}, message.str());
  return false;
}

}  // namespace seiche
