// Particle placement and wall confinement driven by the case: a Region set keeps exactly the
// candidate lattice points its expression accepts; a particle bouncing between two walls follows
// the folded straight line.
#include <gtest/gtest.h>

#include <cmath>

#include "case_runner.hpp"
#include "seiche/particles/lattice.hpp"

namespace seiche::test {
namespace {

std::string oscillator_case() { return source_path("tests/time/cases/oscillator.xml"); }

TEST(ParticleSetup, RegionSetKeepsExactlyTheLatticePointsInsideItsExpression) {
  // A disc of radius 3 as a Region shape, on the domain's lattice at spacing 0.5 (1D: an interval).
  time::RunOptions options;
  options.output_directory = scratch_folder("region_set");
  options.max_steps = 0;
  auto simulation = make_simulation(
      {oscillator_case(), {{"<box lower=\"x0 - 0.25\" upper=\"x0 + 0.25\"/>", "<region>9 > x.x^2</region>"}}, {}},
      options);
  ASSERT_TRUE(simulation);
  std::size_t inside = 0;
  for (const LatticePoint& p : lattice_positions(simulation->model(), 0))
    if (9 > p[0] * p[0]) ++inside;
  ASSERT_GT(inside, 0u);
  EXPECT_EQ(simulation->store().set_end(0), inside);
  const ParticleStore& store = simulation->store();
  for (std::size_t i = 0; i < store.set_end(0); ++i)
    EXPECT_LT(std::abs(store.component(store.position(), 0)[i]), 3.0);
}

TEST(WallConfinement, ParticleBouncingBetweenTwoWallsFollowsTheFoldedLine) {
  // v = 1 from x0 = 1 between walls at -1.5 and 1.5: the exact path is the straight line
  // 1 + t folded into [-1.5, 1.5] (period 6), and v flips sign at each wall.
  time::RunOptions options;
  options.output_directory = scratch_folder("wall_bounce");
  auto simulation = make_simulation(
      {oscillator_case(),
       {{"-omega^2 * x", "0 * x"},
        {"  </particles>", "    <initial field=\"v\">vec(1)</initial>\n  </particles>\n"
                           "  <boundaries><wall><box lower=\"-1.5\" upper=\"1.5\"/></wall></boundaries>"}},
       {{"frames", "1"}}},
      options);
  ASSERT_TRUE(simulation);
  const time::RunResult result = simulation->run();
  ASSERT_EQ(result.status, time::RunStatus::Finished);
  const double unfolded = 1.0 + result.time + 1.5;  // distance from the lower wall, unfolded
  const double phase = std::fmod(unfolded, 6.0);
  const double expected_x = phase <= 3.0 ? phase - 1.5 : 4.5 - phase;
  const double expected_v = phase <= 3.0 ? 1.0 : -1.0;
  const ParticleStore& store = simulation->store();
  EXPECT_NEAR(store.component(store.position(), 0)[0], expected_x, 1e-9);
  EXPECT_EQ(store.component(simulation->field("v"), 0)[0], expected_v);
  // Every bounce is one particle pushed back by a wall (u = 3, 6, ...: the walls, from u = 2.5):
  // the last column of diagnostics.csv counts them.
  const std::string table = read_text_file(options.output_directory + "/diagnostics.csv");
  ASSERT_NE(table.find(",confined_particles\n"), std::string::npos);
  const std::string last_row = table.substr(table.rfind('\n', table.size() - 2) + 1);
  EXPECT_GE(std::floor(unfolded / 3.0), 2.0);
  EXPECT_EQ(std::stod(last_row.substr(last_row.rfind(',') + 1)), std::floor(unfolded / 3.0));
}

}  // namespace
}  // namespace seiche::test
