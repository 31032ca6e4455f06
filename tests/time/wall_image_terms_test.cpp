// The wall-image terms of pair sums (docs/expressions.md, "Wall images"): image_j,
// image_offset_j and own_image_ij, summed over each particle's neighbours by a small case, equal
// what the test computes from the documented image rules (docs/particles.md, "Ghost particles")
// by brute force: a box (faces and corner double images), a periodic axis with mirror faces
// (pure periodic copies, and periodic copies that are then reflected) and an ellipse.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "case_runner.hpp"

namespace seiche::test {
namespace {

/// A point of the brute-force image set: a real particle or an image of one.
struct Point {
  double x[2];
  std::size_t source;
  bool reflected = false;
  double offset[2] = {0, 0};  ///< x - (x_source + periodic translation), reflected images only
};

/// The per-particle sums the case computes (fields of the same names).
struct Sums {
  double neighbours = 0, images = 0, offset_x = 0, offset_y = 0, own = 0, own_distance = 0,
         weighted = 0, periodic_copies = 0;
};

/// The case: particles of spacing 1 in [0, 6] x [0, 6] (jittered), a support radius that varies
/// with position, `boundaries`, and one initial group of pair sums of the image terms.
std::string image_case(const std::string& shape, const std::string& boundaries,
                       const std::string& domain) {
  return R"(<?xml version="1.0"?>
<case dimension="2">
  <parameters>
    <parameter name="dx">1</parameter>
  </parameters>
  )" + domain + R"(
  <sph kernel="wendland_c2" radius="R" volume="V"/>
  <fields>
    <field name="R"/> <field name="V"/> <field name="home_x"/> <field name="home_y"/>
    <field name="neighbours"/> <field name="images"/> <field name="offset" type="vector"/>
    <field name="own"/> <field name="own_distance"/> <field name="weighted"/>
    <field name="periodic_copies"/> <field name="offset_mismatch"/> <field name="flag_mismatch"/>
  </fields>
  <particles name="p" spacing="dx" jitter="0.2">
    )" + shape + R"(
    <initial field="V">dx^2</initial>
    <initial field="R">1.8 + 0.1*x.x</initial>
    <initial field="home_x">x.x</initial>
    <initial field="home_y">x.y</initial>
  </particles>
  <boundaries>)" + boundaries + R"(</boundaries>
  <initialise>
    <group name="images">
      <equation field="neighbours">sum(1)</equation>
      <equation field="images">sum(image_j)</equation>
      <equation field="offset">sum(image_offset_j)</equation>
      <equation field="own">sum(own_image_ij)</equation>
      <equation field="own_distance">sum(own_image_ij*norm(r_ij))</equation>
      <equation field="weighted">sum(image_j*(x_j.x + 3*x_j.y) + dot(image_offset_j, vec(x_j.y, 2*x_j.x)))</equation>
      <equation field="periodic_copies">sum((image_j == 0)*(x_j.x != home_x_j || x_j.y != home_y_j))</equation>
    </group>
  </initialise>
  <integrator scheme="symplectic_euler" end_time="1">
    <time_step>1</time_step>
  </integrator>
  <output frames="1" fields="R"/>
</case>
)";
}

/// Without periodic axes, a wall image's offset is x - x_source as two stored doubles; with
/// home_x = x.x copied into the images, that is x_j - home_j exactly, pair by pair.
std::string with_home_identities(std::string text) {
  const std::string anchor = "    </group>\n  </initialise>";
  text.replace(text.find(anchor), 0,
               "      <equation field=\"offset_mismatch\">sum(abs(image_offset_j.x - (x_j.x - home_x_j)) + "
               "abs(image_offset_j.y - (x_j.y - home_y_j)))</equation>\n"
               "      <equation field=\"flag_mismatch\">sum(abs(image_j - (x_j.x != home_x_j || x_j.y != home_y_j)) + "
               "abs(own_image_ij - (image_j*((x_i.x - home_x_j)^2 + (x_i.y - home_y_j)^2 == 0))))</equation>\n");
  return text;
}

struct InitialisedCase {
  std::unique_ptr<time::Simulation> simulation;
  std::vector<Sums> sums;  ///< per real particle, store order
  std::vector<std::array<double, 2>> position;
  std::vector<double> radius;
};

InitialisedCase run_initialisation(const std::string& name, const std::string& text) {
  InitialisedCase run;
  run.simulation = make_simulation_from_text("wall_image_terms_" + name, text);
  if (!run.simulation) return run;
  const ParticleStore& store = run.simulation->store();
  const auto field = [&](const char* field_name, int c = 0) {
    return store.component(run.simulation->field(field_name), c);
  };
  for (std::size_t k = 0; k < store.real_count(); ++k) {
    Sums s;
    s.neighbours = field("neighbours")[k];
    s.images = field("images")[k];
    s.offset_x = field("offset", 0)[k];
    s.offset_y = field("offset", 1)[k];
    s.own = field("own")[k];
    s.own_distance = field("own_distance")[k];
    s.weighted = field("weighted")[k];
    s.periodic_copies = field("periodic_copies")[k];
    run.sums.push_back(s);
    run.position.push_back({field("x", 0)[k], field("x", 1)[k]});
    run.radius.push_back(field("R")[k]);
  }
  return run;
}

double largest(const std::vector<double>& values) {
  double m = 0;
  for (double v : values) m = std::max(m, v);
  return m;
}

/// Rule 1 of the image rules: a point within Rmax of a face of periodic axis `axis` is copied
/// one period across.
void periodic_copies(std::vector<Point>& points, int axis, double lower, double upper, double reach) {
  const std::size_t existing = points.size();
  for (std::size_t p = 0; p < existing; ++p) {
    for (const double shift : {upper - lower, lower - upper}) {
      const double c = points[p].x[axis];
      const bool near = shift > 0 ? c - lower < reach : upper - c < reach;
      if (!near) continue;
      Point copy = points[p];
      copy.x[axis] += shift;
      points.push_back(copy);
    }
  }
}

/// Rule 2: the mirror planes of one axis act on every point made so far.
void mirror_images(std::vector<Point>& points, int axis, double lower, double upper, double reach) {
  const std::size_t existing = points.size();
  for (std::size_t p = 0; p < existing; ++p) {
    for (const auto& [plane, inward] : {std::pair{lower, 1.0}, std::pair{upper, -1.0}}) {
      const double inside = (points[p].x[axis] - plane) * inward;
      if (!(inside >= 0.0 && inside < reach)) continue;
      Point image = points[p];
      const double before = image.x[axis];
      image.x[axis] = 2.0 * plane - before;
      image.offset[axis] += image.x[axis] - before;  // reflections only: T drops out
      image.reflected = true;
      points.push_back(image);
    }
  }
}

/// The closest point of the ellipse (x/a)^2 + (y/b)^2 = 1 to `p`, by the angle t of
/// (a cos t, b sin t): a scan of 20000 angles, then bisection on the derivative of the squared
/// distance (an independent route from Eberly's method in the solver).
std::array<double, 2> closest_on_ellipse(const double* p, double a, double b) {
  const auto derivative = [&](double t) {
    const double ex = a * std::cos(t), ey = b * std::sin(t);
    return (ex - p[0]) * (-a * std::sin(t)) + (ey - p[1]) * (b * std::cos(t));
  };
  const auto distance2 = [&](double t) {
    return std::pow(a * std::cos(t) - p[0], 2) + std::pow(b * std::sin(t) - p[1], 2);
  };
  const int samples = 20000;
  double best = 0;
  for (int k = 0; k < samples; ++k) {
    const double t = 2 * std::numbers::pi * k / samples;
    if (distance2(t) < distance2(best)) best = t;
  }
  const double step = 2 * std::numbers::pi / samples;
  double lo = best - step, hi = best + step;
  if (derivative(lo) > 0) std::swap(lo, hi);  // derivative < 0 at lo, > 0 at hi
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (derivative(mid) < 0 ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  return {a * std::cos(t), b * std::sin(t)};
}

/// Rule 3: a real particle inside the ellipse within Rmax of it gets its mirror image across
/// the tangent at the closest point.
void ellipse_images(std::vector<Point>& points, std::size_t real, double a, double b, double reach) {
  for (std::size_t p = 0; p < real; ++p) {
    const double* x = points[p].x;
    if ((x[0] / a) * (x[0] / a) + (x[1] / b) * (x[1] / b) >= 1.0) continue;
    const auto q = closest_on_ellipse(x, a, b);
    const double distance = std::hypot(x[0] - q[0], x[1] - q[1]);
    if (!(distance < reach)) continue;
    double n[2] = {q[0] / (a * a), q[1] / (b * b)};  // outward normal
    const double length = std::hypot(n[0], n[1]);
    n[0] /= length;
    n[1] /= length;
    const double d = (x[0] - q[0]) * n[0] + (x[1] - q[1]) * n[1];
    Point image = points[p];
    for (int c = 0; c < 2; ++c) {
      image.x[c] = x[c] - 2 * d * n[c];
      image.offset[c] = image.x[c] - x[c];
    }
    image.reflected = true;
    points.push_back(image);
  }
}

/// The sums over the rows of the neighbour-list rule |x_i - x_j|^2 < max(R_i, R_j)^2.
std::vector<Sums> brute_force_sums(const std::vector<Point>& points, const std::vector<double>& radius) {
  std::vector<Sums> sums(radius.size());
  for (std::size_t i = 0; i < radius.size(); ++i) {
    for (const Point& j : points) {
      const double dx = points[i].x[0] - j.x[0], dy = points[i].x[1] - j.x[1];
      const double reach = std::max(radius[i], radius[j.source]);
      if (!(dx * dx + dy * dy < reach * reach)) continue;
      Sums& s = sums[i];
      s.neighbours += 1;
      const bool periodic_copy = !j.reflected && (j.x[0] != points[j.source].x[0] || j.x[1] != points[j.source].x[1]);
      s.periodic_copies += periodic_copy ? 1 : 0;
      if (!j.reflected) continue;
      s.images += 1;
      s.offset_x += j.offset[0];
      s.offset_y += j.offset[1];
      s.weighted += (j.x[0] + 3 * j.x[1]) + j.offset[0] * j.x[1] + j.offset[1] * 2 * j.x[0];
      if (j.source == i) {
        s.own += 1;
        s.own_distance += std::sqrt(dx * dx + dy * dy);
      }
    }
  }
  return sums;
}

std::vector<Point> real_points(const InitialisedCase& run) {
  std::vector<Point> points;
  for (std::size_t k = 0; k < run.position.size(); ++k) points.push_back({{run.position[k][0], run.position[k][1]}, k});
  return points;
}

/// Compares per particle; returns the totals of the brute force (to show the test is not vacuous).
Sums expect_sums_equal(const InitialisedCase& run, const std::vector<Sums>& expected) {
  Sums total;
  EXPECT_EQ(run.sums.size(), expected.size());
  for (std::size_t k = 0; k < std::min(run.sums.size(), expected.size()); ++k) {
    const Sums& got = run.sums[k];
    const Sums& want = expected[k];
    const double tolerance = 1e-11;
    EXPECT_EQ(got.neighbours, want.neighbours) << "particle " << k;
    EXPECT_EQ(got.images, want.images) << "particle " << k;
    EXPECT_EQ(got.own, want.own) << "particle " << k;
    EXPECT_EQ(got.periodic_copies, want.periodic_copies) << "particle " << k;
    EXPECT_NEAR(got.offset_x, want.offset_x, tolerance) << "particle " << k;
    EXPECT_NEAR(got.offset_y, want.offset_y, tolerance) << "particle " << k;
    EXPECT_NEAR(got.own_distance, want.own_distance, tolerance) << "particle " << k;
    EXPECT_NEAR(got.weighted, want.weighted, 1e-10) << "particle " << k;
    total.images += want.images;
    total.own += want.own;
    total.periodic_copies += want.periodic_copies;
  }
  return total;
}

/// Counts, over the particles, those with `own` images in their neighbourhood.
int particles_with_own_images(const std::vector<Sums>& sums, double own) {
  int count = 0;
  for (const Sums& s : sums) count += s.own == own ? 1 : 0;
  return count;
}

double field_sum(const InitialisedCase& run, const char* name) {
  const ParticleStore& store = run.simulation->store();
  const double* values = store.component(run.simulation->field(name), 0);
  double total = 0;
  for (std::size_t k = 0; k < store.real_count(); ++k) total += values[k];
  return total;
}

TEST(WallImageTerms, BoxFacesAndCornerDoubleImagesMatchTheImageRules) {
  const std::string text = with_home_identities(image_case(
      R"(<box lower="0, 0" upper="6, 6"/>)", R"(<wall> <box lower="0, 0" upper="6, 6"/> </wall>)",
      R"(<domain lower="-3, -3" upper="9, 9"/>)"));
  const InitialisedCase run = run_initialisation("box", text);
  ASSERT_TRUE(run.simulation);
  std::vector<Point> points = real_points(run);
  const double reach = largest(run.radius);
  mirror_images(points, 0, 0.0, 6.0, reach);
  mirror_images(points, 1, 0.0, 6.0, reach);
  const Sums total = expect_sums_equal(run, brute_force_sums(points, run.radius));
  EXPECT_GT(total.images, 100);
  EXPECT_EQ(total.periodic_copies, 0);
  // Corner particles see their face images and their double image: three own images.
  EXPECT_GE(particles_with_own_images(run.sums, 3), 1);
  EXPECT_GE(particles_with_own_images(run.sums, 1), 4);
  EXPECT_EQ(field_sum(run, "offset_mismatch"), 0.0);
  EXPECT_EQ(field_sum(run, "flag_mismatch"), 0.0);
}

TEST(WallImageTerms, EllipseImagesMatchTheTangentReflection) {
  const std::string ellipse = R"(<ellipse centre="0, 0" semi_axes="5, 3.5"/>)";
  const std::string text = with_home_identities(image_case(
      ellipse, "<wall> " + ellipse + " </wall>", R"(<domain lower="-8, -8" upper="8, 8"/>)"));
  const InitialisedCase run = run_initialisation("ellipse", text);
  ASSERT_TRUE(run.simulation);
  std::vector<Point> points = real_points(run);
  const std::size_t real = points.size();
  ellipse_images(points, real, 5.0, 3.5, largest(run.radius));
  const Sums total = expect_sums_equal(run, brute_force_sums(points, run.radius));
  EXPECT_GT(total.images, 50);
  EXPECT_GT(total.own, 5);
  EXPECT_EQ(field_sum(run, "offset_mismatch"), 0.0);
  EXPECT_EQ(field_sum(run, "flag_mismatch"), 0.0);
}

TEST(WallImageTerms, PurePeriodicCopiesAreNoImagesAndReflectedCopiesAre) {
  const std::string text = image_case(R"(<box lower="0, 0" upper="6, 6"/>)",
                                      R"(<periodic axis="x"/> <mirror axis="y"/>)",
                                      R"(<domain lower="0, 0" upper="6, 6"/>)");
  const InitialisedCase run = run_initialisation("periodic", text);
  ASSERT_TRUE(run.simulation);
  std::vector<Point> points = real_points(run);
  const double reach = largest(run.radius);
  periodic_copies(points, 0, 0.0, 6.0, reach);
  const std::size_t before_mirrors = points.size();
  mirror_images(points, 1, 0.0, 6.0, reach);
  // Some images reflect a periodic copy: their offset excludes the period.
  bool reflected_copy = false;
  for (std::size_t p = before_mirrors; p < points.size(); ++p)
    reflected_copy = reflected_copy || std::abs(points[p].x[0] - points[points[p].source].x[0]) > 3;
  EXPECT_TRUE(reflected_copy);
  const Sums total = expect_sums_equal(run, brute_force_sums(points, run.radius));
  EXPECT_GT(total.periodic_copies, 20);
  EXPECT_GT(total.images, 20);
}

}  // namespace
}  // namespace seiche::test
