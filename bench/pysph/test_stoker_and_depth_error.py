"""\brief Tests of the Stoker solution and the exact L1 depth-error integral used to score PySPH.

Run: python3 -m unittest discover -s bench/pysph -p 'test_*.py'
Every expected value is either a published check value (docs/numerics.md) or computed independently
(conservation laws, closed-form integrals, brute-force quadrature).
"""

import math
import unittest

import numpy as np

from depth_error import l1_depth_error, mean_depth_error
from stoker import StokerDamBreak

G = 9.81


class StokerMiddleState(unittest.TestCase):
    def test_ten_over_five_matches_numerics_check_values(self):
        stoker = StokerDamBreak(10.0, 5.0, 1000.0, G)
        self.assertAlmostEqual(stoker.middle_depth, 7.26920, delta=5e-6)
        self.assertAlmostEqual(stoker.middle_velocity, 2.91993, delta=5e-6)
        self.assertAlmostEqual(stoker.shock_speed, 9.35376, delta=5e-6)

    def test_one_over_half_matches_numerics_check_values(self):
        stoker = StokerDamBreak(1.0, 0.5, 1.0, G)
        self.assertAlmostEqual(stoker.middle_depth, 0.726920, delta=5e-7)
        self.assertAlmostEqual(stoker.middle_velocity, 0.923364, delta=5e-7)
        self.assertAlmostEqual(stoker.shock_speed, 2.9579, delta=5e-5)

    def test_shallow_case_matches_numerics_middle_celerity(self):
        stoker = StokerDamBreak(0.005, 0.001, 0.0, G)
        self.assertAlmostEqual(stoker.middle_celerity, 0.1578324867, delta=5e-11)

    def test_shock_conserves_momentum_flux(self):
        # Rankine-Hugoniot for momentum: s [h u] = [h u^2 + g h^2 / 2] across the shock.
        stoker = StokerDamBreak(10.0, 5.0, 1000.0, G)
        h_m, u_m, s = stoker.middle_depth, stoker.middle_velocity, stoker.shock_speed
        momentum_jump = s * (h_m * u_m)
        flux_jump = h_m * u_m**2 + 0.5 * G * h_m**2 - 0.5 * G * 5.0**2
        self.assertAlmostEqual(momentum_jump, flux_jump, delta=1e-9 * flux_jump)

    def test_fan_joins_both_constant_states_and_keeps_its_riemann_invariant(self):
        stoker = StokerDamBreak(10.0, 5.0, 1000.0, G)
        t = 50.0
        head, tail, _ = stoker.wave_positions(t)
        fan = stoker.depth_branch(0.5 * (head + tail), t)
        self.assertAlmostEqual(fan(head), 10.0, delta=1e-12)
        self.assertAlmostEqual(fan(tail), stoker.middle_depth, delta=1e-12)
        for x in np.linspace(head, tail, 7)[:-1]:
            invariant = stoker.velocity(x, t) + 2.0 * math.sqrt(G * stoker.depth(x, t))
            self.assertAlmostEqual(invariant, 2.0 * math.sqrt(G * 10.0), delta=1e-12)


def closed_form_l1_against_constant(stoker, level, t, x_min, x_max):
    """Integral of |h_exact - level| over [x_min, x_max] for a level with hr <= level <= hl,
    from the antiderivative of the fan, t (2 cl - xi)^2 / (9 g) dxi -> -t (2 cl - xi)^3 / (27 g)."""
    head, tail, shock = stoker.wave_positions(t)
    cl = stoker.celerity_left

    def fan_integral(x_a, x_b):
        xi_a, xi_b = (x_a - stoker.dam_position) / t, (x_b - stoker.dam_position) / t
        return t * ((2 * cl - xi_a) ** 3 - (2 * cl - xi_b) ** 3) / (27 * G)

    total = abs(stoker.depth_left - level) * (head - x_min)
    # Where the fan crosses the level, if it does: (2 cl - xi)^2 / (9 g) = level.
    x_cross = stoker.dam_position + t * (2 * cl - math.sqrt(9 * G * level))
    x_cross = min(max(x_cross, head), tail)
    total += fan_integral(head, x_cross) - level * (x_cross - head)
    total += level * (tail - x_cross) - fan_integral(x_cross, tail)
    total += abs(stoker.middle_depth - level) * (shock - tail)
    total += abs(stoker.depth_right - level) * (x_max - shock)
    return total


class DepthErrorIntegral(unittest.TestCase):
    stoker = StokerDamBreak(10.0, 5.0, 1000.0, G)

    def test_flat_profile_at_right_depth_matches_closed_form(self):
        x = np.linspace(0.0, 2000.0, 37)
        got = l1_depth_error(x, np.full_like(x, 5.0), self.stoker, 50.0, 0.0, 2000.0)
        want = closed_form_l1_against_constant(self.stoker, 5.0, 50.0, 0.0, 2000.0)
        self.assertAlmostEqual(got, want, delta=1e-9 * want)

    def test_flat_profile_crossing_the_fan_matches_closed_form(self):
        x = np.array([3.0, 1111.0, 1999.0])
        got = l1_depth_error(x, np.full_like(x, 8.5), self.stoker, 50.0, 0.0, 2000.0)
        want = closed_form_l1_against_constant(self.stoker, 8.5, 50.0, 0.0, 2000.0)
        self.assertAlmostEqual(got, want, delta=1e-9 * want)

    def test_sampled_exact_profile_matches_brute_force_quadrature(self):
        rng = np.random.default_rng(6)
        x = np.sort(rng.uniform(-5.0, 2005.0, 300))
        depth = np.array([self.stoker.depth(p, 50.0) for p in x]) + rng.normal(0.0, 0.05, x.size)
        got = mean_depth_error(x, depth, self.stoker, 50.0, 0.0, 2000.0)
        fine = np.linspace(0.0, 2000.0, 2_000_001)
        exact = np.array([self.stoker.depth(p, 50.0) for p in fine])
        brute = np.trapz(np.abs(np.interp(fine, x, depth) - exact), fine) / 2000.0
        self.assertAlmostEqual(got, brute, delta=2e-6)

    def test_order_of_the_particles_does_not_matter(self):
        x = np.array([0.0, 700.0, 1200.0, 1500.0, 2000.0])
        depth = np.array([10.0, 8.0, 7.0, 5.5, 5.0])
        shuffled = [3, 0, 4, 2, 1]
        a = l1_depth_error(x, depth, self.stoker, 50.0, 0.0, 2000.0)
        b = l1_depth_error(x[shuffled], depth[shuffled], self.stoker, 50.0, 0.0, 2000.0)
        self.assertEqual(a, b)


if __name__ == "__main__":
    unittest.main()
