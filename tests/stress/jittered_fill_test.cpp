// Pins what the jittered lake at rest needs of the fill (docs/stability.md, "Jittered lake at
// rest"): a lattice fill jittered by 25 % of dx must still put every particle inside the shape
// it fills, here an ellipse that is also the wall (tests/stress/cases/jittered_ellipse_fill.xml).
// Frame 0 is the fill as placed, before any step could confine it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "stress_support.hpp"

namespace {

using namespace seiche::stress_test;

// A jitter that may leave the shape puts 7 of the 1104 particles outside the wall (up to 0.8 % of
// the semi-axes beyond it); src/particles/lattice.cpp keeps every jittered point inside its shape.
TEST(JitteredFill, EveryParticleStartsInsideTheShapeItFills) {
  const std::string path =
      std::string(SEICHE_SOURCE_DIR) + "/tests/stress/cases/jittered_ellipse_fill.xml";
  const RunResult& run = run_once(path, {}, "jittered_fill");
  ASSERT_EQ(run.exit_code, 0) << run.errors;
  const Frame fill = seiche::swe_test::read_frame(run.folder, "jittered_ellipse_fill", 0);
  ASSERT_GT(fill.size(), 1000u);
  std::size_t outside = 0;
  double farthest = 0;
  for (const auto& p : fill.position) {
    const double radius = std::hypot(p[0] / 700, p[1] / 1250);
    if (radius > 1) ++outside;
    farthest = std::max(farthest, radius);
  }
  EXPECT_EQ(outside, 0u) << "of " << fill.size() << "; largest (x/a)^2 + (y/c)^2 root "
                         << farthest;
}

}  // namespace
