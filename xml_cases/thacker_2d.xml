<?xml version="1.0"?>
<!-- thacker_2d: Thacker's planar surface in a paraboloid (Thacker 1981; SWASHES, Delestre et al.
     2013): a moving shoreline on a sloping bed in 2D, with an exact periodic solution. Bed
     z = -h0 (1 - r^2 / a^2), r the distance to the bowl's centre (L/2, L/2); without friction a
     lens of water with a planar surface circles the bowl: its shoreline is a circle of radius a
     whose centre moves on the circle of radius `amplitude` about the bowl's centre with angular
     frequency omega = sqrt(2 g h0) / a, at the uniform velocity
     amplitude * omega (-sin(omega t), cos(omega t)). At t = 0 the lens is centred at
     (L/2 + amplitude, L/2). Checked in tests/swe/thacker_test.cpp (docs/validation.md).
     The model is the lakes' (numerics.md "The model") without wind, friction and walls:
       depth       b_i = sum_j V_j W_ij + sum_j (z_j - z_i) A_j W_ij   (Xia et al. 2013; z up),
                   floored at b0 / R_cap^2 (b0 the particle's initial depth, so A <= R_cap^2 A0:
                   the floor of the shoreline particles, whose summed depth can fall to 0)
       radius      R_i = R0 sqrt(nd0_i / nd_i), nd_i = sum_j W_ij the number density (nd0_i its
                   value at t = 0), iterated with b, capped at R_cap R0 (Hopkins 2013: R follows
                   the spacing of the neighbours, not the particle's own area V_i / b_i, which
                   the floor inflates at the shoreline)
       momentum    dv/dt = -g M_i^-1 sum_j A_j (eta_j - eta_i) gradW_ij + D(v)
                   (free-surface difference with the kernel-gradient correction of Bonet & Lok
                   1999, M_i = -sum_j A_j gradW_ij (x) r_ij, exact for the planar surface of the
                   exact solution, also at the shoreline where the kernel is cut off; where M_i
                   is near singular, det M_i < det_min (1 on the full lattice: a thin particle
                   with few neighbours, or none), -g grad(z), the slope a film of vanishing depth
                   slides down; D(v) the MUSCL-limited viscosity)
       positions   dx/dt = v                      (symplectic Euler, seed eq. 16)
     No walls: the particles carry the shoreline. With the plain difference the shoreline
     particles feel only part of the surface slope (their kernel is cut off), and a lone particle
     none, so about 4 % of them, thin (depth below 1 % of h0), detach and run up the bowl, 8 m
     out (numerics.md trap 4, in 2D; docs/validation.md); with the corrected gradient none goes
     beyond about 1.6 m of the bowl's centre (the exact shoreline reaches 1.5 m). The domain keeps a wide margin: a
     particle outside it ends the run, and a rare thin particle is still kicked out in variants of
     the case (to 1.8 m at cfl = 0.6, to 9 m without the viscosity).
     Run: seiche run xml_cases/thacker_2d.xml -->
<case dimension="2">
  <parameters>
    <parameter name="a" doc="radius of the bowl at z = 0 (and of the shoreline), m">1</parameter>
    <parameter name="h0" doc="depth of the bowl's centre, m">0.1</parameter>
    <parameter name="amplitude" doc="radius of the circle the lens's centre moves on, m">0.5</parameter>
    <parameter name="L" doc="side of SWASHES' square domain (the bowl's centre is (L/2, L/2)), m">4</parameter>
    <parameter name="g" doc="gravity, m/s^2">9.81</parameter>
    <parameter name="omega" doc="angular frequency sqrt(2 g h0) / a, 1/s">sqrt(2*g*h0)/a</parameter>
    <parameter name="period" doc="2 pi / omega, s">2*4*atan(1)/omega</parameter>
    <parameter name="dx" doc="initial particle spacing, m (about 1960 particles)">a/25</parameter>
    <parameter name="hdx" doc="smoothing length over spacing (R0 = 2 hdx dx)">1.6</parameter>
    <parameter name="t_end" doc="end time, s (one period)">period</parameter>
    <parameter name="frames" doc="output frames after the initial one">8</parameter>
    <parameter name="cfl" doc="dt = cfl min R/(c + |v|)">0.4</parameter>
    <parameter name="alpha" doc="artificial viscosity coefficient">0.5</parameter>
    <parameter name="dissipation" doc="1: artificial viscosity on, 0: off">1</parameter>
    <parameter name="muscl" doc="1: MUSCL-limited pair jumps, 0: plain jumps">1</parameter>
    <parameter name="R_cap" doc="largest support radius over R0">3</parameter>
    <parameter name="det_min" doc="smallest det of the correction matrix M (1 on the full lattice) for which the corrected surface gradient is used; below it the bed slope">0.2</parameter>
  </parameters>
  <domain lower="-2*L, -2*L" upper="3*L, 3*L"/>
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
    <field name="R_old" doc="previous iterate of R, m"/>
    <field name="S" doc="kernel sum of the plan areas"/>
    <field name="b_target" doc="exact initial depth b0, m"/>
    <field name="gvx" type="vector" doc="gradient of v.x, 1/s"/>
    <field name="gvy" type="vector" doc="gradient of v.y, 1/s"/>
    <field name="grad_z" type="vector" doc="bed slope, the exact gradient of z"/>
    <field name="nd" doc="number density sum_j W_ij, 1/m^2"/>
    <field name="nd0" doc="number density at t = 0, 1/m^2"/>
    <field name="Mxx" doc="kernel-gradient correction matrix M = -sum_j A_j gradW_ij (x) r_ij, xx"/>
    <field name="Mxy" doc="M, xy"/>
    <field name="Myx" doc="M, yx"/>
    <field name="Myy" doc="M, yy"/>
    <field name="ge" type="vector" doc="plain free-surface gradient sum_j A_j (eta_j - eta_i) gradW_ij (dimensionless)"/>
  </fields>
  <particles name="water" spacing="dx">
    <ellipse centre="L/2 + amplitude, L/2" semi_axes="a, a"/>
    <initial field="z">-h0*(1 - ((x.x - L/2)^2 + (x.y - L/2)^2)/a^2)</initial>
    <initial field="b_target">max(h0/a^2*(a^2 - (x.x - L/2 - amplitude)^2 - (x.y - L/2)^2), 0)</initial>
    <initial field="b">b_target</initial>
    <initial field="eta">b + z</initial>
    <initial field="v">vec(0, amplitude*omega)</initial>
    <initial field="A">dx^2</initial>
    <initial field="R0">2*hdx*dx</initial>
    <initial field="R">R0</initial>
  </particles>
  <initialise>
    <!-- Kernel-sum bias (numerics.md trap 2): one factor for the lattice, its interior value
         (the largest: at the shoreline the kernel is cut off, and the edge must stay an edge);
         then V = b A, and the number density the radius is measured against. -->
    <group name="calibrate">
      <equation field="S">sum(A_j*W(R_i))</equation>
      <equation field="A">A/max_all(S)</equation>
    </group>
    <group name="volumes">
      <equation field="V">b_target*A</equation>
      <equation field="A0">A</equation>
      <equation field="nd0">sum(W(R_i))</equation>
    </group>
  </initialise>
  <equations>
    <!-- The bed under each particle where it is now (the particles move over the bed). -->
    <group name="bed">
      <equation field="z">-h0*(1 - ((x.x - L/2)^2 + (x.y - L/2)^2)/a^2)</equation>
      <equation field="grad_z">vec(2*h0*(x.x - L/2)/a^2, 2*h0*(x.y - L/2)/a^2)</equation>
    </group>
    <!-- Depth by summation with the bed correction, and R = R0 sqrt(nd0/nd) under a cap, iterated
         together (seed eqs 9-10). -->
    <group name="depth" max_iterations="3">
      <equation field="R_old">R</equation>
      <equation field="nd">sum(W(R_i))</equation>
      <equation field="b">max(sum(V_j*W(R_i)) + sum((z_j - z_i)*A_j*W(R_i)), b_target/R_cap^2)</equation>
      <equation field="A">V/b</equation>
      <equation field="R">min(R0*sqrt(nd0/nd), R_cap*R0)</equation>
      <!-- eta here, not in slopes: every pair sum of slopes reads eta_j, so computing it there
           would split that group into two pair passes. -->
      <equation field="eta">b + z</equation>
      <until><![CDATA[ max_all(abs(R - R_old)/R) < 1e-4 ]]></until>
    </group>
    <!-- The free-surface gradient and the correction matrix (Bonet & Lok 1999) written out, so
         that the momentum can test M before it inverts it. -->
    <group name="slopes">
      <equation field="Mxx">-sum(A_j*gradW(R_i).x*r_ij.x)</equation>
      <equation field="Mxy">-sum(A_j*gradW(R_i).x*r_ij.y)</equation>
      <equation field="Myx">-sum(A_j*gradW(R_i).y*r_ij.x)</equation>
      <equation field="Myy">-sum(A_j*gradW(R_i).y*r_ij.y)</equation>
      <equation field="ge">sum(A_j*(eta_j - eta_i)*gradW(R_i))</equation>
      <equation field="gvx">grad(v.x)</equation>
      <equation field="gvy">grad(v.y)</equation>
    </group>
    <!-- Momentum: the corrected free-surface gradient M^-1 ge (Cramer's rule), the bed slope where
         det M < det_min; the viscosity of dam_break_1d.xml (alpha c_ij h_ij (V_j / b_ij) mu_ij
         gradW_ij on the MUSCL-reconstructed jump). -->
    <group name="momentum">
      <rate field="v"><![CDATA[
        -g*(Mxx*Myy - Mxy*Myx >= det_min
            ? vec(Myy*ge.x - Mxy*ge.y, Mxx*ge.y - Myx*ge.x)/(Mxx*Myy - Mxy*Myx)
            : grad_z)
        + dissipation*alpha*sum(
            V_j/(0.5*(b_i + b_j))*0.5*(sqrt(g*b_i) + sqrt(g*b_j))*0.25*(R_i + R_j)
            *min(dot(v_i - v_j, r_ij)
                 - muscl*0.5*(minmod(r_ij.x*dot(r_ij, gvx_i) + r_ij.y*dot(r_ij, gvy_i), dot(v_i - v_j, r_ij))
                              + minmod(r_ij.x*dot(r_ij, gvx_j) + r_ij.y*dot(r_ij, gvy_j), dot(v_i - v_j, r_ij))), 0)
            /(dot(r_ij, r_ij) + 0.000625*(R_i + R_j)^2)
            *gradW(R_i))
      ]]></rate>
    </group>
    <group name="move">
      <rate field="x">v</rate>
    </group>
  </equations>
  <integrator scheme="symplectic_euler" end_time="t_end">
    <time_step>cfl*min_all(R/(sqrt(g*b) + norm(v)))</time_step>
  </integrator>
  <output frames="frames" fields="b, v, eta, z, V, R"/>
  <diagnostic name="water_volume">sum_all(V)</diagnostic>
  <diagnostic name="centre_x">sum_all(V*x.x)/sum_all(V)</diagnostic>
  <diagnostic name="centre_y">sum_all(V*x.y)/sum_all(V)</diagnostic>
</case>
