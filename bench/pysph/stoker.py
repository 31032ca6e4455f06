"""\brief Stoker's exact solution of the wet-bed dam break (1D shallow water).

A still column of depth hl on x < x0 and hr < hl on x > x0 (flat, frictionless bed).
Stoker, "Water Waves" (1957), ch. 10; the form used here follows Seiche's docs/numerics.md:
with cl = sqrt(g hl), the middle state c_m = sqrt(g h_m) solves

    2 (cl - c_m) = (h_m - hr) sqrt(g (h_m + hr) / (2 h_m hr)),

u_m = 2 (cl - c_m), and the shock runs at s = h_m u_m / (h_m - hr). With xi = (x - x0) / t:
h = hl for xi < -cl; h = (2 cl - xi)^2 / (9 g), u = 2 (cl + xi) / 3 in the rarefaction fan
-cl <= xi < u_m - c_m; h = h_m, u = u_m up to xi = s; then h = hr, u = 0.
"""

import math
from dataclasses import dataclass
from functools import cached_property


@dataclass(frozen=True)
class StokerDamBreak:
    """The exact wet dam break: left and right depths, dam position, gravity."""

    depth_left: float
    depth_right: float
    dam_position: float
    gravity: float = 9.81

    def __post_init__(self):
        if not (self.depth_left > self.depth_right > 0.0):
            raise ValueError("Stoker's solution needs depth_left > depth_right > 0")

    @property
    def celerity_left(self):
        return math.sqrt(self.gravity * self.depth_left)

    @cached_property
    def middle_depth(self):
        return _middle_depth(self.depth_left, self.depth_right, self.gravity)

    @property
    def middle_celerity(self):
        return math.sqrt(self.gravity * self.middle_depth)

    @property
    def middle_velocity(self):
        return 2.0 * (self.celerity_left - self.middle_celerity)

    @property
    def shock_speed(self):
        h_m = self.middle_depth
        return h_m * self.middle_velocity / (h_m - self.depth_right)

    def wave_positions(self, time):
        """Fan head, fan tail and shock positions at `time` (> 0), in increasing x."""
        x0 = self.dam_position
        return (
            x0 - self.celerity_left * time,
            x0 + (self.middle_velocity - self.middle_celerity) * time,
            x0 + self.shock_speed * time,
        )

    def depth(self, x, time):
        """Exact depth at position x (a float) and time > 0."""
        return self.depth_branch(x, time)(x)

    def depth_branch(self, x, time):
        """The depth formula of the region holding x, as a function valid over that whole
        region (each is a polynomial of degree <= 2 in x); used to integrate up to a jump."""
        fan_head, fan_tail, shock = self.wave_positions(time)
        if x < fan_head:
            return lambda _: self.depth_left
        if x < fan_tail:
            return lambda y: (2.0 * self.celerity_left - (y - self.dam_position) / time) ** 2 / (
                9.0 * self.gravity
            )
        if x <= shock:
            h_m = self.middle_depth
            return lambda _: h_m
        return lambda _: self.depth_right

    def velocity(self, x, time):
        """Exact depth-averaged velocity at position x and time > 0."""
        fan_head, fan_tail, shock = self.wave_positions(time)
        if x < fan_head:
            return 0.0
        if x < fan_tail:
            xi = (x - self.dam_position) / time
            return 2.0 * (self.celerity_left + xi) / 3.0
        if x <= shock:
            return self.middle_velocity
        return 0.0


def _middle_depth(depth_left, depth_right, gravity):
    """Root h_m in (hr, hl) of the Stoker middle-state equation, by bisection to round-off.

    f(h) = 2 (cl - sqrt(g h)) - (h - hr) sqrt(g (h + hr) / (2 h hr)) is positive at h = hr
    (2 (cl - cr) > 0) and negative at h = hl, and strictly decreasing in between.
    """
    cl = math.sqrt(gravity * depth_left)

    def residual(h):
        jump = (h - depth_right) * math.sqrt(gravity * (h + depth_right) / (2.0 * h * depth_right))
        return 2.0 * (cl - math.sqrt(gravity * h)) - jump

    low, high = depth_right, depth_left
    for _ in range(200):
        middle = 0.5 * (low + high)
        if middle in (low, high):
            break
        if residual(middle) > 0.0:
            low = middle
        else:
            high = middle
    return 0.5 * (low + high)
