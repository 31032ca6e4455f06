// xml_cases/heat_2d.xml against its exact solution: a Gaussian spot diffusing through `laplace`,
// T = (s0^2 / s^2) exp(-|x|^2 / (2 s^2)), s^2 = s0^2 + 2 kappa t. The error must shrink under
// refinement (dx halved twice at fixed h/dx).
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "case_runner.hpp"

namespace seiche::test {
namespace {

struct HeatError {
  double max_error = 0;  ///< max_i |T_i - T_exact(x_i)|
  double l1_error = 0;   ///< sum_i V_i |T_i - T_exact(x_i)|
  double time = 0;
};

HeatError heat_error(double dx) {
  time::RunOptions options;
  options.output_directory = scratch_folder("heat_2d_" + std::to_string(dx));
  auto simulation = make_simulation(
      {source_path("xml_cases/heat_2d.xml"), {}, {{"dx", std::to_string(dx)}, {"frames", "1"}}},
      options);
  if (!simulation) return {NAN, NAN, NAN};
  const time::RunResult result = simulation->run();
  EXPECT_EQ(result.status, time::RunStatus::Finished);
  const double s0 = simulation->model().find_parameter("s0")->value;
  const double kappa = simulation->model().find_parameter("kappa")->value;
  const double variance = s0 * s0 + 2 * kappa * result.time;
  const ParticleStore& store = simulation->store();
  const double* x = store.component(store.position(), 0);
  const double* y = store.component(store.position(), 1);
  const double* temperature = store.component(simulation->field("T"), 0);
  const double* area = store.component(simulation->field("V"), 0);
  HeatError error;
  error.time = result.time;
  for (std::size_t i = 0; i < store.set_end(0); ++i) {
    const double exact =
        s0 * s0 / variance * std::exp(-(x[i] * x[i] + y[i] * y[i]) / (2 * variance));
    const double e = std::abs(temperature[i] - exact);
    error.max_error = std::max(error.max_error, e);
    error.l1_error += area[i] * e;
  }
  return error;
}

TEST(Heat2d, WithoutAVelocityTheEnergyColumnsAreEmptyAndTheLogSaysWhy) {
  // heat_2d declares no velocity (<sph velocity>): kinetic_energy and max_speed are empty cells,
  // the volume column sums the measure V, and run.log states the reason.
  time::RunOptions options;
  options.output_directory = scratch_folder("heat_2d_no_velocity");
  auto simulation = make_simulation(
      {source_path("xml_cases/heat_2d.xml"), {}, {{"dx", "0.04"}, {"frames", "2"}}}, options);
  ASSERT_TRUE(simulation);
  ASSERT_EQ(simulation->run().status, time::RunStatus::Finished);
  const std::string folder = simulation->output().directory();
  std::istringstream table(read_text_file(folder + "/diagnostics.csv"));
  std::string header, row;
  ASSERT_TRUE(std::getline(table, header));
  ASSERT_EQ(header.rfind("t,step,dt,particles,volume,kinetic_energy,max_speed", 0), 0u) << header;
  int rows = 0;
  while (std::getline(table, row)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream cut(row);
    for (std::string cell; std::getline(cut, cell, ',');) cells.push_back(cell);
    ASSERT_GE(cells.size(), 7u) << row;
    EXPECT_FALSE(cells[4].empty()) << "volume: " << row;
    EXPECT_TRUE(cells[5].empty()) << "kinetic_energy: " << row;
    EXPECT_TRUE(cells[6].empty()) << "max_speed: " << row;
    // The volume is the sum of the measure V over the particles.
    const ParticleStore& store = simulation->store();
    const double* area = store.component(simulation->field("V"), 0);
    double total = 0;
    for (std::size_t i = 0; i < store.set_end(0); ++i) total += area[i];
    EXPECT_NEAR(std::stod(cells[4]), total, 1e-12 * total) << row;
  }
  EXPECT_EQ(rows, 3);
  const std::string log = read_text_file(folder + "/run.log");
  EXPECT_NE(log.find("column kinetic_energy is empty: the case names no velocity field"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("column max_speed is empty"), std::string::npos);
}

TEST(Heat2d, GaussianSpotMatchesTheExactSolutionBetterUnderRefinement) {
  const HeatError coarse = heat_error(0.04), middle = heat_error(0.02), fine = heat_error(0.01);
  std::printf("heat_2d max error: dx=0.04 %.3e, 0.02 %.3e, 0.01 %.3e; L1: %.3e %.3e %.3e\n",
              coarse.max_error, middle.max_error, fine.max_error, coarse.l1_error, middle.l1_error,
              fine.l1_error);
  // At least first order in dx at fixed h/dx: each halving at least halves both errors. (The
  // h^2 smoothing error and the O(dt) = O(dx^2) time error fall by 4; the lattice's fixed
  // relative bias of the laplace sum does not fall, which is why the rate drops below 2.)
  EXPECT_LT(middle.max_error, coarse.max_error / 2);
  EXPECT_LT(fine.max_error, middle.max_error / 2);
  EXPECT_LT(middle.l1_error, coarse.l1_error / 2);
  EXPECT_LT(fine.l1_error, middle.l1_error / 2);
  // And the finest error is small next to the spot's peak at t_end (s0^2 / s^2 = 1 / 2.25).
  EXPECT_LT(fine.max_error, 0.01 * (1 / 2.25));
}

}  // namespace
}  // namespace seiche::test
