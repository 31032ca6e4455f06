/// \brief The executor with the neighbour skin against the executor without it (skin 0, every
/// change a full rebuild): stages that write radii and positions, moves from outside
/// (positions_changed) and reordering give bitwise the same fields, ghosts and lists, while the
/// skin run refines most of the time; also with 2 threads against 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "exec/lattice.hpp"
#include "exec/plan_builder.hpp"
#include "seiche/exec/executor.hpp"

namespace seiche {
namespace {

using namespace test_support;

constexpr int kX = 0, kF = 1, kRadius = 2, kVelocity = 3, kOut = 4;
constexpr int kScaleSlot = 2;
const double kLower[2] = {0, 0}, kUpper[2] = {1, 1};
constexpr double kSpacing = 0.025;

Boundary ellipse_wall() {
  Boundary wall;
  wall.kind = Boundary::Kind::Wall;
  wall.shape.kind = Shape::Kind::Ellipse;
  wall.shape.centre = {0.5, 0.5, 0};
  wall.shape.semi_axes = {0.45, 0.3, 0};
  return wall;
}

plan::Plan skin_plan() {
  plan::Plan plan = plan_with_fields(2, {{"x", FieldType::Vector},
                                         {"f", FieldType::Scalar},
                                         {"R", FieldType::Scalar},
                                         {"v", FieldType::Vector},
                                         {"out", FieldType::Scalar}});
  plan.scalars = {"t", "dt", "s"};
  return plan;
}

/// out = sum_j f_j W(|x_i - x_j|, R_i).
plan::Stage kernel_sum_stage() {
  StageBuilder sum(plan::Stage::Kind::Pair, "out = sum(f_j W(R_i))");
  sum.set_radius_field(kRadius);
  const int r = sum.distance(2);
  sum.store(sum.mul(sum.load_j(kF), sum.kernel_value(r, sum.load(kRadius))), kOut);
  return sum.build();
}

/// One "step": R = s R, a kernel sum, x = x + dt v, a kernel sum.
plan::Program step_program() {
  plan::Program program;
  StageBuilder radius(plan::Stage::Kind::Pointwise, "R = s R");
  radius.store(radius.mul(radius.load(kRadius), radius.scalar(kScaleSlot)), kRadius);
  StageBuilder move(plan::Stage::Kind::Pointwise, "x = x + dt v");
  for (int c = 0; c < 2; ++c)
    move.store(move.add(move.load(kX, c), move.mul(move.scalar(1), move.load(kVelocity, c))), kX,
               c);
  program.stages = {radius.build(), kernel_sum_stage(), move.build(), kernel_sum_stage()};
  return program;
}

/// A jittered lattice inside the ellipse with random f and v.
ParticleStore lake_store() {
  ParticleStore store(2);
  store.add_set("water");
  const std::vector<double> lattice = lattice_positions(2, 40, kSpacing, 0.2, 5);
  std::vector<double> inside;
  for (std::size_t k = 0; k + 1 < lattice.size(); k += 2) {
    const double u = (lattice[k] - 0.5) / 0.45, v = (lattice[k + 1] - 0.5) / 0.3;
    if (u * u + v * v < 0.97) inside.insert(inside.end(), {lattice[k], lattice[k + 1]});
  }
  store.append_particles(0, inside.size() / 2, inside.data());
  return store;
}

/// One executor with its store and walls; `skin` <= 0 turns the skin off.
struct SkinRun {
  ParticleStore store = lake_store();
  GhostBoundary walls{{ellipse_wall()}, 2, kLower, kUpper};
  Executor executor;
  SkinRun(const plan::Plan& plan, double skin, int threads)
      : executor(plan, store, &walls, kLower, kUpper, threads) {
    executor.set_neighbour_skin(skin);
    std::mt19937 random(21);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t k = 0; k < store.real_count(); ++k) {
      store.component(executor.store_field(kRadius), 0)[k] = 2.5 * kSpacing * (0.8 + 0.4 * unit(random));
      store.component(executor.store_field(kF), 0)[k] = unit(random);
      for (int c = 0; c < 2; ++c)
        store.component(executor.store_field(kVelocity), c)[k] = unit(random) - 0.5;
    }
  }
  /// The step program, then a move from outside (as the integrator does) and confinement.
  void step(const plan::Program& program, double dt, double scale) {
    executor.set_scalar(1, dt);
    executor.set_scalar(kScaleSlot, scale);
    executor.run(program);
    double* x[2] = {store.component(0, 0), store.component(0, 1)};
    const double* v[2] = {store.component(executor.store_field(kVelocity), 0),
                          store.component(executor.store_field(kVelocity), 1)};
    for (std::size_t k = 0; k < store.real_count(); ++k)
      for (int c = 0; c < 2; ++c) x[c][k] -= 0.5 * dt * v[c][k];
    walls.confine(store, executor.store_field(kVelocity));
    executor.positions_changed();
  }
};

/// Every field of the real particles; of the ghosts, what the executor keeps current there: the
/// positions and radii (the search reads them) and the fields a pair stage reads at j (f). A
/// ghost's other fields are left as they are when the skin path moves the ghosts (the next pair
/// stage that reads one at j refreshes it first).
void expect_same(const SkinRun& skin, const SkinRun& plain) {
  ASSERT_EQ(skin.store.size(), plain.store.size()) << "ghost count";
  for (FieldId f = 0; f < skin.store.field_count(); ++f) {
    const bool kept_at_ghosts = f == skin.executor.store_field(kX) ||
                                f == skin.executor.store_field(kF) ||
                                f == skin.executor.store_field(kRadius);
    const std::size_t count = kept_at_ghosts ? skin.store.size() : skin.store.real_count();
    for (int c = 0; c < skin.store.component_count(f); ++c)
      ASSERT_EQ(0, std::memcmp(skin.store.component(f, c), plain.store.component(f, c),
                               count * sizeof(double)))
          << skin.store.field_name(f) << "[" << c << "]";
  }
  ASSERT_EQ(skin.executor.neighbours().offsets, plain.executor.neighbours().offsets);
  ASSERT_EQ(skin.executor.neighbours().neighbours, plain.executor.neighbours().neighbours);
}

/// Steps both runs alike: small moves and radius changes, a large move every 6th step (beyond
/// the skin), a reorder at step 10; compares after every step.
void step_both_and_compare(SkinRun& skin, SkinRun& plain) {
  const plan::Program program = step_program();
  for (int step = 0; step < 18; ++step) {
    if (step == 10) {
      skin.executor.reorder();
      plain.executor.reorder();
    }
    const double dt = step % 6 == 5 ? 0.05 : 0.001;
    const double scale = step % 2 == 0 ? 1.002 : 0.999;
    skin.step(program, dt, scale);
    plain.step(program, dt, scale);
    expect_same(skin, plain);
    if (testing::Test::HasFatalFailure()) return;
  }
}

TEST(ExecutorNeighbourSkin, RefinedListsGiveBitwiseTheResultsOfFullRebuilds) {
  const plan::Plan plan = skin_plan();
  SkinRun skin(plan, NeighbourSearch::default_skin_fraction, 1), plain(plan, 0.0, 1);
  step_both_and_compare(skin, plain);
  // The skin run refined most of the time; the plain one never did.
  EXPECT_GT(skin.executor.neighbour_refinements(), 3 * skin.executor.neighbour_builds());
  EXPECT_GE(skin.executor.neighbour_builds(), 4u);  // first build, 3 large moves, the reorder
  EXPECT_EQ(plain.executor.neighbour_refinements(), 0u);
  EXPECT_EQ(plain.executor.neighbour_builds(),
            skin.executor.neighbour_builds() + skin.executor.neighbour_refinements());
}

TEST(ExecutorNeighbourSkin, TwoThreadsWithTheSkinEqualOneThreadWithout) {
  const plan::Plan plan = skin_plan();
  SkinRun skin(plan, NeighbourSearch::default_skin_fraction, 2), plain(plan, 0.0, 1);
  step_both_and_compare(skin, plain);
  EXPECT_GT(skin.executor.neighbour_refinements(), 0u);
}

TEST(ExecutorNeighbourSkin, AStageWritingTheRadiusMakesTheListsStaleNotInvalid) {
  const plan::Plan plan = skin_plan();
  SkinRun skin(plan, NeighbourSearch::default_skin_fraction, 1);
  plan::Program program;
  StageBuilder radius(plan::Stage::Kind::Pointwise, "R = s R");
  radius.store(radius.mul(radius.load(kRadius), radius.scalar(kScaleSlot)), kRadius);
  program.stages = {kernel_sum_stage(), radius.build(), kernel_sum_stage()};
  skin.executor.set_scalar(kScaleSlot, 1.001);
  skin.executor.run(program);
  EXPECT_EQ(skin.executor.neighbour_builds(), 1u);
  EXPECT_EQ(skin.executor.neighbour_refinements(), 1u);
  // Reordering always rebuilds.
  skin.executor.reorder();
  skin.executor.run(program);
  EXPECT_EQ(skin.executor.neighbour_builds(), 2u);
  EXPECT_EQ(skin.executor.neighbour_refinements(), 2u);
}

}  // namespace
}  // namespace seiche
