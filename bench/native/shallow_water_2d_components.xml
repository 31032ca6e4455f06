<?xml version="1.0"?>
<!-- models/shallow_water_2d.xml written per component, without tensors, <let>, the wall-image
     terms and previous(f): each of those is a field of its own here. The hand-written lake step
     of the native benchmark (bench/native/lake_step.cpp) implements exactly this form, and
     tests/time/lake_rewrite_bitwise_test.cpp checks that the wall-image terms and previous(f)
     are bitwise what these fields do. It differs from the shipped model in one respect: the
     velocity gradient is two vector fields here, so a wall image reflects each row (T L^T),
     where the shipped model's tensor field maps as L T L^T (docs/particles.md).
     shallow_water_2d: depth-averaged shallow-water SPH for wind-driven lakes with solid walls
     (after B. Toth's study with Nauticle). The lake cases in xml_cases/ use it; a case gives the
     geometry (domain, particles on a lattice of spacing dx, walls), the bed and the parameters
     it changes (docs/models.md).
       depth       b_i = sum_j V_j W_ij + sum_j (z_j - z_i) A_j W_ij   (Xia et al. 2013; z up)
       radius      R_i = R0 sqrt(nd0_i / nd_i), nd_i = sum_j W_ij the number density, iterated
                   with b, between R0 and R_cap R0 (Hopkins 2013: with unequal particle volumes R
                   must follow the spacing of the neighbours, not the particle's own area V_i / b_i;
                   never below R0, which keeps the start's time step: in a dense patch a larger R
                   only means more neighbours)
       momentum    dv/dt = -g grad(eta)                 (free-surface difference: well-balanced,
                                                         kernel-gradient corrected, Bonet & Lok 1999)
                           - beta g P(S)                (kernel-sum regularisation: keeps the
                                                         particles ordered; zero while S = 1)
                           + repulsion g Q              (short-range pair repulsion: no pairing;
                                                         zero beyond core sqrt(A), and beyond
                                                         the start's distance to its own image)
                           + r(t) k_v |w| w / b         (wind stress, Dean & Dalrymple; r the ramp)
                           - g n^2 |v| v / b^(4/3)      (Manning, semi-implicit)
                           + D(v)                       (MUSCL-limited artificial viscosity)
       positions   dx/dt = v                            (symplectic Euler, seed eq. 16)
     The walls are mirror images (docs/particles.md): a ghost carries its source's depth, bed and
     free surface (docs/numerics.md, trap 3) and its reflected velocity.
     At a wall the free surface of an image is its source's, carried on along the wall-normal
     surface slope that the normal momentum balance demands (v.n = 0 at the wall, so
     g d(eta)/dn = tau.n / b): an image at offset d from its source carries
     eta_source + r(t) k_v |w| (w.d) / (g b_source); without wind that is the plain mirror of
     trap 3. The ordering term P(S) = sum_j A_j (b_i (S_i - 1) + (b_j^2 / b_i) (S_j - 1)) gradW_ij
     is the force per volume of the potential (1/2) sum_i A_i (b_i (S_i - 1))^2 on the kernel sum
     S_i = sum_j A_j W_ij (docs/validation.md, "Lake model"): the calibrated start has S = 1, so the lake at rest
     feels none of it, while a disordered neighbourhood is pushed back to order.
     Still water at t = 0; the wind, 10 m above the surface, is constant after a linear ramp. -->
<model dimension="2" doc="depth-averaged shallow-water SPH for wind-driven lakes with solid walls">
  <parameters>
    <parameter name="dx" doc="initial particle spacing, m: the spacing of the case's particle lattice (no default: every case sets it)"/>
    <parameter name="hdx" doc="smoothing length over spacing (R0 = 2 hdx dx; at 1.3 the uneven lattice along a curved wall is unstable at rest)">1.6</parameter>
    <parameter name="t_end" doc="end time, s (25 h)">25*3600</parameter>
    <parameter name="frames" doc="output frames after the initial one">10</parameter>
    <parameter name="cfl" doc="dt = cfl min R/(c + |v|)">0.5</parameter>
    <parameter name="g" doc="gravity, m/s^2">9.81</parameter>
    <parameter name="n" doc="Manning coefficient, s/m^(1/3)">0.02</parameter>
    <parameter name="wx" doc="wind 10 m above the surface, east component, m/s">-10</parameter>
    <parameter name="wy" doc="wind, north component, m/s">10</parameter>
    <parameter name="ramp" doc="the wind stress rises linearly over this time, s">10800</parameter>
    <parameter name="wind_speed" doc="|w|, m/s">sqrt(wx^2 + wy^2)</parameter>
    <parameter name="k_v" doc="wind stress coefficient (numerics.md)">wind_speed &lt; 5.6 ? 1.2e-6 : 1.2e-6 + 2.25e-6*(1 - 5.6/wind_speed)^2</parameter>
    <parameter name="alpha" doc="artificial viscosity coefficient">0.5</parameter>
    <parameter name="dissipation" doc="1: artificial viscosity on, 0: off">1</parameter>
    <parameter name="muscl" doc="1: MUSCL-limited pair jumps, 0: plain jumps">1</parameter>
    <parameter name="b_min" doc="depth floor, m">1e-3</parameter>
    <parameter name="R_cap" doc="largest support radius over its initial value">3</parameter>
    <parameter name="repulsion" doc="short-range pair repulsion coefficient (0: off; without it particles pair up and stick to the walls within hours of circulation)">0.1</parameter>
    <parameter name="core" doc="range of the repulsion over the local spacing sqrt((A_i + A_j)/2); below 1, so the start lattice feels none of it">0.5</parameter>
    <parameter name="speed_limit" doc="a depth-averaged speed above this ends the run as a numerical failure (exit code 3): wind-driven currents in these lakes are 0.1-1 m/s, and a run that has left the physics (too long a time step, no dissipation) reaches several m/s">3</parameter>
    <parameter name="beta" doc="kernel-sum regularisation coefficient (0: off; at 1 the ellipse on a 25 %-jittered lattice is unstable at rest)">3</parameter>
    <input name="bed" doc="bed elevation z(x), positive up, m: evaluated at the start and every step (the particles move over the bed); no default: every case sets it"/>
  </parameters>
  <sph kernel="wendland_c2" radius="R" volume="A" pair="i" velocity="v" fluid_volume="V"/>
  <fields>
    <field name="z" doc="bed elevation (positive up), m"/>
    <field name="b" doc="depth, m"/>
    <field name="eta" doc="free surface b + z, m"/>
    <field name="v" type="vector" doc="depth-averaged velocity, m/s"/>
    <field name="V" doc="water volume of the particle, m^3"/>
    <field name="A" doc="plan area V/b, m^2"/>
    <field name="R" doc="support radius, m"/>
    <field name="R0" doc="initial support radius 2 hdx dx, m"/>
    <field name="A0" doc="calibrated initial plan area, m^2"/>
    <field name="S" doc="kernel sum of the plan areas (1 after calibration)"/>
    <field name="nd" doc="number density sum_j W_ij, 1/m^2"/>
    <field name="image0" doc="distance to the own wall image at the start, m (0: none)"/>
    <field name="nd0" doc="number density of the start lattice, 1/m^2"/>
    <field name="R_old" doc="previous iterate of R, m"/>
    <field name="b_target" doc="still-water depth, m"/>
    <field name="gvx" type="vector" doc="gradient of v.x, 1/s"/>
    <field name="gvy" type="vector" doc="gradient of v.y, 1/s"/>
    <field name="home_x" doc="x.x of the particle; a wall image carries its source's, so x_j.x - home_x_j is the image's offset from its source (0 for a particle), m"/>
    <field name="home_y" doc="x.y likewise, m"/>
    <field name="Mxx" doc="kernel-gradient correction matrix M = sum_j A_j gradW_ij (x) (x_j - x_i), xx"/>
    <field name="Mxy" doc="M, xy"/>
    <field name="Myx" doc="M, yx"/>
    <field name="Myy" doc="M, yy"/>
    <field name="ge" type="vector" doc="uncorrected free-surface gradient sum_j A_j (eta_j - eta_i) gradW_ij, images with their wall-normal extrapolation"/>
  </fields>
  <!-- The initial values of every particle set of the case, before the set's own. -->
  <initial field="z">bed</initial>
  <initial field="b_target">-z</initial>
  <initial field="b">b_target</initial>
  <initial field="eta">b + z</initial>
  <initial field="A">dx^2</initial>
  <initial field="V">b*A</initial>
  <initial field="R0">2*hdx*dx</initial>
  <initial field="R">R0</initial>
  <initial field="home_x">x.x</initial>
  <initial field="home_y">x.y</initial>
  <initialise>
    <!-- Kernel-sum bias (docs/numerics.md, trap 2): scale each plan area, with the support radius
         held at R0 = 2 hdx dx, until the kernel sum of the areas is 1 (sum_j A_j W_ij = 1, a
         linear problem solved by the multiplicative iteration A <- A / S). With a flat surface
         the bed-corrected summation is then b_i = -z_i sum_j A_j W_ij = -z_i: the lake starts
         at rest. Near a curved wall the lattice points and their mirror images are unevenly
         spaced, so the areas there range over about 0.5-1.4 dx^2 (the inner lattice: dx^2/1.01);
         the kernel sum would be off by -18 % to +37 % with uniform areas. -->
    <group name="calibrate" max_iterations="400">
      <equation field="S">sum(A_j*W(R_i))</equation>
      <equation field="A">A/S</equation>
      <until><![CDATA[ max_all(abs(S - 1)) < 1e-7 ]]></until>
    </group>
    <group name="volumes">
      <equation field="V">b_target*A</equation>
      <equation field="A0">A</equation>
      <equation field="nd0">sum(W(R_i))</equation>
      <!-- The distance to the particle's own wall image at the start (0 without one; the sum of
           the distances at a corner of a box, where there are three): nearer than that, the
           image repels it. On a curved wall lattice points sit as close as 0.02 dx to the wall,
           and the start must feel no repulsion. -->
      <equation field="image0">sum(((x_i.x - home_x_j)^2 + (x_i.y - home_y_j)^2 == 0)*norm(r_ij))</equation>
    </group>
  </initialise>
  <equations>
    <!-- The bed under each particle where it is now (the particles move over the bed). -->
    <group name="bed">
      <equation field="home_x">x.x</equation>
      <equation field="home_y">x.y</equation>
      <equation field="z">bed</equation>
    </group>
    <!-- Depth by summation with the bed correction, and R = R0 sqrt(nd0/nd) between R0 and a
         cap, iterated together (seed eqs 9-10). -->
    <group name="depth" max_iterations="3">
      <equation field="R_old">R</equation>
      <equation field="nd">sum(W(R_i))</equation>
      <equation field="b">max(sum(V_j*W(R_i)) + sum((z_j - z_i + min(t/ramp, 1)*k_v*wind_speed*((x_j.x - home_x_j)*wx + (x_j.y - home_y_j)*wy)/(g*b_j))*A_j*W(R_i)), b_min)</equation>
      <equation field="A">V/b</equation>
      <equation field="R">min(max(R0*sqrt(nd0/nd), R0), R_cap*R0)</equation>
      <!-- eta here, not in slopes: every pair sum of slopes reads eta_j, so computing it there
           would split that group into two pair passes. -->
      <equation field="eta">b + z</equation>
      <until><![CDATA[ max_all(abs(R - R_old)/R) < 1e-4 ]]></until>
    </group>
    <!-- The free-surface gradient, kernel-gradient corrected (Bonet & Lok 1999) and written out
         so that a wall image j can carry its source's eta on along the wall-normal slope
         r(t) k_v |w| (w . d_j) / (g b_j), d_j = x_j - home_j its offset from its source. -->
    <group name="slopes">
      <equation field="S">sum(A_j*W(R_i))</equation>
      <equation field="Mxx">-sum(A_j*gradW(R_i).x*r_ij.x)</equation>
      <equation field="Mxy">-sum(A_j*gradW(R_i).x*r_ij.y)</equation>
      <equation field="Myx">-sum(A_j*gradW(R_i).y*r_ij.x)</equation>
      <equation field="Myy">-sum(A_j*gradW(R_i).y*r_ij.y)</equation>
      <equation field="ge"><![CDATA[
        sum(A_j*(eta_j - eta_i
                 + min(t/ramp, 1)*k_v*wind_speed*((x_j.x - home_x_j)*wx + (x_j.y - home_y_j)*wy)/(g*b_j))
            *gradW(R_i))
      ]]></equation>
      <equation field="gvx">grad(v.x)</equation>
      <equation field="gvy">grad(v.y)</equation>
    </group>
    <!-- Momentum with the friction semi-implicit: v_new = (v + dt F) / (1 + dt g n^2 |v| / b^(4/3)).
         F: the corrected free-surface gradient M^-1 ge; the kernel-sum regularisation; the wind;
         the viscosity.
         The viscosity is that of dam_break_1d.xml (alpha c_ij h_ij (V_j / b_ij) mu_ij gradW_ij
         on the MUSCL-reconstructed jump). -->
    <group name="momentum">
      <equation field="v"><![CDATA[
        (v + dt*(
            -g*vec(Myy*ge.x - Mxy*ge.y, Mxx*ge.y - Myx*ge.x)/(Mxx*Myy - Mxy*Myx)
            - beta*g*sum(A_j*(b_i*(S_i - 1) + b_j^2/b_i*(S_j - 1))*gradW(R_i))
            + repulsion*g*sum(V_j/(0.5*(V_i + V_j))*0.5*(b_i + b_j)/sqrt(0.5*(A_i + A_j))
                              *max(1 - norm(r_ij)/(image0_i > 0 && (x_i.x - home_x_j)^2 + (x_i.y - home_y_j)^2 == 0
                                                   ? min(image0_i, core*sqrt(0.5*(A_i + A_j)))
                                                   : core*sqrt(0.5*(A_i + A_j))), 0)^2
                              *r_ij/(norm(r_ij) + 1e-9))
            + min(t/ramp, 1)*k_v*wind_speed*vec(wx, wy)/b
            + dissipation*alpha*sum(
                V_j/(0.5*(b_i + b_j))*0.5*(sqrt(g*b_i) + sqrt(g*b_j))*0.25*(R_i + R_j)
                *min(dot(v_i - v_j, r_ij)
                     - muscl*0.5*(minmod(r_ij.x*dot(r_ij, gvx_i) + r_ij.y*dot(r_ij, gvy_i), dot(v_i - v_j, r_ij))
                                  + minmod(r_ij.x*dot(r_ij, gvx_j) + r_ij.y*dot(r_ij, gvy_j), dot(v_i - v_j, r_ij))), 0)
                /(dot(r_ij, r_ij) + 0.000625*(R_i + R_j)^2)
                *gradW(R_i))))
        /(1 + dt*g*n^2*norm(v)/b^(4/3))
      ]]></equation>
    </group>
    <group name="move">
      <rate field="x">v</rate>
    </group>
  </equations>
  <!-- A run whose speeds leave the physics is a numerical failure, not a result. -->
  <limit field="v" max="speed_limit"/>
  <integrator scheme="symplectic_euler" end_time="t_end">
    <time_step>cfl*min_all(R/(sqrt(g*b) + norm(v)))</time_step>
  </integrator>
  <output frames="frames" fields="b, v, eta, z, V, R"/>
</model>
