#pragma once
/// \file
/// \brief Exact solutions of the shallow-water equations used to validate the shipped cases:
/// Stoker's wet dam break, Ritter's dry dam break, and Thacker's moving-shoreline solutions (the
/// planar surface in a 2D paraboloid and the planar surface in a 1D parabola).
///
/// Notation of docs/numerics.md: depth b (here `depth`), bed elevation z (positive up), free
/// surface eta = b + z, depth-averaged velocity, gravity g. The formulas are written out next to
/// each member; the dam-break check values of docs/numerics.md ("Exact solutions") are tested in
/// exact_solutions_test.cpp.
/// Constructors throw std::invalid_argument on parameters outside their domain (hl <= hr, ...):
/// those are programming errors in a test, not user input.
#include <array>
#include <vector>

namespace seiche::test_support {

/// \brief Depth and velocity of a 1D flow at one point.
struct FlowState1D {
  double depth = 0.0;
  double velocity = 0.0;
};

/// \brief A 1D Riemann problem at rest: depth `depth_left` for x < `dam_position`, `depth_right`
/// beyond (0 for a dry bed), both at rest at t = 0.
struct DamBreakSetup {
  double depth_left = 1.0;
  double depth_right = 0.5;
  double dam_position = 1.0;
  double gravity = 9.81;
};

/// \brief Stoker's solution of the wet dam break (hl > hr > 0): a rarefaction fan to the left,
/// a constant middle state (h_m, u_m) and a shock of speed s to the right.
///
/// With cl = sqrt(g hl) the middle celerity c_m = sqrt(g h_m) solves (Stoker 1957; Toro 2001,
/// "Shock-capturing methods for free-surface shallow flows", sec. 10.3)
///     2 (cl - c_m) = (h_m - hr) sqrt(g (h_m + hr) / (2 h_m hr)),
/// u_m = 2 (cl - c_m), s = h_m u_m / (h_m - hr). With xi = (x - x0)/t: h = hl for xi < -cl;
/// h = (2 cl - xi)^2 / (9 g), u = 2 (cl + xi)/3 in the fan -cl <= xi < u_m - c_m; h = h_m, u = u_m
/// up to xi = s; h = hr, u = 0 beyond.
class StokerSolution {
 public:
  explicit StokerSolution(const DamBreakSetup& setup);

  double middle_depth() const { return middle_depth_; }
  double middle_velocity() const { return middle_velocity_; }
  double middle_celerity() const { return middle_celerity_; }
  double shock_speed() const { return shock_speed_; }

  /// The exact state at (x, t); the initial state for t <= 0.
  FlowState1D at(double x, double t) const;
  double depth(double x, double t) const { return at(x, t).depth; }
  double velocity(double x, double t) const { return at(x, t).velocity; }
  /// Where the solution is not smooth at time t: fan head, fan tail, shock (ascending).
  std::vector<double> kinks(double t) const;

 private:
  DamBreakSetup setup_;
  double celerity_left_;
  double middle_celerity_;
  double middle_depth_;
  double middle_velocity_;
  double shock_speed_;
};

/// \brief Ritter's solution of the dam break onto a dry bed: the fan of Stoker's solution runs to
/// the front xi = 2 cl (h -> 0 there), dry beyond (Ritter 1892; Toro 2001, sec. 10.4).
class RitterSolution {
 public:
  explicit RitterSolution(const DamBreakSetup& setup);  ///< setup.depth_right is ignored (0)

  FlowState1D at(double x, double t) const;
  double depth(double x, double t) const { return at(x, t).depth; }
  double velocity(double x, double t) const { return at(x, t).velocity; }
  /// The wet/dry front x0 + 2 cl t.
  double front_position(double t) const;
  /// Fan head and front (ascending).
  std::vector<double> kinks(double t) const;

 private:
  DamBreakSetup setup_;
  double celerity_left_;
};

/// \brief Parameters of Thacker's planar surface in a paraboloid (SWASHES, Delestre et al. 2013,
/// "planar surface in a paraboloid"; Thacker 1981).
struct ThackerPlanarSetup {
  double radius = 1.0;        ///< a: radius of the bowl at z = 0
  double depth_centre = 0.1;  ///< h0: depth of the bowl's centre below z = 0
  double amplitude = 0.5;     ///< eta: radius of the circle the water's centre moves on
  double centre_x = 2.0;      ///< the bowl's centre (L/2 in SWASHES, L = 4)
  double centre_y = 2.0;
  double gravity = 9.81;
};

/// \brief Thacker's 2D periodic solution without friction: the water is a paraboloid lens with a
/// planar surface whose centre circles the bowl's centre; the shoreline is a circle of radius a.
///
/// Bed z = -h0 (1 - r^2/a^2), r measured from the centre (X, Y). With omega = sqrt(2 g h0)/a:
///     h = max(0, (eta h0/a^2) (2 X cos(omega t) + 2 Y sin(omega t) - eta) - z),
///     u = -eta omega sin(omega t), v = eta omega cos(omega t) where wet.
/// Equivalently h = (h0/a^2) (a^2 - |P - eta (cos, sin)(omega t)|^2): a rigid lens of volume
/// pi h0 a^2 / 2 translating on a circle, which is what the shoreline functions use.
class ThackerPlanarSolution {
 public:
  explicit ThackerPlanarSolution(const ThackerPlanarSetup& setup);

  double angular_frequency() const { return omega_; }
  double period() const;
  double bed(double x, double y) const;
  double depth(double x, double y, double t) const;
  double free_surface(double x, double y, double t) const;  ///< eta = b + z where wet
  /// The (uniform) velocity where wet, zero where dry.
  std::array<double, 2> velocity(double x, double y, double t) const;
  /// The centre of the circular shoreline at time t (its radius is `shoreline_radius`).
  std::array<double, 2> shoreline_centre(double t) const;
  double shoreline_radius() const { return setup_.radius; }
  /// The water volume pi h0 a^2 / 2 (constant in time).
  double volume() const;

 private:
  ThackerPlanarSetup setup_;
  double omega_;
};

/// \brief Parameters of Thacker's 1D planar surface in a parabola (SWASHES, Delestre et al. 2013,
/// "planar surface in a parabola without friction"; Thacker 1981).
struct ThackerBowlSetup {
  double radius = 1.0;        ///< a: half-width of the parabola at z = 0
  double depth_centre = 0.5;  ///< h0
  double speed = 0.5;         ///< B: amplitude of the (uniform) velocity
  double centre = 2.0;        ///< L/2
  double gravity = 9.81;
};

/// \brief Thacker's 1D periodic solution: a parabolic water body in the bowl
/// z = h0 (X^2/a^2 - 1), X = x - centre, oscillating rigidly with a planar (tilting) surface.
///
/// With omega = sqrt(2 g h0)/a: u = B sin(omega t) where wet and
///     h = max(0, h0 - (h0/a^2) (X + (B/omega) cos(omega t))^2),
/// i.e. the wet interval is X in [-B cos(omega t)/omega - a, -B cos(omega t)/omega + a]. (Derived
/// from the SWE with a uniform velocity: u' = -g d(eta)/dx with a planar eta; the tests check it
/// satisfies both equations by finite differences.)
class ThackerBowlSolution {
 public:
  explicit ThackerBowlSolution(const ThackerBowlSetup& setup);

  double angular_frequency() const { return omega_; }
  double period() const;
  double bed(double x) const;
  FlowState1D at(double x, double t) const;
  double depth(double x, double t) const { return at(x, t).depth; }
  double velocity(double x, double t) const { return at(x, t).velocity; }
  /// The two shoreline positions (left, right) at time t.
  std::array<double, 2> shorelines(double t) const;
  /// The water volume per unit width, 4 h0 a / 3 (constant).
  double volume() const;

 private:
  ThackerBowlSetup setup_;
  double omega_;
};

}  // namespace seiche::test_support
