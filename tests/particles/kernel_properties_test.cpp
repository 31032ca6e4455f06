// Property tests over every kernel of the registry and every dimension (the SPlisHSPlasH idea):
// normalised to 1 by quadrature, compact support, gradient equal to a finite difference of the
// value, antisymmetric pair gradient, batch equal to single evaluation; plus the seed's Wendland C2
// formulas written out independently.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "seiche/particles/kernel.hpp"

namespace seiche {
namespace {

struct KernelCase {
  KernelId kernel;
  int dimension;
};

std::vector<KernelCase> every_kernel_and_dimension() {
  std::vector<KernelCase> cases;
  for (const KernelInfo& info : kernel_registry())
    for (int d = 1; d <= 3; ++d) cases.push_back({info.id, d});
  return cases;
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on the Legendre recurrence).
void gauss_legendre(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.resize(n);
  weights.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    nodes[i] = x;
    weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

/// Surface measure of the sphere of radius r in d dimensions: 2, 2 pi r, 4 pi r^2.
double sphere_measure(int dimension, double r) {
  if (dimension == 1) return 2.0;
  if (dimension == 2) return 2.0 * std::numbers::pi * r;
  return 4.0 * std::numbers::pi * r * r;
}

class KernelProperties : public testing::TestWithParam<KernelCase> {};

TEST_P(KernelProperties, IntegratesToOneByQuadrature) {
  const auto [kernel, dimension] = GetParam();
  const double support = 0.7;
  std::vector<double> nodes, weights;
  gauss_legendre(12, nodes, weights);
  // 12 equal pieces: every break of the piecewise kernels (R/3, R/2, 2R/3) is a piece end, and
  // 12 nodes integrate each polynomial piece (degree <= 10 with the measure) exactly.
  const int pieces = 12;
  double integral = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double a = support * p / pieces, b = support * (p + 1) / pieces;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const double r = 0.5 * (a + b) + 0.5 * (b - a) * nodes[k];
      integral += 0.5 * (b - a) * weights[k] * kernel_value(kernel, dimension, r, support) *
                  sphere_measure(dimension, r);
    }
  }
  EXPECT_NEAR(integral, 1.0, 1e-10);
}

TEST_P(KernelProperties, IsPositiveInsideAndZeroFromTheSupportRadiusOn) {
  const auto [kernel, dimension] = GetParam();
  const double support = 1.3;
  for (double fraction : {0.0, 0.1, 0.3333, 0.5, 0.6667, 0.9, 0.999}) {
    EXPECT_GT(kernel_value(kernel, dimension, fraction * support, support), 0.0) << fraction;
  }
  for (double fraction : {1.0, 1.000001, 1.5, 2.0, 10.0}) {
    EXPECT_EQ(kernel_value(kernel, dimension, fraction * support, support), 0.0) << fraction;
    EXPECT_EQ(kernel_gradient_factor(kernel, dimension, fraction * support, support), 0.0)
        << fraction;
  }
}

TEST_P(KernelProperties, GradientFactorEqualsFiniteDifferenceOfTheValue) {
  const auto [kernel, dimension] = GetParam();
  const double support = 0.9, step = 1e-5 * support;
  const double scale = kernel_value(kernel, dimension, 0.0, support) / support;  // ~ max |dW/dr|
  for (int k = 1; k < 100; ++k) {
    const double r = support * k / 100.0 + 1e-3 * support / 7.0;  // off the piece breaks
    if (r + step >= support) continue;
    const double difference = (kernel_value(kernel, dimension, r + step, support) -
                               kernel_value(kernel, dimension, r - step, support)) /
                              (2.0 * step);
    const double derivative = kernel_gradient_factor(kernel, dimension, r, support) * r;
    EXPECT_NEAR(derivative, difference, 1e-7 * scale) << "r/R = " << r / support;
  }
}

TEST_P(KernelProperties, GradientFactorIsFiniteAndContinuousAtZero) {
  const auto [kernel, dimension] = GetParam();
  const double support = 1.1;
  const double at_zero = kernel_gradient_factor(kernel, dimension, 0.0, support);
  const double near_zero = kernel_gradient_factor(kernel, dimension, 1e-7 * support, support);
  ASSERT_TRUE(std::isfinite(at_zero));
  EXPECT_LT(at_zero, 0.0);
  EXPECT_NEAR(at_zero, near_zero, 1e-5 * std::abs(at_zero));
}

TEST_P(KernelProperties, PairGradientIsAntisymmetricAndMatchesFiniteDifferences) {
  const auto [kernel, dimension] = GetParam();
  const double support = 1.0, step = 1e-6;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-0.5, 0.5);
  const auto value_at = [&](const double* xi, const double* xj) {
    double squared = 0.0;
    for (int a = 0; a < dimension; ++a) squared += (xi[a] - xj[a]) * (xi[a] - xj[a]);
    return kernel_value(kernel, dimension, std::sqrt(squared), support);
  };
  for (int trial = 0; trial < 50; ++trial) {
    double xi[3] = {0, 0, 0}, xj[3] = {0, 0, 0};
    for (int a = 0; a < dimension; ++a) {
      xi[a] = coordinate(random);
      xj[a] = coordinate(random);
    }
    double r = 0.0;
    for (int a = 0; a < dimension; ++a) r += (xi[a] - xj[a]) * (xi[a] - xj[a]);
    r = std::sqrt(r);
    const double factor_ij = kernel_gradient_factor(kernel, dimension, r, support);
    for (int a = 0; a < dimension; ++a) {
      const double gradient_i = factor_ij * (xi[a] - xj[a]);  // grad_i W_ij
      const double gradient_j = factor_ij * (xj[a] - xi[a]);  // grad_j W_ij = grad_j W_ji
      EXPECT_EQ(gradient_i, -gradient_j);
      double shifted_i[3] = {xi[0], xi[1], xi[2]}, shifted_j[3] = {xj[0], xj[1], xj[2]};
      shifted_i[a] += step;
      const double plus_i = value_at(shifted_i, xj);
      shifted_i[a] -= 2 * step;
      const double minus_i = value_at(shifted_i, xj);
      shifted_j[a] += step;
      const double plus_j = value_at(xi, shifted_j);
      shifted_j[a] -= 2 * step;
      const double minus_j = value_at(xi, shifted_j);
      const double scale = kernel_value(kernel, dimension, 0.0, support);
      EXPECT_NEAR(gradient_i, (plus_i - minus_i) / (2 * step), 1e-6 * scale);
      EXPECT_NEAR(gradient_j, (plus_j - minus_j) / (2 * step), 1e-6 * scale);
    }
  }
}

TEST_P(KernelProperties, BatchEvaluationEqualsSinglePairs) {
  const auto [kernel, dimension] = GetParam();
  std::mt19937 random(3);
  std::uniform_real_distribution<double> radius(0.5, 2.0), fraction(0.0, 1.2);
  const int count = 37;
  std::vector<double> r(count), support(count), values(count), factors(count);
  for (int k = 0; k < count; ++k) {
    support[k] = radius(random);
    r[k] = fraction(random) * support[k];
  }
  r[0] = 0.0;
  kernel_values(kernel, dimension, r.data(), support.data(), values.data(), count);
  kernel_gradient_factors(kernel, dimension, r.data(), support.data(), factors.data(), count);
  for (int k = 0; k < count; ++k) {
    EXPECT_EQ(values[k], kernel_value(kernel, dimension, r[k], support[k]));
    EXPECT_EQ(factors[k], kernel_gradient_factor(kernel, dimension, r[k], support[k]));
  }
}

std::string case_name(const testing::TestParamInfo<KernelCase>& info) {
  return kernel_name(info.param.kernel) + "_" + std::to_string(info.param.dimension) + "d";
}

INSTANTIATE_TEST_SUITE_P(EveryKernel, KernelProperties,
                         testing::ValuesIn(every_kernel_and_dimension()), case_name);

TEST(WendlandC2, MatchesTheSeedFormulasInEveryDimension) {
  // docs/numerics.md: h = R/2, q = r/h; 2D/3D W = a (1 - q/2)^4 (2q + 1), a = 7/(4 pi h^2) and
  // 21/(16 pi h^3); 1D W = 5/(8h) (1 - q/2)^3 (1.5 q + 1); 2D dW/dr = -35/(4 pi h^3) q (1 - q/2)^3.
  const double support = 0.8, h = support / 2;
  for (double q = 0.0; q < 2.0; q += 0.125) {
    const double r = q * h, t = 1 - q / 2;
    const double w1 = 5 / (8 * h) * t * t * t * (1.5 * q + 1);
    const double w2 = 7 / (4 * std::numbers::pi * h * h) * std::pow(t, 4) * (2 * q + 1);
    const double w3 = 21 / (16 * std::numbers::pi * h * h * h) * std::pow(t, 4) * (2 * q + 1);
    const double dw2 = -35 / (4 * std::numbers::pi * h * h * h) * q * t * t * t;
    EXPECT_NEAR(kernel_value(KernelId::WendlandC2, 1, r, support), w1, 1e-13 * w1) << q;
    EXPECT_NEAR(kernel_value(KernelId::WendlandC2, 2, r, support), w2, 1e-13 * w2) << q;
    EXPECT_NEAR(kernel_value(KernelId::WendlandC2, 3, r, support), w3, 1e-13 * w3) << q;
    EXPECT_NEAR(kernel_gradient_factor(KernelId::WendlandC2, 2, r, support) * r, dw2,
                1e-13 * std::abs(w2 / h))
        << q;
  }
}

TEST(KernelRegistry, EveryNameIsFoundAndOrderFollowsTheIds) {
  const auto& registry = kernel_registry();
  ASSERT_EQ(registry.size(), 4u);
  for (std::size_t k = 0; k < registry.size(); ++k) {
    EXPECT_EQ(static_cast<int>(registry[k].id), static_cast<int>(k));
    KernelId found = KernelId::WendlandC2;
    ASSERT_TRUE(find_kernel(registry[k].name, found)) << registry[k].name;
    EXPECT_EQ(found, registry[k].id);
    EXPECT_EQ(kernel_name(found), registry[k].name);
    EXPECT_FALSE(registry[k].description.empty());
  }
  for (const char* name : {"wendland_c2", "wendland_c4", "cubic_spline", "quintic_spline"}) {
    KernelId found;
    EXPECT_TRUE(find_kernel(name, found)) << name;
  }
  KernelId unused;
  EXPECT_FALSE(find_kernel("gaussian", unused));
  EXPECT_FALSE(find_kernel("Wendland_C2", unused));
}

}  // namespace
}  // namespace seiche
