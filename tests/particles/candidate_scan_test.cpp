// The candidate selection of the neighbour-list build (src/particles/candidate_scan.hpp): the
// implementation the CPU runs (AVX-512 where it has it) must select exactly the points an
// independent loop selects with the pair rule dx*dx + dy*dy (+ dz*dz) < max(R_i + s, R_j + s)^2,
// on points placed exactly on the boundary, with NaN coordinates, variable radii, a skin, and
// every run length around the vector width (the masked tail); and its "ordered" answer must be
// that of std::is_sorted over the candidates' indices. The candidate filter of a refinement
// likewise: the CPU's implementation selects exactly what within_support selects.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "candidate_scan.hpp"
#include "seiche/particles/neighbour_search.hpp"

namespace seiche {
namespace {

struct CandidateRun {
  std::vector<double> coordinates[3], radii;
  std::vector<std::uint32_t> index;
  candidate_scan::SortedPoints points() const {
    candidate_scan::SortedPoints p;
    for (int a = 0; a < 3; ++a) p.coordinates[a] = coordinates[a].data();
    p.radii = radii.data();
    p.index = index.data();
    return p;
  }
};

/// `count` points around `centre`: on the integer lattice (so many squared distances equal R^2
/// = 4 exactly), some jittered, some NaN; radii 2 or random; indices increasing or shuffled.
CandidateRun make_run(int dimension, std::size_t count, unsigned seed, bool shuffled) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> cell(-3, 3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  CandidateRun run;
  for (std::size_t k = 0; k < count; ++k) {
    const double kind = unit(random);
    for (int a = 0; a < 3; ++a) {
      double x = a < dimension ? cell(random) : 0.0;
      if (kind > 0.7) x += 1e-3 * (unit(random) - 0.5);
      if (kind > 0.97) x = std::numeric_limits<double>::quiet_NaN();
      run.coordinates[a].push_back(x);
    }
    run.radii.push_back(unit(random) < 0.5 ? 2.0 : 1.0 + 2.0 * unit(random));
    run.index.push_back(static_cast<std::uint32_t>(3 * k + 5));
  }
  if (shuffled) std::shuffle(run.index.begin(), run.index.end(), random);
  return run;
}

TEST(CandidateScan, SelectsExactlyThePairRuleOnBoundaryNanAndEveryTailLength) {
  const double centre[3] = {0.0, 0.0, 0.0};
  for (int dimension = 1; dimension <= 3; ++dimension) {
    const auto select = candidate_scan::select_function(dimension);
    for (std::size_t count = 0; count <= 40; ++count) {
      for (double skin : {0.0, 0.25}) {
        for (double radius : {2.0, 1.5}) {
          const CandidateRun run = make_run(
              dimension, count, static_cast<unsigned>(count * 7 + dimension), count % 3 == 0);
          std::vector<std::uint32_t> expected;
          for (std::size_t k = 0; k < count; ++k) {
            double squared = 0.0;
            for (int a = 0; a < dimension; ++a) {
              const double d = centre[a] - run.coordinates[a][k];
              squared += d * d;
            }
            if (within_support(squared, radius + skin, run.radii[k] + skin))
              expected.push_back(run.index[k]);
          }
          std::vector<std::uint32_t> out(count + candidate_scan::row_slack);
          std::uint32_t previous = 0;
          bool ordered = true;
          const std::size_t found =
              select(centre, radius, skin, run.points(), 0, static_cast<std::uint32_t>(count),
                     out.data(), previous, ordered);
          out.resize(found);
          EXPECT_EQ(out, expected) << "dimension " << dimension << ", " << count << " points";
          EXPECT_EQ(ordered, std::is_sorted(run.index.begin(), run.index.end()));
          if (count > 0) {
            EXPECT_EQ(previous, run.index.back());
          }
        }
      }
    }
  }
}

TEST(CandidateScan, OrderIsCheckedAcrossRunsAndAgainstThePreviousIndex) {
  // Two runs, each increasing: ordered only when the second starts above the first's end.
  const auto select = candidate_scan::select_function(2);
  const double centre[3] = {0.0, 0.0, 0.0};
  for (std::uint32_t start : {0u, 10u, 100u}) {
    CandidateRun run = make_run(2, 24, 3, false);  // indices 5, 8, ..., 74
    for (std::size_t k = 12; k < 24; ++k) run.index[k] = start + static_cast<std::uint32_t>(k);
    std::vector<std::uint32_t> out(24 + candidate_scan::row_slack);
    std::uint32_t previous = 0;
    bool ordered = true;
    std::size_t found =
        select(centre, 2.0, 0.0, run.points(), 0, 12, out.data(), previous, ordered);
    select(centre, 2.0, 0.0, run.points(), 12, 24, out.data() + found, previous, ordered);
    EXPECT_EQ(ordered, std::is_sorted(run.index.begin(), run.index.end())) << start;
  }
}

TEST(CandidateScan, RunTimeChoiceEqualsTheScalarLoopOnRandomClouds) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int dimension = 1; dimension <= 3; ++dimension) {
    CandidateRun run;
    const std::size_t count = 1000;
    for (std::size_t k = 0; k < count; ++k) {
      for (int a = 0; a < 3; ++a) run.coordinates[a].push_back(a < dimension ? unit(random) : 0.0);
      run.radii.push_back(0.3 + 0.2 * unit(random));
      run.index.push_back(static_cast<std::uint32_t>(k));
    }
    const auto fast = candidate_scan::select_function(dimension);
    const auto scalar = candidate_scan::scalar_select_function(dimension);
    for (std::size_t i = 0; i < count; i += 37) {
      const double point[3] = {run.coordinates[0][i], run.coordinates[1][i], run.coordinates[2][i]};
      std::vector<std::uint32_t> a(count + candidate_scan::row_slack), b(a.size());
      std::uint32_t previous_a = 0, previous_b = 0;
      bool ordered_a = true, ordered_b = true;
      a.resize(
          fast(point, run.radii[i], 0.05, run.points(), 3, 997, a.data(), previous_a, ordered_a));
      b.resize(
          scalar(point, run.radii[i], 0.05, run.points(), 3, 997, b.data(), previous_b, ordered_b));
      EXPECT_EQ(a, b);
      EXPECT_TRUE(ordered_a && ordered_b);
      EXPECT_EQ(previous_a, previous_b);
    }
  }
}

TEST(CandidateScan, FilterSelectsExactlyWithinSupportOnBoundaryNanAndEveryTailLength) {
  const double centre[3] = {0.0, 0.0, 0.0};
  for (int dimension = 1; dimension <= 3; ++dimension) {
    const auto filter = candidate_scan::filter_function(dimension);
    const auto scalar = candidate_scan::scalar_filter_function(dimension);
    for (std::size_t count = 0; count <= 40; ++count) {
      for (double radius : {2.0, 1.5}) {
        // The points of a run, read through a row of indices that skips and mixes them.
        const CandidateRun run =
            make_run(dimension, 2 * count + 1, static_cast<unsigned>(count * 5 + dimension), false);
        std::vector<std::uint32_t> row;
        for (std::size_t k = 0; k < count; ++k)
          row.push_back(static_cast<std::uint32_t>(k % 3 == 0 ? 2 * k + 1 : 2 * k));
        std::vector<std::uint32_t> expected;
        for (std::uint32_t j : row) {
          double squared = 0.0;
          for (int a = 0; a < dimension; ++a) {
            const double d = centre[a] - run.coordinates[a][j];
            squared += d * d;
          }
          if (within_support(squared, radius, run.radii[j])) expected.push_back(j);
        }
        const double* coordinates[3] = {run.coordinates[0].data(), run.coordinates[1].data(),
                                        run.coordinates[2].data()};
        for (const auto implementation : {filter, scalar}) {
          std::vector<std::uint32_t> out(count + candidate_scan::row_slack);
          out.resize(implementation(centre, radius, coordinates, run.radii.data(), row.data(),
                                    row.data() + row.size(), out.data()));
          EXPECT_EQ(out, expected) << "dimension " << dimension << ", " << count << " points";
        }
      }
    }
  }
}

}  // namespace
}  // namespace seiche
