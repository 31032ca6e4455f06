// stress_dam_break_error FOLDER CASE_STEM HL HR X0 L: the L1 error of the depth of the last
// frame in FOLDER/CASE_STEM.pvd against Stoker's exact solution (hr > 0) or Ritter's (hr = 0),
// over [0, L] (docs/numerics.md "Accuracy baselines"; tests/support/error_metrics.hpp). Prints
// "t L1 mean_error". Used by scripts/stability_sweep.sh; not a test.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "support/error_metrics.hpp"
#include "support/exact_solutions.hpp"
#include "swe_run.hpp"

int main(int argc, char** argv) {
  using namespace seiche;
  if (argc != 7) {
    std::fprintf(stderr, "usage: %s FOLDER CASE_STEM HL HR X0 L\n", argv[0]);
    return 2;
  }
  try {
    const swe_test::Frame frame = swe_test::read_frame(argv[1], argv[2]);
    test_support::DamBreakSetup setup;
    setup.depth_left = std::atof(argv[3]);
    setup.depth_right = std::atof(argv[4]);
    setup.dam_position = std::atof(argv[5]);
    const double length = std::atof(argv[6]);
    const auto x = frame.coordinate(0);
    const test_support::PiecewiseLinear depth(x, frame.scalar.at("b"));
    double error = 0;
    if (setup.depth_right > 0) {
      const test_support::StokerSolution exact(setup);
      const auto kinks = exact.kinks(frame.time);
      error = test_support::l1_error(depth, [&](double p) { return exact.depth(p, frame.time); },
                                     0, length, kinks);
    } else {
      const test_support::RitterSolution exact(setup);
      const auto kinks = exact.kinks(frame.time);
      error = test_support::l1_error(depth, [&](double p) { return exact.depth(p, frame.time); },
                                     0, length, kinks);
    }
    std::printf("%.9g %.6e %.6e\n", frame.time, error, error / length);
    return 0;
  } catch (const std::exception& failure) {
    std::fprintf(stderr, "stress_dam_break_error: %s\n", failure.what());
    return 1;
  }
}
