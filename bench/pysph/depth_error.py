"""\brief Mean depth error of a particle solution against an exact depth profile.

docs/numerics.md ("Accuracy baselines"): L1 = integral over [a, b] of |b~(x) - h_exact(x)| dx,
where b~ is the piecewise-linear interpolant of the particle depths sorted by position (held
constant beyond the outermost particles); the mean depth error is L1 / (b - a).

The integral is computed exactly (to round-off), not sampled: between consecutive breakpoints
(particle positions, the ends, and the kinks and jumps of the exact solution) b~ is linear and
the exact depth is a polynomial of degree <= 2, so their difference d is a quadratic. Its roots
split the piece into parts of one sign, and Simpson's rule is exact on each.
"""

import math

import numpy as np


def l1_depth_error(positions, depths, exact, time, x_min, x_max):
    """Integral over [x_min, x_max] of |b~ - h_exact|; `exact` is a StokerDamBreak."""
    order = np.argsort(positions, kind="stable")
    x = np.asarray(positions, dtype=float)[order]
    b = np.asarray(depths, dtype=float)[order]
    cuts = [x_min, x_max]
    cuts += [p for p in x if x_min < p < x_max]
    cuts += [w for w in exact.wave_positions(time) if x_min < w < x_max]
    cuts = np.unique(cuts)
    total = 0.0
    for left, right in zip(cuts[:-1], cuts[1:]):
        branch = exact.depth_branch(0.5 * (left + right), time)

        def difference(y):
            return float(np.interp(y, x, b)) - branch(y)

        total += _integral_of_abs_quadratic(difference, left, right)
    return total


def mean_depth_error(positions, depths, exact, time, x_min, x_max):
    """L1 depth error divided by the domain length (docs/numerics.md's PySPH table)."""
    return l1_depth_error(positions, depths, exact, time, x_min, x_max) / (x_max - x_min)


def _integral_of_abs_quadratic(quadratic, left, right):
    """Integral of |q| over [left, right] for q a polynomial of degree <= 2 on that interval."""
    width = right - left
    q0, q_half, q1 = quadratic(left), quadratic(left + 0.5 * width), quadratic(right)
    # q(left + s width) = A s^2 + B s + C on s in [0, 1], fitted exactly through the three values.
    a = 2.0 * (q1 - 2.0 * q_half + q0)
    b = q1 - q0 - a
    c = q0
    parts = [0.0] + _roots_inside_unit_interval(a, b, c) + [1.0]

    def q_of(s):
        return (a * s + b) * s + c

    total = 0.0
    for s0, s1 in zip(parts[:-1], parts[1:]):
        simpson = (s1 - s0) / 6.0 * (q_of(s0) + 4.0 * q_of(0.5 * (s0 + s1)) + q_of(s1))
        total += abs(simpson)
    return total * width


def _roots_inside_unit_interval(a, b, c):
    """Sorted real roots in (0, 1) of a s^2 + b s + c."""
    scale = max(abs(a), abs(b), abs(c))
    if scale == 0.0:
        return []
    if abs(a) <= 1e-14 * scale:
        roots = [] if b == 0.0 else [-c / b]
    else:
        discriminant = b * b - 4.0 * a * c
        if discriminant < 0.0:
            return []
        # Numerically stable pair (Press et al., Numerical Recipes, sec. 5.6).
        q = -0.5 * (b + math.copysign(math.sqrt(discriminant), b))
        roots = [q / a] + ([c / q] if q != 0.0 else [])
    return sorted(r for r in roots if 0.0 < r < 1.0)
