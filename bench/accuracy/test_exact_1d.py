"""\brief Unit tests of exact_1d.py: Ritter's solution (mass, the fan's Riemann invariant, the
front) and the velocity L1 against independent brute-force quadrature.

Run: /usr/bin/python3 -m unittest discover -s bench/accuracy -p 'test_*.py'
"""

import math
import sys
import unittest
from pathlib import Path

import numpy as np
from scipy import integrate

sys.path.insert(0, str(Path(__file__).resolve().parent))

from exact_1d import (RitterDamBreak, StokerDamBreak, depth_profile, l1_error,  # noqa: E402
                      last_crossing, velocity_profile)


def brute_force_l1(x, values, exact, begin, end, breaks, samples_per_piece=20001):
    """|interpolant - exact| integrated by the trapezoidal rule on a dense grid in every piece
    between breakpoints (particles and waves): error O(h^2), about 1e-12 here."""
    order = np.argsort(x)
    xs, vs = np.asarray(x)[order], np.asarray(values)[order]
    points = sorted(set([p for p in list(xs) + list(breaks) if begin < p < end]))
    edges = [begin] + points + [end]
    total = 0.0
    for left, right in zip(edges[:-1], edges[1:]):
        # Stay a hair inside the piece so that a jump at its ends is sampled from its own side.
        y = np.linspace(left + 1e-12 * (right - left), right - 1e-12 * (right - left), samples_per_piece)
        total += np.trapz(np.abs(np.interp(y, xs, vs) - exact(y)), y)
    return total


def stoker_velocity_array(stoker, time):
    """Stoker's velocity written out again, vectorised (docs/numerics.md's formulas)."""
    cl, x0 = stoker.celerity_left, stoker.dam_position
    u_m, c_m, s = stoker.middle_velocity, stoker.middle_celerity, stoker.shock_speed

    def velocity(y):
        xi = (y - x0) / time
        return np.where(xi < -cl, 0.0, np.where(xi < u_m - c_m, 2.0 * (cl + xi) / 3.0,
                                                np.where(xi <= s, u_m, 0.0)))
    return velocity


def ritter_arrays(depth_left, x0, time, g=9.81):
    """Ritter's depth and velocity written out again, vectorised (Toro 2001, sec. 10.4)."""
    cl = math.sqrt(g * depth_left)

    def depth(y):
        xi = (y - x0) / time
        return np.where(xi < -cl, depth_left, np.where(xi < 2 * cl, (2 * cl - xi) ** 2 / (9 * g), 0.0))

    def velocity(y):
        xi = (y - x0) / time
        return np.where((xi >= -cl) & (xi < 2 * cl), 2 * (cl + xi) / 3, 0.0)
    return depth, velocity


class RitterTest(unittest.TestCase):
    def setUp(self):
        self.ritter = RitterDamBreak(1.0, 5.0)
        self.time = 0.5

    def test_volume_is_conserved(self):
        head, front = self.ritter.wave_positions(self.time)
        volume, _ = integrate.quad(lambda y: self.ritter.depth(y, self.time), 0.0, 10.0,
                                   points=[head, front], epsabs=1e-12)
        self.assertAlmostEqual(volume, 1.0 * 5.0, places=10)

    def test_fan_keeps_the_left_riemann_invariant(self):
        # u + 2 sqrt(g h) = 2 cl through the fan (the left-going characteristics carry it).
        cl = self.ritter.celerity_left
        for y in np.linspace(*self.ritter.wave_positions(self.time), 7)[:-1]:
            invariant = self.ritter.velocity(y, self.time) + 2.0 * math.sqrt(9.81 * self.ritter.depth(y, self.time))
            self.assertAlmostEqual(invariant, 2.0 * cl, places=12)

    def test_front_runs_at_twice_the_celerity(self):
        _, front = self.ritter.wave_positions(self.time)
        self.assertAlmostEqual(front, 5.0 + 2.0 * math.sqrt(9.81) * self.time, places=12)
        self.assertEqual(self.ritter.depth(front + 1e-9, self.time), 0.0)

    def test_position_of_depth_inverts_the_fan(self):
        y = self.ritter.position_of_depth(0.01, self.time)
        self.assertAlmostEqual(self.ritter.depth(y, self.time), 0.01, places=13)

    def test_wide_stoker_tends_to_ritter(self):
        # A right state 1e-6 of the left: the shock is a thin, nearly dry tongue near Ritter's front.
        stoker = StokerDamBreak(1.0, 1e-6, 5.0)
        for y in (4.0, 5.5, 6.5):
            self.assertAlmostEqual(stoker.depth(y, self.time), self.ritter.depth(y, self.time), places=9)


class VelocityL1Test(unittest.TestCase):
    def test_stoker_velocity_l1_matches_quadrature(self):
        stoker = StokerDamBreak(1.0, 0.5, 1.0)
        time = 0.1
        rng = np.random.default_rng(3)
        x = np.sort(rng.uniform(0.0, 2.0, 57))
        u = np.array([stoker.velocity(p, time) for p in x]) + rng.normal(0.0, 0.05, x.size)
        ours = l1_error(x, u, velocity_profile(stoker), time, 0.0, 2.0)
        reference = brute_force_l1(x, u, stoker_velocity_array(stoker, time), 0.0, 2.0,
                                   stoker.wave_positions(time))
        self.assertAlmostEqual(ours, reference, delta=1e-9)

    def test_ritter_depth_and_velocity_l1_match_quadrature(self):
        ritter = RitterDamBreak(1.0, 5.0)
        time = 0.5
        rng = np.random.default_rng(4)
        x = np.sort(rng.uniform(0.0, 8.0, 81))
        b = np.array([ritter.depth(p, time) for p in x]) * (1.0 + rng.normal(0.0, 0.02, x.size))
        u = np.array([ritter.velocity(p, time) for p in x]) + rng.normal(0.0, 0.05, x.size)
        waves = ritter.wave_positions(time)
        exact_depth, exact_velocity = ritter_arrays(1.0, 5.0, time)
        self.assertAlmostEqual(l1_error(x, b, depth_profile(ritter), time, 0.0, 10.0),
                               brute_force_l1(x, b, exact_depth, 0.0, 10.0, waves),
                               delta=1e-9)
        front = waves[1]
        self.assertAlmostEqual(l1_error(x, u, velocity_profile(ritter), time, 0.0, front),
                               brute_force_l1(x, u, exact_velocity, 0.0, front, waves),
                               delta=1e-9)

    def test_exact_values_have_zero_error_where_the_solution_is_linear(self):
        # The velocity of the fan is linear: particles sampling it exactly inside the fan score 0
        # on the fan's interval.
        stoker = StokerDamBreak(10.0, 5.0, 1000.0)
        head, tail, _ = stoker.wave_positions(50.0)
        x = np.linspace(head, tail, 11)
        u = [stoker.velocity(p, 50.0) for p in x]
        self.assertAlmostEqual(l1_error(x, u, velocity_profile(stoker), 50.0, head, tail - 1e-9), 0.0,
                               delta=1e-10)


class CrossingTest(unittest.TestCase):
    def test_last_crossing_interpolates_between_nodes(self):
        self.assertAlmostEqual(last_crossing([3.0, 1.0, 2.0], [0.0, 1.0, 0.5], 0.25), 2.5)
        self.assertIsNone(last_crossing([0.0, 1.0], [0.1, 0.2], 0.5))


if __name__ == "__main__":
    unittest.main()
