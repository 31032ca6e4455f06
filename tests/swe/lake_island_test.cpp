// Acceptance of xml_cases/lake_island.xml (issue 15): a lake with an island from GIS files (the
// shoreline data/lake_island_shore.geojson with the island as its interior ring, the bed raster
// data/lake_island_bed.tif), 25 h at the case's default dx = 25 m:
// - at rest (no wind, --set wx=0 wy=0) on the raster bed: max speed below 1e-3 m/s and the
//   surface within 1 mm (max |eta|) at every output time, no particle confined, and the
//   kernel-sum calibration converged (run.log names no capped 'calibrate' group);
// - under the default wind, against the independent C-grid solver of bench/reference run here on
//   the same two files (lake_grid's LakeBed::Files, 25 m cells): max speed, the stream
//   function's extrema and the island's value (the net transport between the shore and the
//   island) within 15 %, the same number of gyres; no particle needed the wall confinement
//   (diagnostics.csv's confined_particles stays 0).
// The stream function of both comes from tests/support/stream_function.hpp on the same 25 m grid
// and wet mask (the shoreline's rings), the particles' b v by Shepard interpolation. Each run's
// folder gets psi.csv (x, y, psi per wet cell) for scripts/validation/plot_lake_island.py.
// Label long: each run takes minutes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "lake_grid_figures.hpp"
#include "lake_measures.hpp"
#include "seiche/gis/shoreline.hpp"
#include "swe_run.hpp"

namespace {

using namespace seiche;

const std::string kData = std::string(SEICHE_SOURCE_DIR) + "/xml_cases/data/";
const std::string kShoreline = kData + "lake_island_shore.geojson";
const std::string kRaster = kData + "lake_island_bed.tif";
constexpr double kParticleSpacing = 25.0;
constexpr double kGridSpacing = 25.0;

swe_test::LakeShape lake_shape() {
  const gis::Shoreline shore = gis::read_shoreline(kShoreline, gis::FeatureChoice{}, "");
  std::vector<test_support::PolygonRing> islands;
  for (const auto& hole : shore.holes) islands.emplace_back(hole.begin(), hole.end());
  return swe_test::polygon_lake({shore.outer.begin(), shore.outer.end()}, islands);
}

swe_test::LakeFigures grid_reference(const std::string& folder) {
  reference::LakeSetup setup;
  setup.bed = reference::LakeBed::Files;
  setup.raster_file = kRaster;
  setup.shoreline_file = kShoreline;
  setup.spacing = kGridSpacing;
  const swe_test::LakeFigures figures = swe_test::grid_figures(reference::run_lake(setup));
  std::filesystem::create_directories(folder);
  swe_test::write_psi(figures.psi, folder + "/psi.csv");
  return figures;
}

void print(const char* who, const swe_test::LakeFigures& f) {
  std::printf("  %-5s max speed %.4f m/s, psi in [%.2f, %.2f] m^3/s, %zu gyre(s):", who,
              f.max_speed, f.psi_min, f.psi_max, f.gyres.size());
  for (const auto& gyre : f.gyres)
    std::printf(" %s %.2f at (%.0f, %.0f)", gyre.sign > 0 ? "ccw" : "cw", gyre.extremum, gyre.x,
                gyre.y);
  for (const auto& island : f.islands)
    std::printf("; island at (%.0f, %.0f) psi %.2f m^3/s (%d cuts, spread %.2f)", island.x,
                island.y, island.psi, island.cuts, island.spread);
  std::printf("\n");
}

TEST(SweLakeIsland, StaysAtRestOnTheRasterBedAtEveryOutputTimeOver25Hours) {
  const swe_test::RunResult& run =
      swe_test::run_case_once("lake_island", {{"wx", "0"}, {"wy", "0"}}, "lake_island_rest");
  ASSERT_EQ(run.exit_code, 0) << run.errors;
  const auto [worst_speed, worst_deviation] = swe_test::expect_at_rest_every_frame(run, 1e-3, 1e-3);
  swe_test::expect_no_confinement(run);
  std::ifstream log(run.folder + "/run.log");
  ASSERT_TRUE(log) << run.folder << "/run.log";
  std::stringstream text;
  text << log.rdbuf();
  EXPECT_EQ(text.str().find("group 'calibrate' hit its iteration cap"), std::string::npos);
  std::printf("lake_island at rest: max speed %.3e m/s, max |eta| %.3e m over 25 h\n",
              worst_speed, worst_deviation);
}

TEST(SweLakeIsland, WindDrivesTheCirculationAroundTheIslandLikeTheGridReference) {
  const swe_test::RunResult& run = swe_test::run_case_once("lake_island", {}, "lake_island");
  ASSERT_EQ(run.exit_code, 0) << run.errors;
  swe_test::expect_no_confinement(run);
  const swe_test::Frame frame = swe_test::read_frame(run.folder, "lake_island");
  EXPECT_NEAR(frame.time, 25 * 3600.0, 1e-6);
  const swe_test::LakeFigures sph = swe_test::measure_lake(
      frame, lake_shape(), 2 * kParticleSpacing, kGridSpacing, 2 * kParticleSpacing);
  swe_test::write_psi(sph.psi, run.folder + "/psi.csv");
  const swe_test::LakeFigures grid =
      grid_reference(std::filesystem::path(run.folder).parent_path().string() +
                     "/lake_island_grid");
  std::printf("lake_island:\n");
  print("SPH", sph);
  print("grid", grid);
  ASSERT_EQ(sph.islands.size(), 1u);
  ASSERT_EQ(grid.islands.size(), 1u);
  EXPECT_EQ(sph.gyres.size(), grid.gyres.size());
  swe_test::expect_within(sph.max_speed, grid.max_speed, 0.15, "max speed");
  swe_test::expect_within(sph.psi_max, grid.psi_max, 0.15, "psi max");
  swe_test::expect_within(sph.psi_min, grid.psi_min, 0.15, "psi min");
  swe_test::expect_within(sph.islands[0].psi, grid.islands[0].psi, 0.15, "island psi");
}

}  // namespace
