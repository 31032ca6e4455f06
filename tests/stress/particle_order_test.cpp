// The kernel-sum regularisation of the lake model (docs/validation.md, "Lake model"): the
// well-balanced free-surface difference -g grad(eta) feels no force from a disordered particle
// arrangement, so nothing keeps the particles ordered, and on an irregular lattice a slowly
// growing mode turns a lake at rest into cm/s currents. The term -beta g P(S) of the shipped
// lakes (the force of the potential (1/2) sum_i A_i (S_i - 1)^2 on the kernel sum S) restores
// order without disturbing a calibrated lake at rest.
//
// The test case is lake_square_flat.xml made periodic on both axes (no walls: only the interior
// scheme is on trial), 1 km x 1 km at dx = 50 m (400 particles), the lattice jittered by up to
// 25 % of dx, no wind, and a pseudo-random initial velocity of 1e-4 m/s per component. Over
// 25 h (the lake at rest's span) the test asserts:
// - with the shipped regularisation, the speed stays below 1e-3 m/s at every output time (the
//   lake-at-rest bound of docs/numerics.md) and ends below its initial 1.4e-4 m/s;
// - with it switched off (beta = 0), the same start grows past 1e-2 m/s: the instability the
//   term is there for, so that this test would notice the term stopping to work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "stress_support.hpp"
#include "swe_run.hpp"

namespace {

using namespace seiche;
using namespace seiche::stress_test;

const std::string& periodic_jittered_lake() {
  static const std::string path = write_case_copy(
      shipped_case("lake_square_flat"),
      {{"<domain lower=\"-100, -100\" upper=\"side + 100, side + 100\"/>",
        "<domain lower=\"0, 0\" upper=\"side, side\"/>"},
       {"<wall> <box lower=\"0, 0\" upper=\"side, side\"/> </wall>",
        "<periodic axis=\"x\"/> <periodic axis=\"y\"/>"},
       // The set's own initial values follow the model's: a small pseudo-random velocity.
       {"<particles name=\"water\" spacing=\"dx\">",
        "<particles name=\"water\" spacing=\"dx\" jitter=\"0.25\">\n"
        "    <initial field=\"v\">1e-4*vec(sin(id*12.9898 + 1.7), sin(id*78.233 + 0.3))</initial>"}},
      "lake_periodic_jittered.xml");
  return path;
}

/// Max speed at each output time of a 25 h run (from diagnostics.csv, one row per frame).
std::vector<double> max_speeds(const std::string& beta, const std::string& label) {
  const RunResult& run = run_once(
      periodic_jittered_lake(),
      {{"side", "1000"}, {"dx", "50"}, {"wx", "0"}, {"wy", "0"}, {"beta", beta}, {"frames", "10"}},
      label);
  EXPECT_EQ(run.exit_code, 0) << run.errors;
  if (run.exit_code != 0) return {};
  const swe_test::Table table =
      swe_test::read_table(run.folder + "/diagnostics.csv");
  const std::vector<double> time = table.column("t"), speed = table.column("max_speed");
  EXPECT_NEAR(time.back(), 25 * 3600.0, 1e-6);
  std::printf("beta = %s: max speed", beta.c_str());
  for (std::size_t k = 0; k < speed.size(); ++k) std::printf(" %.2e", speed[k]);
  std::printf(" m/s at t = 0, 2.5, ..., 25 h\n");
  return speed;
}

TEST(LakeParticleOrder, RegularisedJitteredLakeAtRestStaysBelowTheRestBound) {
  const std::vector<double> speed = max_speeds("3", "order_regularised");
  ASSERT_GE(speed.size(), 11u);
  for (std::size_t k = 1; k < speed.size(); ++k) EXPECT_LT(speed[k], 1e-3) << "frame " << k;
  EXPECT_LT(speed.back(), speed.front());
}

TEST(LakeParticleOrder, WithoutRegularisationTheDisorderGrowsIntoCurrents) {
  const std::vector<double> speed = max_speeds("0", "order_unregularised");
  ASSERT_GE(speed.size(), 11u);
  EXPECT_GT(*std::max_element(speed.begin() + 1, speed.end()), 1e-2);
}

}  // namespace
