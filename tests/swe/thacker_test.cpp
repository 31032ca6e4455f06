// Moving shorelines in 2D (issue 5): xml_cases/thacker_2d.xml against Thacker's exact planar
// surface in a paraboloid (tests/support/exact_solutions.hpp, SWASHES parameters a = 1 m,
// h0 = 0.1 m, amplitude 0.5 m, bowl centre (2, 2)), over one period at the case's 8 frames.
//
// The shoreline of the exact solution is a circle of radius a about the lens centre
// c(t) = (2, 2) + amplitude (cos omega t, sin omega t). From the particles (weighted by their
// volumes, so that the thin shoreline particles count for the little water they carry):
// - the lens centre: the volume-weighted centroid of the water;
// - the shoreline radius implied by the volume distribution: the exact lens holds the volume
//   fraction 1 - (1 - r^2/a^2)^2 within r of its centre, half of it within r = a sqrt(1 - 1/sqrt 2),
//   so a_est = r_half / sqrt(1 - 1/sqrt 2), r_half the volume-weighted median distance from the
//   centroid;
// - the volume fraction outside the exact wet disc (0 for the exact solution).
// Reported at every frame; centre and radius errors asserted below a tenth of a, the volume
// outside the exact disc below 2 % (docs/validation.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "support/exact_solutions.hpp"
#include "swe_run.hpp"

namespace {

using namespace seiche;

struct ShorelineFigures {
  double centre_error = 0.0;  ///< |centroid - c(t)|, m
  double radius_error = 0.0;  ///< shoreline radius - a, m
  double volume_outside = 0.0;  ///< volume fraction outside the exact wet disc
  double dry_fraction = 0.0;  ///< share of particles below the wet threshold
  double mean_velocity_error = 0.0;  ///< |volume-weighted mean velocity - exact|, m/s
};

ShorelineFigures measure(const swe_test::Frame& frame,
                         const test_support::ThackerPlanarSolution& exact,
                         const test_support::ThackerPlanarSetup& setup) {
  const auto& depth = frame.scalar.at("b");
  const auto& volume = frame.scalar.at("V");
  const auto& velocity = frame.vector.at("v");
  const double wet_threshold = 0.01 * setup.depth_centre;
  double v_sum = 0, cx = 0, cy = 0, u = 0, w = 0;
  std::size_t dry = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (depth[i] < wet_threshold) {
      ++dry;
      continue;
    }
    v_sum += volume[i];
    cx += volume[i] * frame.position[i][0];
    cy += volume[i] * frame.position[i][1];
    u += volume[i] * velocity[i][0];
    w += volume[i] * velocity[i][1];
  }
  cx /= v_sum;
  cy /= v_sum;
  std::vector<std::pair<double, double>> distance_volume;
  for (std::size_t i = 0; i < frame.size(); ++i)
    distance_volume.emplace_back(
        std::hypot(frame.position[i][0] - cx, frame.position[i][1] - cy), volume[i]);
  std::sort(distance_volume.begin(), distance_volume.end());
  double total = 0;
  for (const auto& [distance, v] : distance_volume) total += v;
  double running = 0, half_radius = 0;
  for (const auto& [distance, v] : distance_volume) {
    running += v;
    if (running >= 0.5 * total) {
      half_radius = distance;
      break;
    }
  }
  const auto centre = exact.shoreline_centre(frame.time);
  const auto exact_velocity = exact.velocity(centre[0], centre[1], frame.time);
  ShorelineFigures figures;
  figures.centre_error = std::hypot(cx - centre[0], cy - centre[1]);
  figures.radius_error =
      half_radius / std::sqrt(1 - 1 / std::sqrt(2.0)) - exact.shoreline_radius();
  double outside = 0;
  for (std::size_t i = 0; i < frame.size(); ++i)
    if (std::hypot(frame.position[i][0] - centre[0], frame.position[i][1] - centre[1]) >
        exact.shoreline_radius())
      outside += volume[i];
  figures.volume_outside = outside / total;
  figures.dry_fraction = double(dry) / frame.size();
  figures.mean_velocity_error =
      std::hypot(u / v_sum - exact_velocity[0], w / v_sum - exact_velocity[1]);
  return figures;
}

std::vector<ShorelineFigures> run_thacker() {
  std::vector<ShorelineFigures> all;
  const swe_test::RunResult& run = swe_test::run_case_once("thacker_2d", {}, "thacker_2d");
  EXPECT_EQ(run.exit_code, 0) << run.errors;
  if (run.exit_code != 0) return all;
  const test_support::ThackerPlanarSetup setup{1.0, 0.1, 0.5, 2.0, 2.0, 9.81};
  const test_support::ThackerPlanarSolution exact(setup);
  const std::vector<double> times = swe_test::frame_times(run.folder, "thacker_2d");
  EXPECT_EQ(times.size(), 9u);
  EXPECT_NEAR(times.back(), exact.period(), 1e-9 * exact.period());
  for (std::size_t k = 1; k < times.size(); ++k) {
    const swe_test::Frame frame = swe_test::read_frame(run.folder, "thacker_2d", int(k));
    const ShorelineFigures figures = measure(frame, exact, setup);
    std::printf("thacker_2d t = %.4f s (%.3f T): centre error %.4f m, shoreline radius error "
                "%+.4f m, volume outside the exact shoreline %.2f %%, mean velocity error "
                "%.4f m/s, %.1f %% of particles below 1 %% of h0\n",
                frame.time, frame.time / exact.period(), figures.centre_error,
                figures.radius_error, 100 * figures.volume_outside, figures.mean_velocity_error,
                100 * figures.dry_fraction);
    all.push_back(figures);
  }
  return all;
}

const std::vector<ShorelineFigures>& thacker_figures() {
  static const std::vector<ShorelineFigures> figures = run_thacker();
  return figures;
}

TEST(SweThacker2d, ShorelineCentreAndRadiusWithinATenthOfTheRadiusOverOnePeriod) {
  const auto& figures = thacker_figures();
  ASSERT_EQ(figures.size(), 8u);
  for (std::size_t k = 0; k < figures.size(); ++k) {
    EXPECT_LT(figures[k].centre_error, 0.1) << "frame " << k + 1;
    EXPECT_LT(std::abs(figures[k].radius_error), 0.1) << "frame " << k + 1;
  }
}

TEST(SweThacker2d, VolumeOutsideTheExactShorelineBelowTwoPercentOverOnePeriod) {
  const auto& figures = thacker_figures();
  ASSERT_EQ(figures.size(), 8u);
  for (std::size_t k = 0; k < figures.size(); ++k)
    EXPECT_LT(figures[k].volume_outside, 0.02) << "frame " << k + 1;
}

}  // namespace
