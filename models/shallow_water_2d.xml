<?xml version="1.0"?>
<!-- shallow_water_2d: depth-averaged shallow-water SPH for wind-driven lakes with solid walls
     (after B. Toth's study with Nauticle). The lake cases in xml_cases/ use it; a case gives the
     geometry (domain, particles on a lattice of spacing dx, walls), the bed and the parameters
     it changes (docs/models.md).
       depth       b_i = sum_j V_j W_ij + sum_j (z_j - z_i) A_j W_ij   (Xia et al. 2013; z up)
       radius      R_i = R0 sqrt(nd0_i / nd_i), nd_i = sum_j W_ij the number density of the
                   step's depth pass, for the next step (the fixed point R = f(nd(R)) is approached
                   one step at a time: one depth pass a step), between R0 and R_cap R0
                   (Hopkins 2013: with unequal particle volumes R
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
                           - f k x v                    (Coriolis, f-plane, coriolis = 1:
                                                         an exact rotation of v by f dt)
       tracer      d(conc)/dt = (1/b) div(b kappa grad conc) + conc_source
                                                        (antisymmetric pair fluxes, none
                                                         with wall images; off with kappa = 0)
       positions   dx/dt = v                            (symplectic Euler, seed eq. 16)
     The walls are mirror images (docs/particles.md): a ghost carries its source's depth, bed and
     free surface (docs/numerics.md, trap 3) and its reflected velocity.
     At a wall the free surface of an image is its source's, carried on along the wall-normal
     surface slope that the normal momentum balance demands (v.n = 0 at the wall, so
     g d(eta)/dn = tau.n / b): an image at offset d from its source carries
     eta_source + tau.d / (g b_source), tau = r(t) k_v |w| w the wind stress (the input
     wind_stress); without wind that is the plain mirror of trap 3. The ordering term
     g P(S) = g sum_j A_j (b_i (S_i - 1) + (b_j^2 / b_i) (S_j - 1)) gradW_ij is the gradient in x_i,
     over the volume V_i, of the potential energy (1/2) g sum_i A_i (b_i (S_i - 1))^2 of the
     surface error b (S - 1) of the kernel sum S_i = sum_j A_j W_ij (areas, depths and radii held,
     the neighbour's kernel taken at R_i; docs/validation.md, "Lake model"): conservative over
     any bed, it cannot feed a disturbance where the depth changes between neighbours. The
     calibrated start has S = 1, so the lake at rest
     feels none of it, while a disordered neighbourhood is pushed back to order.
     Still water at t = 0; the wind, 10 m above the surface, is constant after a linear ramp. -->
<model dimension="2" doc="depth-averaged shallow-water SPH for wind-driven lakes with solid walls">
  <parameters>
    <parameter name="dx" doc="initial particle spacing, m: the spacing of the case's particle lattice (no default: every case sets it)"/>
    <parameter name="hdx" doc="smoothing length over spacing (R0 = 2 hdx dx; at 1.3 the uneven lattice along a curved wall is unstable at rest)">1.6</parameter>
    <parameter name="coriolis" doc="1: the Earth's rotation turns the currents (f-plane Coriolis force), 0: off">0</parameter>
    <parameter name="latitude" doc="latitude of the lake, degrees north (negative south): f = 2 Omega sin(latitude)">46.8</parameter>
    <parameter name="earth_rotation" doc="Omega, the Earth's rotation rate, 1/s">7.2921e-5</parameter>
    <parameter name="coriolis_parameter" doc="f = 2 Omega sin(latitude), 1/s (used when coriolis = 1)">2*earth_rotation*sin(latitude*atan(1)/45)</parameter>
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
    <parameter name="calibration_cap" doc="most iterations of the kernel-sum calibration at the start (run.log warns when it is reached: the start then has surface errors of max |S - 1| times the depth)">1000</parameter>
    <parameter name="kappa" doc="horizontal diffusivity of the tracer conc, m^2/s (0: the tracer is only carried by the particles)">0</parameter>
    <input name="bed" doc="bed elevation z(x), positive up, m: evaluated at the start and every step (the particles move over the bed); no default: every case sets it"/>
    <parameter name="fetch_limited" doc="1: the wind over the water grows with the fetch, the distance to the shore upwind (an internal boundary layer; docs/forcing.md, Fetch), and (wx, wy) is the 10 m wind over the land upwind; 0: the wind (wx, wy) is the same over the whole lake">0</parameter>
    <parameter name="z0_land" doc="with fetch_limited: roughness length of the land upwind, m (0.1: crops, reeds)">0.1</parameter>
    <parameter name="z0_water" doc="with fetch_limited: roughness length of the water surface, m">2e-4</parameter>
    <parameter name="ibl_top" doc="with fetch_limited: the height at which the internal boundary layer stops growing, m (the logarithmic profiles hold below it)">1000</parameter>
    <input name="upwind_fetch" doc="the distance from x to the shore against the wind (wx, wy), m (docs/expressions.md, fetch)">fetch(x, atan2(-wy, -wx))</input>
    <input name="ibl_height" doc="with fetch_limited: height of the internal boundary layer over the water, m: 0.75 z0 (F/z0)^0.8, z0 the larger roughness, F the fetch (Elliott 1958), held between 10 m and ibl_top">min(max(0.75*max(z0_land, z0_water)*(upwind_fetch/max(z0_land, z0_water))^0.8, 10), ibl_top)</input>
    <input name="wind_speedup" doc="with fetch_limited: the 10 m wind over the water over the 10 m wind over the land upwind, 1 at the shore: the land's logarithmic profile above the boundary layer, the water's below it, equal at its top (docs/forcing.md)">log(ibl_height/z0_land)/log(10/z0_land)*log(10/z0_water)/log(ibl_height/z0_water)</input>
    <input name="fetch_wind_stress" doc="with fetch_limited: the wind stress at full strength, m^2/s^2: the drag law of k_v at the local wind speed s = wind_speedup |w|, k_v(s) s^2 along w"><![CDATA[
      (wind_speedup*wind_speed < 5.6 ? 1.2e-6 : 1.2e-6 + 2.25e-6*(1 - 5.6/(wind_speedup*wind_speed))^2)*wind_speedup^2*wind_speed*vec(wx, wy)
    ]]></input>
    <input name="wind_stress" doc="wind stress over the water density, m^2/s^2, a vector function of t (and x): by default the constant wind (wx, wy) with the drag k_v |w| w (docs/numerics.md, Momentum), ramped up linearly over ramp; with fetch_limited, fetch_wind_stress ramped alike. Evaluated once per particle and step, into tau_x and tau_y">fetch_limited ? min(t/ramp, 1)*fetch_wind_stress : min(t/ramp, 1)*k_v*wind_speed*vec(wx, wy)</input>
    <input name="conc_source" doc="source of the tracer, concentration per second, a function of x and t (0: no source; the release is then the initial conc the case gives its particles)">0</input>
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
    <field name="wave_speed" doc="shallow-water wave speed sqrt(g b), m/s"/>
    <field name="R0" doc="initial support radius 2 hdx dx, m"/>
    <field name="A0" doc="calibrated initial plan area, m^2"/>
    <field name="S" doc="kernel sum of the plan areas (1 after calibration)"/>
    <field name="nd" doc="number density sum_j W_ij, 1/m^2"/>
    <field name="image0" doc="distance to the own wall image at the start, m (0: none)"/>
    <field name="nd0" doc="number density of the start lattice, 1/m^2"/>
    <field name="b_target" doc="still-water depth, m"/>
    <field name="gv" type="tensor" doc="velocity gradient grad(v), gv[a][b] = d v_a / d x_b, 1/s"/>
    <field name="grad_eta" type="vector" doc="free-surface gradient, kernel-gradient corrected, images with their wall-normal extrapolation"/>
    <field name="tau_x" doc="wind stress at the particle this step (the input wind_stress), east component, m^2/s^2: a scalar, so that a wall image carries its source's"/>
    <field name="tau_y" doc="wind stress at the particle this step, north component, m^2/s^2"/>
    <field name="conc" doc="concentration of a passive tracer (a pollutant), per m^3 of water: carried by the particles, diffused with kappa"/>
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
  <initial field="conc">0</initial>
  <initialise>
    <!-- Kernel-sum bias (docs/numerics.md, trap 2): scale each plan area, with the support radius
         held at R0 = 2 hdx dx, until the kernel sum of the areas is 1 (sum_j A_j W_ij = 1, a
         linear problem solved by the multiplicative iteration A <- A / S). With a flat surface
         the bed-corrected summation is then b_i = -z_i sum_j A_j W_ij = -z_i: the lake starts
         at rest. Near a curved wall the lattice points and their mirror images are unevenly
         spaced, so the areas there range over about 0.5-1.4 dx^2 (the inner lattice: dx^2/1.01);
         the kernel sum would be off by -18 % to +37 % with uniform areas. The slowest parts of
         the iteration are row-by-row patterns of areas next to a wall: next to lake_island's
         island it takes 450-500 passes, the other lakes fewer than 400; lake_balaton's 1200-1300,
         which sets calibration_cap = 3000. -->
    <group name="calibrate" max_iterations="calibration_cap">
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
      <equation field="image0">sum(own_image_ij*norm(r_ij))</equation>
    </group>
  </initialise>
  <equations>
    <!-- The bed under each particle where it is now (the particles move over the bed). -->
    <group name="bed">
      <equation field="z">bed</equation>
      <!-- The wind stress of each particle where it is now, once per step: the pair terms read
           it at the neighbour (a wind field or the fetch is sampled per particle, not per
           pair), and a wall image carries its source's. -->
      <equation field="tau_x">wind_stress.x</equation>
      <equation field="tau_y">wind_stress.y</equation>
    </group>
    <!-- Depth by summation with the bed correction (seed eq. 9), and the number density that
         sets the next step's radius (in the group move). -->
    <group name="depth">
      <equation field="nd">sum(W(R_i))</equation>
      <equation field="b">max(sum(V_j*W(R_i)) + sum((z_j - z_i + dot(vec(tau_x_j, tau_y_j), image_offset_j)/(g*b_j))*A_j*W(R_i)), b_min)</equation>
      <equation field="A">V/b</equation>
      <!-- eta here, not in slopes: every pair sum of slopes reads eta_j, so computing it there
           would split that group into two pair passes. -->
      <equation field="eta">b + z</equation>
      <!-- Once per particle: the viscosity reads it at i and j in every pair. -->
      <equation field="wave_speed">sqrt(g*b)</equation>
    </group>
    <!-- The free-surface gradient, kernel-gradient corrected (Bonet & Lok 1999):
         M^-1 sum_j A_j (eta_j - eta_i) gradW_ij with M = -sum_j A_j gradW_ij (x) r_ij, written
         out so that a wall image j carries its source's eta on along the wall-normal slope
         tau . d_j / (g b_j), d_j = image_offset_j its offset from its source. -->
    <group name="slopes">
      <equation field="S">sum(A_j*W(R_i))</equation>
      <let name="M" doc="kernel-gradient correction matrix, M[a][b] = -sum_j A_j (gradW_ij)_a (r_ij)_b">-sum(A_j*outer(gradW(R_i), r_ij))</let>
      <equation field="grad_eta"><![CDATA[
        dot(inverse(M), sum(A_j*(eta_j - eta_i + dot(vec(tau_x_j, tau_y_j), image_offset_j)/(g*b_j))*gradW(R_i)))
      ]]></equation>
      <equation field="gv">grad(v)</equation>
    </group>
    <!-- Momentum with the friction semi-implicit: v_new = (v + dt F) / (1 + dt g n^2 |v| / b^(4/3)).
         F: the corrected free-surface gradient; the kernel-sum regularisation; the short-range
         repulsion (against the particle's own wall image only within its start distance image0);
         the wind; the viscosity, on the jump less the MUSCL half-slopes r_ij . gv r_ij.
         The viscosity is that of dam_break_1d.xml (alpha c_ij h_ij (V_j / b_ij) mu_ij gradW_ij
         on the MUSCL-reconstructed jump, c_ij = (c_i + c_j)/2, h_ij = (R_i + R_j)/4,
         b_ij = (b_i + b_j)/2). The ordering term and the viscosity are both a scalar of the pair
         times gradW_ij, so they are one sum; their constant factors are gathered (V_j / b_ij c_ij h_ij
         = 0.25 V_j (c_i + c_j)(R_i + R_j) / (b_i + b_j)) so that a pair does the fewest
         operations. The repulsion is zero beyond core sqrt(0.5 (A_i + A_j)), where all but a few
         pairs in a hundred are: its guard r_ij^2 < 1.01 core^2 0.5 (A_i + A_j), 1 % wider,
         gives those pairs the zero vector, and the native backend computes the term only on the
         pairs the guard admits (the sums are bitwise those without the guard; docs/cli.md,
         "Backends"). -->
    <group name="momentum">
      <equation field="v"><![CDATA[
        (v + dt*(
            -g*grad_eta
            + repulsion*g*sum(dot(r_ij, r_ij) < 0.505*core^2*(A_i + A_j)
                              ? V_j*(b_i + b_j)/((V_i + V_j)*sqrt(0.5*(A_i + A_j)))
                                *max(1 - norm(r_ij)/(image0_i > 0 && own_image_ij
                                                     ? min(image0_i, core*sqrt(0.5*(A_i + A_j)))
                                                     : core*sqrt(0.5*(A_i + A_j))), 0)^2
                                /(norm(r_ij) + 1e-9)*r_ij
                              : vec(0, 0))
            + vec(tau_x, tau_y)/b
            + sum((-beta*g*A_j*(b_i*(S_i - 1) + b_j^2/b_i*(S_j - 1))
                   + 0.25*dissipation*alpha*V_j*(wave_speed_i + wave_speed_j)*(R_i + R_j)/(b_i + b_j)
                     *min(dot(v_i - v_j, r_ij)
                          - 0.5*muscl*(minmod(dot(r_ij, dot(gv_i, r_ij)), dot(v_i - v_j, r_ij))
                                       + minmod(dot(r_ij, dot(gv_j, r_ij)), dot(v_i - v_j, r_ij))), 0)
                     /(dot(r_ij, r_ij) + 0.000625*(R_i + R_j)^2))
                  *gradW(R_i))))
        /(1 + dt*g*n^2*norm(v)/b^(4/3))
      ]]></equation>
      <!-- Coriolis on the f-plane, dv/dt = -f k x v (Cushman-Roisin & Beckers 2011, sec. 2.3:
           inertial oscillations), integrated exactly: the updated velocity turns by the angle
           f dt, clockwise for f > 0, so |v| is kept and no energy is pumped in. With
           coriolis = 0 the condition is known when the case is compiled: nothing is computed. -->
      <equation field="v"><![CDATA[
        coriolis ? vec(cos(coriolis_parameter*dt)*v.x + sin(coriolis_parameter*dt)*v.y,
                       cos(coriolis_parameter*dt)*v.y - sin(coriolis_parameter*dt)*v.x) : v
      ]]></equation>
    </group>
    <!-- The tracer: (1/b) div(b kappa grad conc), depth-averaged diffusion, as antisymmetric
         pair fluxes (Brookshaw 1985; Cleary & Monaghan 1999 for a varying density, here the
         depth b, with the plan area A = V/b for m/rho): V_i d(conc_i)/dt = sum_j kappa A_i A_j (b_i + b_j)
         (conc_i - conc_j) F_ij, F_ij = r_ij . gradW / (r_ij^2 + 0.01 h_ij^2) at the mean
         radius, symmetric in i and j, so every pair moves as much tracer into i as out of j
         and sum(conc V) is kept to round-off. A wall image exchanges nothing (1 - image_j): no
         flux through the shore. With kappa = 0 and no source the rate is 0. -->
    <group name="tracer">
      <rate field="conc"><![CDATA[
        (kappa > 0 ? kappa/b*sum((1 - image_j)*A_j*(b_i + b_j)*(conc_i - conc_j)
                                 *dot(r_ij, gradW(0.5*(R_i + R_j)))
                                 /(dot(r_ij, r_ij) + 0.000625*(R_i + R_j)^2)) : 0)
        + conc_source
      ]]></rate>
    </group>
    <!-- The radius for the next step, R = R0 sqrt(nd0/nd) between R0 and a cap (seed eq. 10 with
         the number density: docs/numerics.md, "Support radius"), set with the move so that the
         one neighbour-list refinement the move needs also takes the new radii. -->
    <group name="move">
      <equation field="R">min(max(R0*sqrt(nd0/nd), R0), R_cap*R0)</equation>
      <rate field="x">v</rate>
    </group>
  </equations>
  <!-- A run whose speeds leave the physics is a numerical failure, not a result. -->
  <limit field="v" max="speed_limit"/>
  <integrator scheme="symplectic_euler" end_time="t_end">
    <!-- With a tracer diffusivity also the explicit diffusion bound dt <= 0.125 h^2/kappa,
         h = R/2 (Morris, Fox & Zhu 1997). -->
    <time_step>kappa > 0 ? min(cfl*min_all(R/(sqrt(g*b) + norm(v))), 0.03125*min_all(R)^2/kappa)
                         : cfl*min_all(R/(sqrt(g*b) + norm(v)))</time_step>
  </integrator>
  <output frames="frames" fields="b, v, eta, z, V, R"/>
</model>
