"""\brief Exact 1D dam-break profiles (Stoker's wet, Ritter's dry) and their L1 errors, for the
accuracy drivers.

docs/numerics.md ("Accuracy baselines"): L1 = integral over the domain of |f~(x) - f_exact(x)|
dx, f~ the piecewise-linear interpolant of the particle values sorted by position, held constant
beyond the outermost particle. The integral itself is bench/pysph/depth_error.py's (exact for exact
profiles that are polynomials of degree <= 2 between their waves, which depth and velocity of both
solutions are), so the Seiche and PySPH scores are the same code. Here each field of a solution is
wrapped as a "profile": an object with the `depth_branch(x, t)` and `wave_positions(t)` that
integral asks for, whatever field it stands for.

Ritter (1892; Toro 2001, "Shock-capturing methods for free-surface shallow flows", sec. 10.4): a
column hl on x < x0 over a dry bed. With cl = sqrt(g hl) and xi = (x - x0)/t: h = hl, u = 0 for
xi < -cl; h = (2 cl - xi)^2 / (9 g), u = 2 (cl + xi)/3 for -cl <= xi < 2 cl; dry beyond.
"""

import math
import sys
from dataclasses import dataclass
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "pysph"))

from depth_error import l1_depth_error  # noqa: E402
from stoker import StokerDamBreak  # noqa: E402


@dataclass(frozen=True)
class RitterDamBreak:
    """The exact dry dam break: column depth, dam position, gravity."""

    depth_left: float
    dam_position: float
    gravity: float = 9.81

    @property
    def celerity_left(self):
        return math.sqrt(self.gravity * self.depth_left)

    def wave_positions(self, time):
        """Fan head and wet/dry front at `time` (> 0)."""
        return (self.dam_position - self.celerity_left * time,
                self.dam_position + 2.0 * self.celerity_left * time)

    def depth_branch(self, x, time):
        head, front = self.wave_positions(time)
        if x < head:
            return lambda _: self.depth_left
        if x < front:
            return lambda y: (2.0 * self.celerity_left - (y - self.dam_position) / time) ** 2 / (
                9.0 * self.gravity)
        return lambda _: 0.0

    def velocity_branch(self, x, time):
        head, front = self.wave_positions(time)
        if head <= x < front:
            return lambda y: 2.0 * (self.celerity_left + (y - self.dam_position) / time) / 3.0
        return lambda _: 0.0

    def depth(self, x, time):
        return self.depth_branch(x, time)(x)

    def velocity(self, x, time):
        return self.velocity_branch(x, time)(x)

    def position_of_depth(self, depth, time):
        """Where the fan has depth `depth` (0 < depth < hl): 2 cl - xi = 3 sqrt(g depth)."""
        xi = 2.0 * self.celerity_left - 3.0 * math.sqrt(self.gravity * depth)
        return self.dam_position + xi * time


def stoker_velocity_branch(stoker, x, time):
    """Stoker's velocity formula of the region holding x (0, the fan's linear law, u_m, 0)."""
    head, tail, shock = stoker.wave_positions(time)
    if x < head or x > shock:
        return lambda _: 0.0
    if x < tail:
        return lambda y: 2.0 * (stoker.celerity_left + (y - stoker.dam_position) / time) / 3.0
    middle = stoker.middle_velocity
    return lambda _: middle


class _Profile:
    """One field of an exact solution in the shape depth_error's integral reads."""

    def __init__(self, solution, branch):
        self._solution, self._branch = solution, branch

    def wave_positions(self, time):
        return self._solution.wave_positions(time)

    def depth_branch(self, x, time):
        return self._branch(x, time)


def depth_profile(solution):
    return _Profile(solution, solution.depth_branch)


def velocity_profile(solution):
    if isinstance(solution, StokerDamBreak):
        return _Profile(solution, lambda x, t: stoker_velocity_branch(solution, x, t))
    return _Profile(solution, solution.velocity_branch)


def l1_error(positions, values, profile, time, x_min, x_max):
    """Integral over [x_min, x_max] of |interpolant - exact| (docs/numerics.md's L1)."""
    return l1_depth_error(positions, values, profile, time, x_min, x_max)


def last_crossing(positions, values, level):
    """The largest x where the interpolant of the sorted values falls through `level` (scanning
    from the right, the first node pair with values[k] >= level > values[k+1]); None if never."""
    order = sorted(range(len(positions)), key=lambda k: positions[k])
    x = [positions[k] for k in order]
    v = [values[k] for k in order]
    for k in range(len(x) - 2, -1, -1):
        if v[k] >= level > v[k + 1]:
            return x[k] + (level - v[k]) / (v[k + 1] - v[k]) * (x[k + 1] - x[k])
    return None
