// The per-step check of a case's <limit>s (failure_check.hpp): on a small store whose values are
// set by hand, the check names the particle, field and position that break a limit, and nothing
// when every value is inside its bounds (a value equal to a bound is inside).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seiche/time/failure_check.hpp"

namespace seiche::time {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Five particles on a line, x = (k, -k); a scalar b = 1 + k and a vector v = (3, 4) k, so |v| =
/// 5k.
struct SmallStore {
  ParticleStore store{2};
  FieldId b = -1, v = -1;
  SmallStore() {
    const int set = store.add_set("water");
    const double positions[] = {0, 0, 1, -1, 2, -2, 3, -3, 4, -4};
    store.append_particles(set, 5, positions);
    b = store.add_field("b", FieldType::Scalar);
    v = store.add_field("v", FieldType::Vector);
    for (std::size_t k = 0; k < 5; ++k) {
      store.component(b, 0)[k] = 1.0 + static_cast<double>(k);
      store.component(v, 0)[k] = 3.0 * static_cast<double>(k);
      store.component(v, 1)[k] = 4.0 * static_cast<double>(k);
    }
  }
  std::optional<NumericalFailure> check(const std::vector<FieldBound>& limits) const {
    return find_numerical_failure(store, {store.position()}, {-10, -10, 0}, {10, 10, 0}, limits);
  }
};

void expect_particle(const NumericalFailure& failure, const SmallStore& small, std::size_t index,
                     const std::string& field) {
  EXPECT_EQ(failure.field, field);
  EXPECT_EQ(failure.particle_id, small.store.ids()[index]);
  EXPECT_EQ(failure.position[0], small.store.component(small.store.position(), 0)[index]);
  EXPECT_EQ(failure.position[1], small.store.component(small.store.position(), 1)[index]);
}

TEST(LimitCheck, WithinEveryBoundFindsNothing) {
  const SmallStore small;
  // b runs over [1, 5] and |v| over [0, 20]: the bounds touch both ends, which are inside.
  EXPECT_FALSE(small.check({{small.b, 1.0, 5.0}, {small.v, 0.0, 20.0}}));
  EXPECT_FALSE(small.check({{small.b, -kInfinity, 5.0}, {small.v, -3.0, kInfinity}}));
  EXPECT_FALSE(small.check({}));
}

TEST(LimitCheck, ScalarAboveItsMaxNamesTheFirstParticleAboveIt) {
  const SmallStore small;
  const auto failure = small.check({{small.b, -kInfinity, 3.5}});
  ASSERT_TRUE(failure);
  expect_particle(*failure, small, 3, "b");  // b = 4, the first above 3.5
  EXPECT_EQ(failure->what, "is above its limit 3.5 (b = 4)");
}

TEST(LimitCheck, VectorNormAboveItsMaxNamesTheParticle) {
  SmallStore small;
  small.store.component(small.v, 1)[2] = -4.0 * 2.0;  // the sign does not matter to the norm
  // |v| = 5k: 0, 5, 10, 15, 20. A bound of 12 is broken first by particle 3 (|v| = 15); the
  // components (9, 12) would each pass it, only their norm does not.
  const auto failure = small.check({{small.v, -kInfinity, 12.0}});
  ASSERT_TRUE(failure);
  expect_particle(*failure, small, 3, "v");
  EXPECT_EQ(failure->what, "is above its limit 12 (|v| = 15)");
  EXPECT_FALSE(small.check({{small.v, -kInfinity, 20.0}}));
}

TEST(LimitCheck, VectorNormInThreeDimensionsCountsEveryComponent) {
  ParticleStore store(3);
  const double positions[] = {0, 0, 0, 1, 2, 3};
  store.append_particles(store.add_set("water"), 2, positions);
  const FieldId v = store.add_field("v", FieldType::Vector);
  const double components[] = {1, 2, 2};  // |v| = 3 at particle 1; (x, y) alone would be sqrt(5)
  for (int c = 0; c < 3; ++c) store.component(v, c)[1] = components[c];
  const auto failure = find_limit_violation(store, {{v, -kInfinity, 2.9}});
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->particle_id, store.ids()[1]);
  EXPECT_EQ(failure->what, "is above its limit 2.9 (|v| = 3)");
  EXPECT_EQ(failure->position, (std::array<double, 3>{1, 2, 3}));
  EXPECT_FALSE(find_limit_violation(store, {{v, -kInfinity, 3.0}}));
}

TEST(LimitCheck, ScalarBelowItsMinNamesTheParticle) {
  SmallStore small;
  small.store.component(small.b, 0)[4] = -0.25;
  const auto failure = small.check({{small.b, 0.0, kInfinity}});
  ASSERT_TRUE(failure);
  expect_particle(*failure, small, 4, "b");
  EXPECT_EQ(failure->what, "is below its limit 0 (b = -0.25)");
}

TEST(LimitCheck, VectorNormBelowItsMinNamesTheParticleAtRest) {
  const SmallStore small;
  // Particle 0 is at rest (|v| = 0); a lower bound on the norm of 1 catches it, one of 0 does not.
  const auto failure = small.check({{small.v, 1.0, kInfinity}});
  ASSERT_TRUE(failure);
  expect_particle(*failure, small, 0, "v");
  EXPECT_EQ(failure->what, "is below its limit 1 (|v| = 0)");
  EXPECT_FALSE(small.check({{small.v, 0.0, kInfinity}}));
}

TEST(LimitCheck, NotANumberBreaksAnyLimit) {
  SmallStore small;
  small.store.component(small.b, 0)[1] = std::numeric_limits<double>::quiet_NaN();
  small.store.component(small.v, 0)[2] = std::numeric_limits<double>::quiet_NaN();
  const auto scalar = small.check({{small.b, -kInfinity, 100.0}});
  ASSERT_TRUE(scalar);
  expect_particle(*scalar, small, 1, "b");
  EXPECT_EQ(scalar->what, "is not finite");
  const auto vector = small.check({{small.v, -kInfinity, 100.0}});
  ASSERT_TRUE(vector);
  expect_particle(*vector, small, 2, "v");
  EXPECT_EQ(vector->what, "is not finite");
}

TEST(LimitCheck, LimitsAreCheckedInTheirOrder) {
  const SmallStore small;
  // Both limits are broken; the first one given is reported.
  const auto failure = small.check({{small.v, -kInfinity, 12.0}, {small.b, -kInfinity, 1.5}});
  ASSERT_TRUE(failure);
  expect_particle(*failure, small, 3, "v");
  const auto swapped = small.check({{small.b, -kInfinity, 1.5}, {small.v, -kInfinity, 12.0}});
  ASSERT_TRUE(swapped);
  expect_particle(*swapped, small, 1, "b");
}

TEST(LimitCheck, GhostParticlesAreNotChecked) {
  SmallStore small;
  small.store.resize_ghosts(1);
  small.store.component(small.b, 0)[5] = 1e9;  // a ghost: an image, never a failure of its own
  EXPECT_FALSE(small.check({{small.b, 1.0, 5.0}}));
}

TEST(LimitCheck, TheMessageNamesFieldValueParticleAndPosition) {
  const SmallStore small;
  const auto failure = small.check({{small.v, -kInfinity, 12.0}});
  ASSERT_TRUE(failure);
  EXPECT_EQ(describe(*failure, 412, 5523.1, 2),
            "numerical failure at step 412, t = 5523.1: field 'v' is above its limit 12 (|v| = 15) "
            "at particle id " +
                std::to_string(small.store.ids()[3]) + ", position (3, -3)");
}

TEST(LimitCheck, NonFiniteStateAndTheDomainComeBeforeTheLimits) {
  SmallStore small;
  small.store.component(small.store.position(), 0)[2] = 50.0;  // outside [-10, 10]
  const auto failure = small.check({{small.b, -kInfinity, 1.5}});
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->what, "left the domain");
  EXPECT_EQ(failure->particle_id, small.store.ids()[2]);
}

}  // namespace
}  // namespace seiche::time
