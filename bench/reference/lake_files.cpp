#include "reference/lake_files.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "seiche/gis/raster.hpp"
#include "seiche/gis/shoreline.hpp"

namespace seiche::reference {

LakeMap lake_map_from_files(const std::string& raster_file, const std::string& shoreline_file,
                            double spacing) {
  // gis::GisError is a std::runtime_error naming the file.
  const gis::Shoreline shore = gis::read_shoreline(shoreline_file, gis::FeatureChoice{}, "");
  const gis::Raster bed = gis::Raster::open(raster_file, 1, "");
  if (!gis::same_crs(shore.crs, bed.crs()))
    throw std::runtime_error("the shoreline " + shoreline_file + " is in " + shore.crs.label +
                             " but the raster " + raster_file + " in " + bed.crs().label);
  LakeMap map;
  map.outer.assign(shore.outer.begin(), shore.outer.end());
  for (const gis::Ring& hole : shore.holes) map.islands.emplace_back(hole.begin(), hole.end());
  double low_x = map.outer[0][0], high_x = low_x, low_y = map.outer[0][1], high_y = low_y;
  for (const auto& p : map.outer) {
    low_x = std::min(low_x, p[0]);
    high_x = std::max(high_x, p[0]);
    low_y = std::min(low_y, p[1]);
    high_y = std::max(high_y, p[1]);
  }
  map.grid = {low_x, low_y, spacing, static_cast<int>(std::ceil((high_x - low_x) / spacing)),
              static_cast<int>(std::ceil((high_y - low_y) / spacing))};
  map.wet.assign(map.grid.size(), 0);
  map.z.assign(map.grid.size(), 0.0);
  for (int j = 0; j < map.grid.ny; ++j)
    for (int i = 0; i < map.grid.nx; ++i) {
      const double x = map.grid.centre_x(i), y = map.grid.centre_y(j);
      if (!test_support::inside_rings(map.outer, map.islands, x, y)) continue;
      const gis::Sample sample = bed.sample(x, y);
      if (sample.status != gis::SampleStatus::Value) {
        std::ostringstream message;
        message << "the raster " << raster_file << " has no value at the wet cell centre (" << x
                << ", " << y << "): " << bed.why_no_value(sample, x, y);
        throw std::runtime_error(message.str());
      }
      const std::size_t c = map.grid.index(i, j);
      map.wet[c] = 1;
      map.z[c] = sample.value;
    }
  return map;
}

}  // namespace seiche::reference
