// The neighbour skin: after random moves and radius changes, within the skin and beyond it, the
// refined lists and the followed ghosts must equal what a fresh GhostBoundary::rebuild +
// NeighbourSearch::build gives for the same real particles: the same ghosts in the same order
// with every field bitwise equal, and the same rows in the same order. In 1D, 2D and 3D, open,
// periodic, mirrored (Mirror axes and Box walls) and with an ellipse wall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "seiche/core/polygon_rings.hpp"
#include "seiche/particles/boundary.hpp"
#include "seiche/particles/neighbour_search.hpp"

namespace seiche {
namespace {

enum class Walls { Open, Periodic, MirrorAxes, BoxWall, PeriodicAndMirror, Ellipse, Polygon };

struct SkinCase {
  std::string name;
  int dimension;
  Walls walls;
};

void PrintTo(const SkinCase& c, std::ostream* out) { *out << c.name; }

constexpr double kEllipseCentre[2] = {0.5, 0.5}, kEllipseAxes[2] = {0.45, 0.3};

bool inside_ellipse(const double* x) {
  const double u = (x[0] - kEllipseCentre[0]) / kEllipseAxes[0];
  const double v = (x[1] - kEllipseCentre[1]) / kEllipseAxes[1];
  return u * u + v * v < 1.0;
}

/// A shoreline with a spit of land thinner than a radius from the top and an island near the
/// bottom shore (docs/particles.md, "Polygon walls").
Boundary polygon_lake() {
  Boundary wall;
  wall.kind = Boundary::Kind::Wall;
  wall.shape.kind = Shape::Kind::Polygon;
  wall.shape.vertices = {{0.05, 0.05}, {0.95, 0.05}, {0.95, 0.95}, {0.53, 0.95},
                         {0.51, 0.4},  {0.49, 0.4},  {0.47, 0.95}, {0.05, 0.95}};
  wall.shape.holes = {{{0.2, 0.1}, {0.3, 0.1}, {0.3, 0.2}, {0.2, 0.2}}};
  return wall;
}

bool inside_polygon_lake(const double* x) {
  const Boundary lake = polygon_lake();
  bool water = polygon_rings::inside_ring(lake.shape.vertices, {x[0], x[1]});
  for (const auto& hole : lake.shape.holes) water = water && !polygon_rings::inside_ring(hole, {x[0], x[1]});
  return water;
}

std::vector<Boundary> boundaries_for(const SkinCase& c) {
  std::vector<Boundary> boundaries;
  const auto axis_rule = [&](Boundary::Kind kind, int axis) {
    Boundary boundary;
    boundary.kind = kind;
    boundary.axis = axis;
    boundaries.push_back(boundary);
  };
  switch (c.walls) {
    case Walls::Open:
      break;
    case Walls::Periodic:
      for (int a = 0; a < c.dimension; ++a) axis_rule(Boundary::Kind::Periodic, a);
      break;
    case Walls::MirrorAxes:
      for (int a = 0; a < c.dimension; ++a) axis_rule(Boundary::Kind::Mirror, a);
      break;
    case Walls::PeriodicAndMirror:
      for (int a = 0; a + 1 < c.dimension; ++a) axis_rule(Boundary::Kind::Periodic, a);
      axis_rule(Boundary::Kind::Mirror, c.dimension - 1);
      break;
    case Walls::BoxWall: {
      Boundary wall;
      wall.kind = Boundary::Kind::Wall;
      wall.shape.kind = Shape::Kind::Box;
      wall.shape.lower = {0, 0, 0};
      wall.shape.upper = {1, 1, 1};
      boundaries.push_back(wall);
      break;
    }
    case Walls::Polygon:
      boundaries.push_back(polygon_lake());
      break;
    case Walls::Ellipse: {
      Boundary wall;
      wall.kind = Boundary::Kind::Wall;
      wall.shape.kind = Shape::Kind::Ellipse;
      wall.shape.centre = {kEllipseCentre[0], kEllipseCentre[1], 0};
      wall.shape.semi_axes = {kEllipseAxes[0], kEllipseAxes[1], 0};
      boundaries.push_back(wall);
      break;
    }
  }
  return boundaries;
}

/// The particle count for a few tens of neighbours per particle, and the matching radius.
std::size_t count_for(int dimension) { return dimension == 1 ? 400 : dimension == 2 ? 900 : 1000; }
double radius_for(int dimension, std::size_t count) {
  const double neighbours = 20.0;
  if (dimension == 1) return neighbours / (2.0 * count);
  if (dimension == 2) return std::sqrt(neighbours / (M_PI * count));
  return std::cbrt(neighbours / (4.0 / 3.0 * M_PI * count));
}

/// A store with random particles in the unit box (inside the ellipse for that case), a
/// variable radius R, a scalar b and a vector v (to see that ghosts carry every field).
struct SkinStore {
  ParticleStore store;
  FieldId radius, depth, velocity;
  SkinStore(const SkinCase& c, unsigned seed) : store(c.dimension) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const std::size_t count = count_for(c.dimension);
    std::vector<double> positions;
    while (positions.size() < count * c.dimension) {
      double x[3] = {unit(random), unit(random), unit(random)};
      if (c.walls == Walls::Ellipse && !inside_ellipse(x)) continue;
      if (c.walls == Walls::Polygon && !inside_polygon_lake(x)) continue;
      positions.insert(positions.end(), x, x + c.dimension);
    }
    store.add_set("fluid");
    store.append_particles(0, count, positions.data());
    radius = store.add_field("R", FieldType::Scalar);
    depth = store.add_field("b", FieldType::Scalar);
    velocity = store.add_field("v", FieldType::Vector);
    const double base = radius_for(c.dimension, count);
    for (std::size_t k = 0; k < count; ++k) {
      store.component(radius, 0)[k] = base * (0.6 + 0.8 * unit(random));
      store.component(depth, 0)[k] = 1.0 + unit(random);
      for (int a = 0; a < c.dimension; ++a)
        store.component(velocity, a)[k] = unit(random) - 0.5;
    }
  }
};

/// Moves every real particle by up to `step` per axis and scales its radius by a factor in
/// [1 - shrink, 1 + grow]; then, if `confine`, confines them as the integrator does (which wraps
/// periodic positions: a displacement of a whole period, which always needs a rebuild).
void perturb(ParticleStore& store, FieldId radius, FieldId velocity, const GhostBoundary& walls,
             double step, double shrink, double grow, bool confine, std::mt19937& random) {
  std::uniform_real_distribution<double> move(-step, step), scale(1.0 - shrink, 1.0 + grow);
  for (std::size_t k = 0; k < store.real_count(); ++k) {
    for (int a = 0; a < store.dimension(); ++a)
      store.component(store.position(), a)[k] += move(random);
    store.component(radius, 0)[k] *= scale(random);
  }
  if (confine) walls.confine(store, velocity);
}

/// Every field of every particle (real and ghost), ids and sizes bitwise equal.
void expect_same_store(const ParticleStore& actual, const ParticleStore& expected) {
  ASSERT_EQ(actual.real_count(), expected.real_count());
  ASSERT_EQ(actual.size(), expected.size()) << "ghost count";
  ASSERT_EQ(actual.field_count(), expected.field_count());
  const std::size_t n = actual.size();
  EXPECT_EQ(0, std::memcmp(actual.ids(), expected.ids(), n * sizeof(std::uint64_t))) << "ids";
  for (FieldId f = 0; f < actual.field_count(); ++f)
    for (int c = 0; c < actual.component_count(f); ++c)
      EXPECT_EQ(0, std::memcmp(actual.component(f, c), expected.component(f, c),
                               n * sizeof(double)))
          << "field " << actual.field_name(f) << "[" << c << "]";
}

void expect_same_list(const NeighbourList& actual, const NeighbourList& expected) {
  ASSERT_EQ(actual.offsets, expected.offsets);
  ASSERT_EQ(actual.neighbours, expected.neighbours);
}

/// Runs the skin path and a fresh build side by side over a series of perturbations.
class SkinFixture {
 public:
  explicit SkinFixture(const SkinCase& c, unsigned seed = 7)
      : case_(c),
        data_(c, seed),
        walls_(boundaries_for(c), c.dimension, kLower, kUpper),
        search_(c.dimension),
        random_(seed + 1) {
    search_.set_domain(kLower, kUpper);
    search_.set_threads(2);
    search_.set_pair_filter(walls_.pair_filter());
  }

  ParticleStore& store() { return data_.store; }
  FieldId radius() const { return data_.radius; }
  const NeighbourSearch& search() const { return search_; }
  const GhostBoundary& walls() const { return walls_; }

  void build() {
    const double skin = search_.skin_width(store(), radius());
    ASSERT_GT(skin, 0.0);
    walls_.rebuild(store(), radius(), 0.0, skin);
    search_.build_candidates(store(), radius(), walls_.candidate_points(), skin);
  }
  bool follow() { return walls_.follow(store(), radius()); }
  /// GhostBoundary::follow then NeighbourSearch::refine; true when both succeed.
  bool refine(GhostBoundary::Fill fill = GhostBoundary::Fill::EveryField) {
    if (!walls_.follow(store(), radius(), 0.0, fill)) return false;
    return search_.refine(store(), radius(), walls_.candidate_points());
  }
  /// What the executor does before a pair stage: the ghosts' fields other than positions and
  /// radii refreshed from their sources.
  void refresh_all_but_position_and_radius() {
    std::vector<FieldId> fields;
    for (FieldId f = 0; f < store().field_count(); ++f)
      if (f != store().position() && f != radius()) fields.push_back(f);
    walls_.refresh(store(), fields);
  }
  void perturb(double step_in_skins, double shrink, double grow, bool confine = true) {
    const double skin = search_.skin_width(store(), radius());
    seiche::perturb(store(), radius(), data_.velocity, walls_, step_in_skins * skin, shrink, grow,
                    confine, random_);
  }
  /// The skin path's ghosts and list must equal a fresh rebuild's (margin 0, no candidates).
  void expect_equals_fresh_build() {
    ParticleStore fresh = store();
    GhostBoundary walls(boundaries_for(case_), case_.dimension, kLower, kUpper);
    walls.rebuild(fresh, radius());
    NeighbourSearch search(case_.dimension);
    search.set_domain(kLower, kUpper);
    search.set_threads(1);
    search.set_pair_filter(walls.pair_filter());
    search.build(fresh, radius());
    expect_same_store(store(), fresh);
    expect_same_list(search_.list(), search.list());
    EXPECT_GT(search.list().pair_count(), store().real_count());  // not trivially empty
  }

  static constexpr double kLower[3] = {0, 0, 0}, kUpper[3] = {1, 1, 1};

 private:
  SkinCase case_;
  SkinStore data_;
  GhostBoundary walls_;
  NeighbourSearch search_;
  std::mt19937 random_;
};

class NeighbourSkinCases : public testing::TestWithParam<SkinCase> {};

TEST_P(NeighbourSkinCases, BuildWithCandidatesEqualsAFreshBuild) {
  SkinFixture run(GetParam());
  run.build();
  run.expect_equals_fresh_build();
  if (GetParam().walls != Walls::Open) {
    EXPECT_GT(run.walls().ghost_count(), 0u);
    EXPECT_GT(run.walls().candidate_count(), run.walls().ghost_count());
  }
  EXPECT_GT(run.search().candidates().pair_count(), run.search().list().pair_count());
}

TEST_P(NeighbourSkinCases, RefinedListsAndGhostsEqualAFreshBuildWithinTheSkin) {
  SkinFixture run(GetParam());
  run.build();
  // Five moves of at most 0.02 skins per axis and radius changes of +-0.2 %: together well
  // inside the criterion (even for ellipse images, which move up to a few times as far as
  // their sources near the strongly curved ends), so every refinement must succeed. Periodic
  // wraps are left out here (a wrap always needs a rebuild).
  const bool wraps = GetParam().walls == Walls::Periodic ||
                     GetParam().walls == Walls::PeriodicAndMirror;
  for (int step = 0; step < 5; ++step) {
    run.perturb(0.02, 0.002, 0.002, !wraps);
    ASSERT_TRUE(run.refine()) << "step " << step;
    run.expect_equals_fresh_build();
  }
}

TEST_P(NeighbourSkinCases, FollowFillingPositionsAndRadiiThenTheOtherFieldsEqualsAFreshBuild) {
  // The executor's path: follow fills the ghosts' positions and radii (all the search reads),
  // the pair stages refresh the rest. Positions and radii come from follow alone here.
  SkinFixture run(GetParam());
  run.build();
  const bool wraps = GetParam().walls == Walls::Periodic ||
                     GetParam().walls == Walls::PeriodicAndMirror;
  for (int step = 0; step < 3; ++step) {
    run.perturb(0.02, 0.002, 0.002, !wraps);
    ASSERT_TRUE(run.refine(GhostBoundary::Fill::PositionAndRadius)) << "step " << step;
    run.refresh_all_but_position_and_radius();
    run.expect_equals_fresh_build();
  }
}

TEST_P(NeighbourSkinCases, MovesBeyondTheSkinAreRefusedAndARebuildEqualsAFreshBuild) {
  SkinFixture run(GetParam());
  run.build();
  run.perturb(1.5, 0.0, 0.0);  // every axis up to 1.5 skins: the largest move exceeds the skin
  EXPECT_FALSE(run.refine());
  run.build();
  run.expect_equals_fresh_build();
}

TEST_P(NeighbourSkinCases, RadiusGrowthBeyondTheSkinIsRefused) {
  SkinFixture run(GetParam());
  run.build();
  // Grow every radius by 30 %: more than the skin (10 % of the largest radius).
  for (std::size_t k = 0; k < run.store().real_count(); ++k)
    run.store().component(run.radius(), 0)[k] *= 1.3;
  EXPECT_FALSE(run.refine());
  run.build();
  run.expect_equals_fresh_build();
}

TEST_P(NeighbourSkinCases, RepeatedRefineOrRebuildAlwaysEqualsAFreshBuild) {
  // A long random walk with moves of 0 to 0.3 skins and radius changes of -3 % to +4 %:
  // sometimes within the skin, sometimes not; either way the result must be a fresh build's.
  SkinFixture run(GetParam(), 11);
  run.build();
  std::mt19937 random(3);
  std::uniform_real_distribution<double> size(0.0, 0.3);
  int refined = 0, rebuilt = 0;
  for (int step = 0; step < 16; ++step) {
    run.perturb(size(random), 0.03, 0.04);
    if (run.refine()) {
      ++refined;
    } else {
      ++rebuilt;
      run.build();
    }
    run.expect_equals_fresh_build();
  }
  EXPECT_GT(refined, 0);
  EXPECT_GT(rebuilt, 0);
}

std::vector<SkinCase> every_skin_case() {
  std::vector<SkinCase> cases;
  for (int d = 1; d <= 3; ++d) {
    const std::string D = std::to_string(d) + "d";
    cases.push_back({"open_" + D, d, Walls::Open});
    cases.push_back({"periodic_" + D, d, Walls::Periodic});
    cases.push_back({"mirror_axes_" + D, d, Walls::MirrorAxes});
    cases.push_back({"box_wall_" + D, d, Walls::BoxWall});
    if (d >= 2) cases.push_back({"periodic_and_mirror_" + D, d, Walls::PeriodicAndMirror});
  }
  cases.push_back({"ellipse_2d", 2, Walls::Ellipse});
  cases.push_back({"polygon_with_hole_2d", 2, Walls::Polygon});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Boundaries, NeighbourSkinCases, testing::ValuesIn(every_skin_case()),
                         [](const testing::TestParamInfo<SkinCase>& info) {
                           return info.param.name;
                         });

// --- what invalidates the candidates -----------------------------------------------------------

TEST(NeighbourSkin, RefineFailsWhenTheNumberOfParticlesChanged) {
  const SkinCase c{"box", 2, Walls::BoxWall};
  SkinFixture run(c);
  run.build();
  const double point[2] = {0.5, 0.5};
  run.store().append_particles(0, 1, point);
  EXPECT_FALSE(run.refine());
}

TEST(NeighbourSkin, RefineFailsWhenAPositionIsNotFinite) {
  const SkinCase c{"open", 2, Walls::Open};
  SkinFixture run(c);
  run.build();
  run.store().component(run.store().position(), 0)[3] = std::nan("");
  EXPECT_FALSE(run.refine());
}

TEST(NeighbourSkin, AParticleMovingIntoWallRangeWithoutACandidateImageFailsTheFollow) {
  // One particle far from the walls jumps next to a wall: its image is due but was never a
  // candidate, so follow must refuse (a refinement would miss the image's pairs).
  const SkinCase c{"box", 2, Walls::BoxWall};
  SkinFixture run(c);
  run.build();
  double* x = run.store().component(run.store().position(), 0);
  double* y = run.store().component(run.store().position(), 1);
  std::size_t far = run.store().real_count();
  for (std::size_t k = 0; k < run.store().real_count() && far == run.store().real_count(); ++k)
    if (std::abs(x[k] - 0.5) < 0.1 && std::abs(y[k] - 0.5) < 0.1) far = k;
  ASSERT_LT(far, run.store().real_count());
  x[far] = 1e-4;
  EXPECT_FALSE(run.follow());
}

TEST(NeighbourSkin, UnchangedStoreRefinesToTheSameList) {
  const SkinCase c{"ellipse", 2, Walls::Ellipse};
  SkinFixture run(c);
  run.build();
  const NeighbourList built = run.search().list();
  ASSERT_TRUE(run.refine());
  expect_same_list(run.search().list(), built);
}

}  // namespace
}  // namespace seiche
