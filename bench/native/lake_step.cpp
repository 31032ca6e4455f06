/// \file
/// \brief The hand-written lake step. THE EQUATIONS, as xml_cases/lake_ellipse.xml writes them
/// (update this block and the code under it together when the case changes; the benchmark
/// fails when they disagree with the compiled plan). With r(t) = min(t/ramp, 1) and the wall
/// images' surface extrapolation s_j = r(t)*k_v*wind_speed*((x_j.x - home_x_j)*wx
/// + (x_j.y - home_y_j)*wy)/(g*b_j) (0 for a real particle, whose home is where it is):
///
///   bed:       home_x = x.x,  home_y = x.y
///              z = 2e-6*(x.x^2 + (x.y/2)^2) - 2
///   depth:     (at most max_iterations = 3, until max_all(abs(R - R_old)/R) < 1e-4)
///              R_old = R
///              nd = sum(W(R_i))
///              b = max(sum(V_j*W(R_i)) + sum((z_j - z_i + s_j)*A_j*W(R_i)), b_min)
///              A = V/b
///              R = min(max(R0*sqrt(nd0/nd), R0), R_cap*R0)
///   slopes:    eta = b + z
///              S = sum(A_j*W(R_i))
///              Mxx = -sum(A_j*gradW(R_i).x*r_ij.x), Mxy = -sum(A_j*gradW(R_i).x*r_ij.y),
///              Myx = -sum(A_j*gradW(R_i).y*r_ij.x), Myy = -sum(A_j*gradW(R_i).y*r_ij.y)
///              ge = sum(A_j*(eta_j - eta_i + s_j)*gradW(R_i))
///              gvx = grad(v.x),  gvy = grad(v.y)
///   momentum:  v = (v + dt*(
///                    -g*vec(Myy*ge.x - Mxy*ge.y, Mxx*ge.y - Myx*ge.x)/(Mxx*Myy - Mxy*Myx)
///                    - beta*g*sum(A_j*(b_i*(S_i - 1) + b_j^2/b_i*(S_j - 1))*gradW(R_i))
///                    + repulsion*g*sum(V_j/(0.5*(V_i + V_j))*0.5*(b_i + b_j)/sqrt(0.5*(A_i + A_j))
///                        *max(1 - norm(r_ij)/(image0_i > 0 && (x_i.x - home_x_j)^2 + (x_i.y - home_y_j)^2 == 0
///                                             ? min(image0_i, core*sqrt(0.5*(A_i + A_j)))
///                                             : core*sqrt(0.5*(A_i + A_j))), 0)^2
///                        *r_ij/(norm(r_ij) + 1e-9))
///                    + r(t)*k_v*wind_speed*vec(wx, wy)/b
///                    + dissipation*alpha*sum(
///                        V_j/(0.5*(b_i + b_j))*0.5*(sqrt(g*b_i) + sqrt(g*b_j))*0.25*(R_i + R_j)
///                        *min(dot(v_i - v_j, r_ij)
///                             - muscl*0.5*(
///                                 minmod(r_ij.x*dot(r_ij, gvx_i) + r_ij.y*dot(r_ij, gvy_i),
///                                        dot(v_i - v_j, r_ij))
///                                 + minmod(r_ij.x*dot(r_ij, gvx_j) + r_ij.y*dot(r_ij, gvy_j),
///                                          dot(v_i - v_j, r_ij))), 0)
///                        /(dot(r_ij, r_ij) + 0.000625*(R_i + R_j)^2)
///                        *gradW(R_i))))
///                  /(1 + dt*g*n^2*norm(v)/b^(4/3))
///   move:      dx/dt = v                 (symplectic Euler: x += dt v with the new v)
///
/// with <sph kernel="wendland_c2" radius="R" volume="A" pair="i">: W and gradW at R_i, and
/// grad(f)_i = sum_j A_j (f_j - f_i) gradW_ij (operators.cpp, seed eq. 6).
/// Ghosts (mirror images across the wall's local tangent) copy scalars and reflect vectors; the
/// compiled grad(v.x) reads v.x at j from the field, so at a ghost j it is the reflected velocity's
/// component, as in the dissipation. The code below does the same.
///
/// Where the code differs in form (not in result) from the plan: the per-particle values read at
/// j (s_j, sqrt(g b_j), the grad operands) are computed once per particle, ghosts included, and
/// eta = b + z is computed just before the slopes pass (the case computes it at the end of each
/// depth iteration; the values are the same), so the slopes group is one pass, as in the plan.
#include "lake_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "wendland_c2_2d.hpp"

namespace seiche::bench {
namespace {

/// The argument of smaller magnitude when both have the same sign, else 0 (van Leer 1979).
inline double minmod(double a, double b) {
  if (a * b > 0.0) return std::abs(a) < std::abs(b) ? a : b;
  return 0.0;
}

/// The depth group's convergence tolerance (the case's `until`).
constexpr double kRadiusTolerance = 1e-4;
/// The softening of the viscosity's 1/r^2, times (R_i + R_j)^2 (the case's literal).
constexpr double kSoftening = 0.000625;
/// The repulsion's guard against r = 0 in r_ij / |r_ij| (the case's literal).
constexpr double kDirectionGuard = 1e-9;

}  // namespace

NativeLakeStep::NativeLakeStep(CaseHarness& harness)
    : harness_(harness),
      search_(harness.model().dimension),
      g_(harness.parameter("g")),
      manning_(harness.parameter("n")),
      wind_x_(harness.parameter("wx")),
      wind_y_(harness.parameter("wy")),
      ramp_(harness.parameter("ramp")),
      wind_coefficient_(harness.parameter("k_v")),
      wind_speed_(harness.parameter("wind_speed")),
      alpha_(harness.parameter("alpha")),
      dissipation_(harness.parameter("dissipation")),
      muscl_(harness.parameter("muscl")),
      depth_floor_(harness.parameter("b_min")),
      radius_cap_(harness.parameter("R_cap")),
      ordering_(harness.parameter("beta")),
      repulsion_(harness.parameter("repulsion")),
      core_(harness.parameter("core")),
      max_depth_iterations_(harness.group("depth").max_iterations),
      bed_(harness.field("z")),
      depth_(harness.field("b")),
      surface_(harness.field("eta")),
      velocity_(harness.field("v")),
      volume_(harness.field("V")),
      area_(harness.field("A")),
      radius_(harness.field("R")),
      initial_radius_(harness.field("R0")),
      number_density_(harness.field("nd")),
      image_distance_(harness.field("image0")),
      initial_number_density_(harness.field("nd0")),
      old_radius_(harness.field("R_old")),
      velocity_x_gradient_(harness.field("gvx")),
      velocity_y_gradient_(harness.field("gvy")),
      home_x_(harness.field("home_x")),
      home_y_(harness.field("home_y")),
      kernel_sum_(harness.field("S")),
      m_xx_(harness.field("Mxx")),
      m_xy_(harness.field("Mxy")),
      m_yx_(harness.field("Myx")),
      m_yy_(harness.field("Myy")),
      surface_gradient_(harness.field("ge")) {
  search_.set_domain(harness.model().domain_lower.data(), harness.model().domain_upper.data());
}

void NativeLakeStep::step(int threads) {
  bed(threads);
  depth_iterations_ = 0;
  while (depth_iterations_ < max_depth_iterations_) {
    ++depth_iterations_;
    if (depth_iteration(threads) < kRadiusTolerance) break;
  }
  slopes(threads);
  momentum_and_move(threads);
}

/// Where the executor rebuilds: before a pair pass, when x or R changed since the last build.
void NativeLakeStep::ensure_lists(int threads) {
  if (lists_valid_) return;
  ParticleStore& store = harness_.store();
  if (GhostBoundary* walls = harness_.walls()) {
    walls->rebuild(store, radius_);
    search_.set_pair_filter(walls->pair_filter());
  }
  search_.set_threads(threads);
  search_.build(store, radius_);
  lists_valid_ = true;
}

/// The compiler lowers x^2 to x*x (src/expr/code_builder.cpp), so the bed is written with x*x.
void NativeLakeStep::bed(int threads) {
  ParticleStore& store = harness_.store();
  const double *x = store.component(store.position(), 0), *y = store.component(store.position(), 1);
  double *z = store.component(bed_, 0), *home_x = store.component(home_x_, 0),
         *home_y = store.component(home_y_, 0);
  const long n = static_cast<long>(store.real_count());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    home_x[i] = x[i];
    home_y[i] = y[i];
    const double half_y = y[i] / 2.0;
    z[i] = 2e-6 * (x[i] * x[i] + half_y * half_y) - 2.0;
  }
}

void NativeLakeStep::compute_wall_offsets(int threads) {
  ParticleStore& store = harness_.store();
  const double *x = store.component(store.position(), 0), *y = store.component(store.position(), 1);
  const double *home_x = store.component(home_x_, 0), *home_y = store.component(home_y_, 0),
               *b = store.component(depth_, 0);
  wall_offset_.resize(store.size());
  double* offset = wall_offset_.data();
  const double ramped = std::min(harness_.time() / ramp_, 1.0) * wind_coefficient_ * wind_speed_;
  const double wx = wind_x_, wy = wind_y_, g = g_;
  const long count = static_cast<long>(store.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long k = 0; k < count; ++k)
    offset[k] = ramped * ((x[k] - home_x[k]) * wx + (y[k] - home_y[k]) * wy) / (g * b[k]);
}

double NativeLakeStep::depth_iteration(int threads) {
  namespace kernel = wendland_c2_2d;
  ensure_lists(threads);
  compute_wall_offsets(threads);
  ParticleStore& store = harness_.store();
  const NeighbourList& list = search_.list();
  const std::uint64_t* offsets = list.offsets.data();
  const std::uint32_t* neighbours = list.neighbours.data();
  const double *x = store.component(store.position(), 0), *y = store.component(store.position(), 1);
  const double *z = store.component(bed_, 0), *volume = store.component(volume_, 0),
               *area = store.component(area_, 0),
               *initial_radius = store.component(initial_radius_, 0),
               *initial_number_density = store.component(initial_number_density_, 0);
  const double* offset = wall_offset_.data();
  // R and R_old are read at i only: written in place. A and b are read at j: fresh arrays.
  double *radius = store.component(radius_, 0), *old_radius = store.component(old_radius_, 0),
         *number_density = store.component(number_density_, 0);
  next_area_.resize(store.size());
  next_depth_.resize(store.size());
  double *next_area = next_area_.data(), *next_depth = next_depth_.data();
  const double floor = depth_floor_, cap = radius_cap_;
  const long n = static_cast<long>(store.real_count());
  double largest_change = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : largest_change)
  for (long i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i], ri = radius[i];
    const double inverse_radius = 1.0 / ri;
    const double value_scale = kernel::value_scale(inverse_radius);
    double count_sum = 0.0, volume_sum = 0.0, bed_sum = 0.0;
    for (std::uint64_t p = offsets[i]; p < offsets[i + 1]; ++p) {
      const std::uint32_t j = neighbours[p];
      const double dx = xi - x[j], dy = yi - y[j];
      const double distance = std::sqrt(dx * dx + dy * dy);
      const double t = kernel::support_fraction(distance, inverse_radius);
      const double w = value_scale * kernel::value(t, kernel::q_of(distance, inverse_radius));
      count_sum += w;
      volume_sum += volume[j] * w;
      bed_sum += (z[j] - zi + offset[j]) * area[j] * w;
    }
    const double b = std::max(volume_sum + bed_sum, floor);
    const double a = volume[i] / b;
    const double r = std::min(
        std::max(initial_radius[i] * std::sqrt(initial_number_density[i] / count_sum),
                 initial_radius[i]),
        cap * initial_radius[i]);
    old_radius[i] = ri;
    number_density[i] = count_sum;
    next_depth[i] = b;
    next_area[i] = a;
    radius[i] = r;
    largest_change = std::max(largest_change, std::abs(r - ri) / r);
  }
  store.component_array(area_, 0).swap(next_area_);
  store.component_array(depth_, 0).swap(next_depth_);
  lists_valid_ = false;  // R changed
  return largest_change;
}

void NativeLakeStep::slopes(int threads) {
  namespace kernel = wendland_c2_2d;
  ParticleStore& store = harness_.store();
  ensure_lists(threads);
  compute_wall_offsets(threads);
  const std::size_t real = store.real_count(), all = store.size();
  // eta = b + z at every particle and ghost (a ghost's b and z are its source's, so this is the
  // source's eta, which the executor copies into the ghost); the operands of grad(v.x), grad(v.y):
  // v at real particles and the reflected v at ghosts.
  {
    const double *b = store.component(depth_, 0), *z = store.component(bed_, 0);
    double* eta = store.component(surface_, 0);
    const long count = static_cast<long>(all);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long k = 0; k < count; ++k) eta[k] = b[k] + z[k];
    for (int c = 0; c < 2; ++c) {
      const double* v = store.component(velocity_, c);
      grad_operand_[c].assign(v, v + all);
    }
  }
  const NeighbourList& list = search_.list();
  const std::uint64_t* offsets = list.offsets.data();
  const std::uint32_t* neighbours = list.neighbours.data();
  const double *x = store.component(store.position(), 0), *y = store.component(store.position(), 1);
  const double *area = store.component(area_, 0), *radius = store.component(radius_, 0),
               *eta = store.component(surface_, 0), *offset = wall_offset_.data();
  const double *ux = grad_operand_[0].data(), *uy = grad_operand_[1].data();
  // Read at i only in this pass: written in place.
  double *kernel_sum = store.component(kernel_sum_, 0), *m_xx = store.component(m_xx_, 0),
         *m_xy = store.component(m_xy_, 0), *m_yx = store.component(m_yx_, 0),
         *m_yy = store.component(m_yy_, 0), *ge_x = store.component(surface_gradient_, 0),
         *ge_y = store.component(surface_gradient_, 1);
  double *gvx_x = store.component(velocity_x_gradient_, 0),
         *gvx_y = store.component(velocity_x_gradient_, 1),
         *gvy_x = store.component(velocity_y_gradient_, 0),
         *gvy_y = store.component(velocity_y_gradient_, 1);
  const long n = static_cast<long>(real);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], etai = eta[i], uxi = ux[i], uyi = uy[i];
    const double inverse_radius = 1.0 / radius[i];
    const double value_scale = kernel::value_scale(inverse_radius);
    const double gradient_scale = kernel::gradient_scale(inverse_radius);
    double sum_s = 0.0, sxx = 0.0, sxy = 0.0, syx = 0.0, syy = 0.0, sge_x = 0.0, sge_y = 0.0;
    double gxx = 0.0, gxy = 0.0, gyx = 0.0, gyy = 0.0;
    for (std::uint64_t p = offsets[i]; p < offsets[i + 1]; ++p) {
      const std::uint32_t j = neighbours[p];
      const double rx = xi - x[j], ry = yi - y[j];
      const double distance = std::sqrt(rx * rx + ry * ry);
      const double t = kernel::support_fraction(distance, inverse_radius);
      const double w = value_scale * kernel::value(t, kernel::q_of(distance, inverse_radius));
      const double factor = gradient_scale * kernel::gradient_over_q(t);
      const double gradient_x = factor * rx, gradient_y = factor * ry;
      const double aj = area[j];
      sum_s += aj * w;
      sxx += aj * gradient_x * rx;
      sxy += aj * gradient_x * ry;
      syx += aj * gradient_y * rx;
      syy += aj * gradient_y * ry;
      const double surface = aj * (eta[j] - etai + offset[j]);
      sge_x += surface * gradient_x;
      sge_y += surface * gradient_y;
      const double weight_x = aj * (ux[j] - uxi), weight_y = aj * (uy[j] - uyi);
      gxx += weight_x * gradient_x;
      gxy += weight_x * gradient_y;
      gyx += weight_y * gradient_x;
      gyy += weight_y * gradient_y;
    }
    kernel_sum[i] = sum_s;
    m_xx[i] = -sxx;
    m_xy[i] = -sxy;
    m_yx[i] = -syx;
    m_yy[i] = -syy;
    ge_x[i] = sge_x;
    ge_y[i] = sge_y;
    gvx_x[i] = gxx;
    gvx_y[i] = gxy;
    gvy_x[i] = gyx;
    gvy_y[i] = gyy;
  }
  // The momentum pass reads S and the velocity gradients at j: into the ghosts (the gradients
  // reflected, as vectors).
  if (GhostBoundary* walls = harness_.walls())
    walls->refresh(store, {kernel_sum_, velocity_x_gradient_, velocity_y_gradient_});
}

void NativeLakeStep::momentum_and_move(int threads) {
  namespace kernel = wendland_c2_2d;
  ParticleStore& store = harness_.store();
  ensure_lists(threads);  // valid since slopes: nothing moved
  const NeighbourList& list = search_.list();
  const std::uint64_t* offsets = list.offsets.data();
  const std::uint32_t* neighbours = list.neighbours.data();
  const std::size_t all = store.size();
  const double *x = store.component(store.position(), 0), *y = store.component(store.position(), 1);
  const double *b = store.component(depth_, 0), *vx = store.component(velocity_, 0),
               *vy = store.component(velocity_, 1), *volume = store.component(volume_, 0),
               *area = store.component(area_, 0), *radius = store.component(radius_, 0),
               *kernel_sum = store.component(kernel_sum_, 0),
               *image_distance = store.component(image_distance_, 0),
               *home_x = store.component(home_x_, 0), *home_y = store.component(home_y_, 0);
  const double *m_xx = store.component(m_xx_, 0), *m_xy = store.component(m_xy_, 0),
               *m_yx = store.component(m_yx_, 0), *m_yy = store.component(m_yy_, 0),
               *ge_x = store.component(surface_gradient_, 0),
               *ge_y = store.component(surface_gradient_, 1);
  const double *gvx_x = store.component(velocity_x_gradient_, 0),
               *gvx_y = store.component(velocity_x_gradient_, 1),
               *gvy_x = store.component(velocity_y_gradient_, 0),
               *gvy_y = store.component(velocity_y_gradient_, 1);
  celerity_.resize(all);
  double* celerity = celerity_.data();
  const long n = static_cast<long>(store.real_count()), count = static_cast<long>(all);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long k = 0; k < count; ++k) celerity[k] = std::sqrt(g_ * b[k]);

  for (int c = 0; c < 2; ++c) {
    next_velocity_[c].resize(all);
    next_position_[c].resize(all);
  }
  double *new_vx = next_velocity_[0].data(), *new_vy = next_velocity_[1].data();
  double *new_x = next_position_[0].data(), *new_y = next_position_[1].data();
  const double dt = harness_.time_step(), g = g_, muscl_half = muscl_ * 0.5;
  const double wind_factor =
      std::min(harness_.time() / ramp_, 1.0) * wind_coefficient_ * wind_speed_;
  const double wind_x = wind_factor * wind_x_, wind_y = wind_factor * wind_y_;
  const double viscosity = dissipation_ * alpha_, ordering = ordering_ * g_,
               repulsion = repulsion_ * g_, core = core_;
  const double friction = dt * g * (manning_ * manning_);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], bi = b[i], vxi = vx[i], vyi = vy[i], ri = radius[i],
                 ci = celerity[i], si = kernel_sum[i], volume_i = volume[i], area_i = area[i],
                 image_i = image_distance[i];
    const double gxx = gvx_x[i], gxy = gvx_y[i], gyx = gvy_x[i], gyy = gvy_y[i];
    const double inverse_radius = 1.0 / ri;
    const double gradient_scale = kernel::gradient_scale(inverse_radius);
    double order_x = 0.0, order_y = 0.0;      // the kernel-sum regularisation sum
    double repel_x = 0.0, repel_y = 0.0;      // the short-range repulsion sum
    double viscous_x = 0.0, viscous_y = 0.0;  // the dissipation sum
    for (std::uint64_t p = offsets[i]; p < offsets[i + 1]; ++p) {
      const std::uint32_t j = neighbours[p];
      const double rx = xi - x[j], ry = yi - y[j];
      const double squared = rx * rx + ry * ry;
      const double distance = std::sqrt(squared);
      const double t = kernel::support_fraction(distance, inverse_radius);
      const double factor = gradient_scale * kernel::gradient_over_q(t);
      const double gradient_x = factor * rx, gradient_y = factor * ry;
      const double order = area[j] * (bi * (si - 1.0) + b[j] * b[j] / bi * (kernel_sum[j] - 1.0));
      order_x += order * gradient_x;
      order_y += order * gradient_y;
      const double spacing = std::sqrt(0.5 * (area_i + area[j]));
      // j is i's own wall image when it carries i's position as its home.
      const double home_dx = xi - home_x[j], home_dy = yi - home_y[j];
      const bool own_image = home_dx * home_dx + home_dy * home_dy == 0.0;
      const double reach = image_i > 0.0 && own_image ? std::min(image_i, core * spacing)
                                                      : core * spacing;
      const double overlap = std::max(1.0 - distance / reach, 0.0);
      const double repel = volume[j] / (0.5 * (volume_i + volume[j])) * 0.5 * (bi + b[j]) /
                           spacing * (overlap * overlap);
      const double guarded = distance + kDirectionGuard;
      repel_x += repel * rx / guarded;
      repel_y += repel * ry / guarded;
      const double approach = (vxi - vx[j]) * rx + (vyi - vy[j]) * ry;
      const double jump_i = rx * (gxx * rx + gxy * ry) + ry * (gyx * rx + gyy * ry);
      const double jump_j =
          rx * (gvx_x[j] * rx + gvx_y[j] * ry) + ry * (gvy_x[j] * rx + gvy_y[j] * ry);
      const double limited = std::min(
          approach - muscl_half * (minmod(jump_i, approach) + minmod(jump_j, approach)), 0.0);
      const double radius_sum = ri + radius[j];
      const double coefficient = volume[j] / (0.5 * (bi + b[j])) * 0.5 * (ci + celerity[j]) * 0.25 *
                                 radius_sum * limited /
                                 (squared + kSoftening * (radius_sum * radius_sum));
      viscous_x += coefficient * gradient_x;
      viscous_y += coefficient * gradient_y;
    }
    // The corrected free-surface gradient M^-1 ge (Cramer's rule).
    const double determinant = m_xx[i] * m_yy[i] - m_xy[i] * m_yx[i];
    const double surface_x = -g * (m_yy[i] * ge_x[i] - m_xy[i] * ge_y[i]) / determinant;
    const double surface_y = -g * (m_xx[i] * ge_y[i] - m_yx[i] * ge_x[i]) / determinant;
    const double force_x = surface_x - ordering * order_x + repulsion * repel_x + wind_x / bi +
                           viscosity * viscous_x;
    const double force_y = surface_y - ordering * order_y + repulsion * repel_y + wind_y / bi +
                           viscosity * viscous_y;
    const double denominator =
        1.0 + friction * std::sqrt(vxi * vxi + vyi * vyi) / std::pow(bi, 4.0 / 3.0);
    const double next_x = (vxi + dt * force_x) / denominator;
    const double next_y = (vyi + dt * force_y) / denominator;
    new_vx[i] = next_x;
    new_vy[i] = next_y;
    new_x[i] = xi + dt * next_x;  // move: dx/dt = v, with the new v
    new_y[i] = yi + dt * next_y;
  }
  for (int c = 0; c < 2; ++c) {
    store.component_array(velocity_, c).swap(next_velocity_[c]);
    store.component_array(store.position(), c).swap(next_position_[c]);
  }
  if (GhostBoundary* walls = harness_.walls()) walls->confine(store, velocity_);
  lists_valid_ = false;  // the particles moved
}

}  // namespace seiche::bench
