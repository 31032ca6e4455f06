#pragma once
/// \brief The grid reference's lake from GIS files (docs/reference-solvers.md, "lake_grid"): the
/// wet mask rasterised from a shoreline polygon with islands, the bed sampled from a raster, both
/// read through Seiche's GIS library (include/seiche/gis: the same reading and sampling rules as
/// a case's <polygon file=...> and <raster>).
///
/// The grid covers the outer ring's bounding box from its lower-left corner with square cells of
/// the given spacing (the last row and column reach past it); a cell is wet when its centre is in
/// the water (inside the outer ring, outside every interior ring: the even-odd rule of
/// tests/support/rings.hpp), and its bed is the raster's value at that centre.
#include <string>
#include <vector>

#include "support/rings.hpp"
#include "support/stream_function.hpp"

namespace seiche::reference {

struct LakeMap {
  test_support::RegularGrid grid;
  std::vector<std::uint8_t> wet;
  std::vector<double> z;  ///< bed elevation at the wet cells' centres (0 on dry cells)
  test_support::PolygonRing outer;                ///< the shoreline's rings (empty for the
  std::vector<test_support::PolygonRing> islands;  ///< analytic lakes)
};

/// \brief Reads the shoreline (a vector file with one polygon feature) and the raster (band 1);
/// throws std::runtime_error naming the file when either cannot be read, when the two are in
/// different CRSs, or when the raster has no value at a wet cell's centre.
LakeMap lake_map_from_files(const std::string& raster_file, const std::string& shoreline_file,
                            double spacing);

}  // namespace seiche::reference
