/// \brief The fused pair distance of pair stages (src/exec/prepared_code.hpp, PairDistance): the
/// chain r_c = x_i.c - x_j.c, sum of r_c * r_c, sqrt becomes one block instruction, which must give
/// bitwise the values of the unfused operations, leave the components usable by the rest of the
/// code, and stay unfused where an intermediate value is needed elsewhere. The match is on the
/// meaning: any order and grouping of the sum, and the compiler's own lowering of a kernel sum.
#include <gtest/gtest.h>

#include <cmath>

#include <algorithm>

#include "../src/exec/prepared_code.hpp"
#include "exec/pair_fixture.hpp"
#include "exec/plan_builder.hpp"
#include "expr/model_helpers.hpp"

namespace seiche {
namespace {

using plan::OpCode;
using namespace test_support;

int fused_distances(const exec::PreparedCode& prepared, int dimension) {
  int count = 0;
  for (const exec::FusedOperands& fused : prepared.fused)
    count += fused.distance_dimension == dimension ? 1 : 0;
  return count;
}

/// |r_ij| and r_ij of the pair (i, j) with the operations of the unfused chain, in its order.
double direct_distance(const PairFixture& fixture, int dimension, std::size_t i, std::uint32_t j,
                       double* components) {
  double squared = 0.0;
  for (int c = 0; c < dimension; ++c) {
    components[c] = fixture.position(c)[i] - fixture.position(c)[j];
    const double term = components[c] * components[c];
    squared = c == 0 ? term : squared + term;
  }
  return std::sqrt(squared);
}

/// out_i = sum_j |r_ij| V_j and g_i = sum_j r_ij V_j, with the components read after the root.
plan::Stage distance_and_components_stage(int dimension) {
  StageBuilder builder(plan::Stage::Kind::Pair, "distance and components");
  builder.set_radius_field(kRadius);
  std::vector<int> components;
  int squared = -1;
  for (int c = 0; c < dimension; ++c) {
    components.push_back(builder.sub(builder.load(kX, c), builder.load_j(kX, c)));
    const int term = builder.mul(components.back(), components.back());
    squared = squared < 0 ? term : builder.add(squared, term);
  }
  const int distance = builder.op(OpCode::Sqrt, squared);
  const int volume_j = builder.load_j(kVolume);
  builder.store(builder.mul(distance, volume_j), kOut);
  for (int c = 0; c < dimension; ++c)
    builder.store(builder.mul(components[c], builder.load_j(kVolume)), kGradient, c);
  return builder.build();
}

TEST(PairDistance, TheChainBecomesOneInstructionInEveryDimension) {
  for (int dimension : {1, 2, 3}) {
    const plan::Stage stage = distance_and_components_stage(dimension);
    const exec::PreparedCode prepared = exec::prepare_code(stage);
    EXPECT_EQ(fused_distances(prepared, dimension), 1) << "dimension " << dimension;
    // Gone: d differences, d squares, d - 1 sums and the root, replaced by one instruction.
    int sqrt_left = 0;
    for (const plan::Instruction& in : prepared.block_code)
      sqrt_left += in.op == OpCode::Sqrt ? 1 : 0;
    EXPECT_EQ(sqrt_left, 1) << "only the fused instruction (op Sqrt) computes a root";
    int multiplies = 0;
    for (const plan::Instruction& in : prepared.block_code)
      multiplies += in.op == OpCode::Multiply ? 1 : 0;
    EXPECT_EQ(multiplies, 1 + dimension) << "the squares are inside the fused instruction";
  }
}

TEST(PairDistance, ValuesAndComponentsAreBitwiseThoseOfTheUnfusedOperations) {
  for (int dimension : {1, 2, 3}) {
    for (int threads : {1, 2}) {
      PairFixture fixture(dimension, dimension == 1 ? 301 : (dimension == 2 ? 23 : 9), 0.2);
      fixture.run(distance_and_components_stage(dimension), threads);
      const NeighbourList& list = fixture.list();
      for (std::size_t i = 0; i < list.particle_count(); ++i) {
        double sum = 0.0, component_sum[3] = {0, 0, 0};
        for (std::uint64_t p = list.offsets[i]; p < list.offsets[i + 1]; ++p) {
          const std::uint32_t j = list.neighbours[p];
          double r[3];
          const double volume = fixture.field(kVolume)[j];
          sum += direct_distance(fixture, dimension, i, j, r) * volume;
          for (int c = 0; c < dimension; ++c) component_sum[c] += r[c] * volume;
        }
        ASSERT_EQ(fixture.field(kOut)[i], sum) << "particle " << i << ", dimension " << dimension;
        for (int c = 0; c < dimension; ++c)
          ASSERT_EQ(fixture.field(kGradient, c)[i], component_sum[c])
              << "particle " << i << ", component " << c << ", dimension " << dimension;
      }
    }
  }
}

TEST(PairDistance, ComponentsReadBeforeTheRootAreDefinedInTime) {
  // g_i = sum_j r_ij f_j is written before the distance in code order; out_i = sum_j |r_ij|^0.5.
  PairFixture fixture(2, 21, 0.25);
  StageBuilder builder(plan::Stage::Kind::Pair, "components first");
  builder.set_radius_field(kRadius);
  const int r0 = builder.sub(builder.load(kX, 0), builder.load_j(kX, 0));
  builder.store(builder.mul(r0, builder.load_j(kF)), kGradient, 0);
  const int r1 = builder.sub(builder.load(kX, 1), builder.load_j(kX, 1));
  builder.store(builder.mul(r1, builder.load_j(kF)), kGradient, 1);
  const int distance = builder.op(OpCode::Sqrt, builder.add(builder.mul(r0, r0), builder.mul(r1, r1)));
  builder.store(builder.op(OpCode::Sqrt, distance), kOut);
  const plan::Stage stage = builder.build();
  EXPECT_EQ(fused_distances(exec::prepare_code(stage), 2), 1);
  fixture.run(stage, 1);
  const NeighbourList& list = fixture.list();
  for (std::size_t i = 0; i < list.particle_count(); ++i) {
    double out = 0.0, g[2] = {0, 0};
    for (std::uint64_t p = list.offsets[i]; p < list.offsets[i + 1]; ++p) {
      const std::uint32_t j = list.neighbours[p];
      double r[3];
      out += std::sqrt(direct_distance(fixture, 2, i, j, r));
      for (int c = 0; c < 2; ++c) g[c] += r[c] * fixture.field(kF)[j];
    }
    ASSERT_EQ(fixture.field(kOut)[i], out) << "particle " << i;
    ASSERT_EQ(fixture.field(kGradient, 0)[i], g[0]) << "particle " << i;
    ASSERT_EQ(fixture.field(kGradient, 1)[i], g[1]) << "particle " << i;
  }
}

TEST(PairDistance, AChainWhoseSquareIsStoredStaysUnfusedAndCorrect) {
  // out = sum_j |r|^2 (stored) and g.x = sum_j |r|: the squared distance is a result itself.
  PairFixture fixture(2, 19, 0.2);
  StageBuilder builder(plan::Stage::Kind::Pair, "stored square");
  builder.set_radius_field(kRadius);
  const int r0 = builder.sub(builder.load(kX, 0), builder.load_j(kX, 0));
  const int r1 = builder.sub(builder.load(kX, 1), builder.load_j(kX, 1));
  const int squared = builder.add(builder.mul(r0, r0), builder.mul(r1, r1));
  builder.store(squared, kOut);
  builder.store(builder.op(OpCode::Sqrt, squared), kGradient, 0);
  const plan::Stage stage = builder.build();
  EXPECT_EQ(fused_distances(exec::prepare_code(stage), 2), 0);
  fixture.run(stage, 2);
  const NeighbourList& list = fixture.list();
  for (std::size_t i = 0; i < list.particle_count(); ++i) {
    double out = 0.0, root = 0.0;
    for (std::uint64_t p = list.offsets[i]; p < list.offsets[i + 1]; ++p) {
      double r[3];
      const double distance = direct_distance(fixture, 2, i, list.neighbours[p], r);
      out += r[0] * r[0] + r[1] * r[1];
      root += distance;
    }
    ASSERT_EQ(fixture.field(kOut)[i], out) << "particle " << i;
    ASSERT_EQ(fixture.field(kGradient, 0)[i], root) << "particle " << i;
  }
}

/// out_i = sum_j |r_ij| V_j with the squares summed in the component order `order`, grouped
/// left to right ((a + b) + c) or right to left (a + (b + c)).
plan::Stage distance_in_order(const std::vector<int>& order, bool right_grouped) {
  StageBuilder builder(plan::Stage::Kind::Pair, "distance in another order");
  builder.set_radius_field(kRadius);
  std::vector<int> squares;
  for (int c : order) {
    const int r = builder.sub(builder.load(kX, c), builder.load_j(kX, c));
    squares.push_back(builder.mul(r, r));
  }
  int sum = -1;
  if (right_grouped) {
    for (auto term = squares.rbegin(); term != squares.rend(); ++term)
      sum = sum < 0 ? *term : builder.add(*term, sum);
  } else {
    for (int term : squares) sum = sum < 0 ? term : builder.add(sum, term);
  }
  builder.store(builder.mul(builder.op(OpCode::Sqrt, sum), builder.load_j(kVolume)), kOut);
  return builder.build();
}

TEST(PairDistance, AnyOrderAndGroupingOfTheSumIsFused) {
  for (int dimension : {2, 3}) {
    std::vector<int> order(dimension);
    for (int c = 0; c < dimension; ++c) order[c] = c;
    do {
      for (bool right_grouped : {false, true}) {
        const plan::Stage stage = distance_in_order(order, right_grouped);
        ASSERT_EQ(fused_distances(exec::prepare_code(stage), dimension), 1)
            << "dimension " << dimension << ", order starting " << order[0]
            << (right_grouped ? ", grouped right" : ", grouped left");
        // The fused instruction sums in component order: the values are those of the chain in
        // component order.
        PairFixture fixture(dimension, dimension == 2 ? 17 : 7, 0.25);
        fixture.run(stage, 1);
        const NeighbourList& list = fixture.list();
        for (std::size_t i = 0; i < list.particle_count(); ++i) {
          double sum = 0.0;
          for (std::uint64_t p = list.offsets[i]; p < list.offsets[i + 1]; ++p) {
            double r[3];
            const std::uint32_t j = list.neighbours[p];
            sum += direct_distance(fixture, dimension, i, j, r) * fixture.field(kVolume)[j];
          }
          ASSERT_EQ(fixture.field(kOut)[i], sum) << "particle " << i;
        }
      }
    } while (std::next_permutation(order.begin(), order.end()));
  }
}

TEST(PairDistance, ACompiledKernelSumIsFused) {
  // Whatever order the lowering writes |x_i - x_j| in, the compiled plan's pair stage gets the
  // fused distance: a change of the lowering that disables it fails here.
  for (int dimension : {1, 2, 3}) {
    Model model = test::make_model({"q", "V", "R"}, {}, dimension);
    test::add_single_equation_group(model, "sum(V_j * W(R_i))");
    DiagnosticSink diagnostics;
    const std::optional<plan::Plan> compiled = expr::compile_model(model, diagnostics);
    ASSERT_TRUE(compiled) << diagnostics.format_all();
    int pair_stages = 0;
    std::vector<const plan::Program*> programs = {&compiled->output_only};
    for (const plan::GroupPlan& group : compiled->groups) programs.push_back(&group.body);
    for (const plan::Program* program : programs)
      for (const plan::Stage& stage : program->stages) {
        if (stage.kind != plan::Stage::Kind::Pair) continue;
        ++pair_stages;
        EXPECT_EQ(fused_distances(exec::prepare_code(stage), dimension), 1)
            << "dimension " << dimension << ", stage " << stage.description;
      }
    EXPECT_EQ(pair_stages, 1) << "dimension " << dimension;
  }
}

TEST(PairDistance, DifferencesOfTwoFieldsAreNotADistance) {
  // sqrt((x_i - x_j)^2 + (g_i.y - g_j.y)^2) mixes fields: left to the plain loops.
  StageBuilder builder(plan::Stage::Kind::Pair, "mixed fields");
  builder.set_radius_field(kRadius);
  const int a = builder.sub(builder.load(kX, 0), builder.load_j(kX, 0));
  const int b = builder.sub(builder.load(kGradient, 1), builder.load_j(kGradient, 1));
  builder.store(builder.op(OpCode::Sqrt, builder.add(builder.mul(a, a), builder.mul(b, b))), kOut);
  EXPECT_EQ(fused_distances(exec::prepare_code(builder.build()), 2), 0);
}

}  // namespace
}  // namespace seiche
