<?xml version="1.0"?>
<!-- shallow_water_1d: shallow-water SPH in a 1D channel on a flat bed (the seed's model), used by
     xml_cases/dam_break_1d.xml (wet on both sides) and dam_break_dry_1d.xml (a dry front).
     The case's lattice is evenly spaced at dx; a case gives the channel, the particles, the
     walls and the initial depth (docs/models.md), and may move the lattice points to a graded
     layout (the inputs layout and layout_stretch).
       layout     x -> layout(x), with the particle lengths A scaled by layout_stretch (the
                  layout's local spacing over dx), after the kernel-sum calibration and M0 have
                  been taken on the even lattice. With cell_volumes = 1, V = b_target A: each
                  particle holds the water of its cell; dam_break_1d grades the spacing towards
                  the dam so that these volumes change smoothly across it (docs/numerics.md,
                  "Graded start").
       depth      b_i = sum_j V_j (W_ij(R_i) + W_ij(R_j))/2  (seed eq. 9 with the kernel
                  symmetrised as Hernquist & Katz 1989, eq. 2.10); with front = 1 the gather
                  sum_j V_j W_ij(R_i) of seed eq. 9. The symmetrised sum is the depth whose
                  volume-weighted total is the potential energy of the momentum equation below,
                  E = (g/2) sum_i V_i b_i, so the pressure force drives the particles towards a
                  uniform symmetrised depth. At a contact where the volumes jump (1 m | 0.01 m:
                  100 times) the gather sum of the fine particles misses the coarse neighbours
                  whose supports cover them, and reads a dip that the dynamics does not feel
                  (docs/numerics.md, "Depth")
       radius     R_i = 2 hdx A_i, A_i = V_i / b_i, iterated with b (seed eq. 10); with
                  front = 1 capped at R_cap times its initial value, and b floored at b_min
                  (docs/numerics.md: at a thin front b -> 0 and R would grow without bound)
       momentum   dv_i/dt = -(g/(2 M0)) sum_j V_j (gradW_ij(R_i) + gradW_ij(R_j)) + D(v)
                  The pressure term is the variational, momentum-conserving form of -g grad b
                  (Rodriguez-Paz & Bonet 2005, eq. 23, without the grad-h terms) with its kernel
                  gradient normalised by the start lattice's M0 = -sum_j A_j r_ij . gradW_ij
                  (the 1D kernel-gradient correction of Bonet & Lok 1999, taken once so that
                  the pair forces stay antisymmetric). On the even lattice M0 = 0.985 at
                  hdx = 1.5: without it a uniform state carries the momentum flux
                  0.985 g b^2/2 and every wave runs 0.8 % slow (docs/numerics.md, "Momentum").
                  D(v) is a Monaghan-type artificial viscosity (Monaghan 1992, eq. 4.1, with c
                  and 1/rho of the shallow-water analogy; its linear alpha term and its
                  quadratic beta term, beta = 2 alpha as there) on approaching pairs, acting on the
                  jump between the two states reconstructed at the pair midpoint with
                  minmod-limited slopes (Monaghan 1997; van Leer 1979): muscl = 0 gives the
                  plain jump v_ij . r_ij. Its pair force takes the mean kernel gradient
                  (gradW_ij(R_i) + gradW_ij(R_j))/2 (Hernquist & Katz 1989's symmetrisation for
                  unequal smoothing lengths), so that it is antisymmetric: across a strong shock
                  R falls by hr/hm, and gradW_ij(R_i) alone loses momentum there
                  (docs/numerics.md, "Dissipation").
       positions  dx/dt = v (symplectic Euler, seed eq. 16), dt = cfl min R/(c + |v|) with
                  cfl = 0.2 (docs/numerics.md, "Time stepping") -->
<model dimension="1" doc="shallow-water SPH in a 1D channel (flat bed), wet or with a dry front">
  <parameters>
    <parameter name="dx" doc="initial particle spacing, m: the spacing of the case's particle lattice (no default: every case sets it)"/>
    <parameter name="hdx" doc="smoothing length over spacing (R = 2 hdx dx)">1.5</parameter>
    <parameter name="t_end" doc="end time, s (no default: every case sets it)"/>
    <parameter name="frames" doc="output frames after the initial one">10</parameter>
    <parameter name="cfl" doc="dt = cfl min R/(c + |v|)">0.2</parameter>
    <parameter name="g" doc="gravity, m/s^2">9.81</parameter>
    <parameter name="alpha" doc="artificial viscosity coefficient, linear term">1</parameter>
    <parameter name="beta" doc="artificial viscosity coefficient, quadratic term (Monaghan 1992: 2 alpha)">2</parameter>
    <parameter name="dissipation" doc="1: artificial viscosity on, 0: off">1</parameter>
    <parameter name="muscl" doc="1: MUSCL-limited pair jumps, 0: plain jumps">1</parameter>
    <parameter name="b_min" doc="depth floor, m">1e-6</parameter>
    <parameter name="front" doc="1: the water ends in a dry front (calibrate the interior's kernel sum, volumes hl A, R capped); 0: water on both sides of every particle">0</parameter>
    <parameter name="R_cap" doc="with front = 1: largest support radius over its initial value (the front particles stretch: a cap of 3 floors the front depth at 0.14 hl)">30</parameter>
    <input name="layout" doc="initial position of the particle at lattice point x (a vector; default: the lattice point)">x</input>
    <input name="layout_stretch" doc="the layout's local particle spacing over dx at lattice point x (its derivative; default 1)">1</input>
    <parameter name="cell_volumes" doc="wet (front = 0): 1: V = b_target A, the water of each particle's cell; 0: V = A times the kernel average of b_target">0</parameter>
    <input name="initial_depth" doc="the depth at t = 0 as a function of x, m (no default: every case sets it)"/>
  </parameters>
  <sph kernel="wendland_c2" radius="R" volume="A" pair="i" velocity="v" fluid_volume="V"/>
  <fields>
    <field name="z" doc="bed elevation, m (flat)"/>
    <field name="b" doc="depth, m"/>
    <field name="eta" doc="free surface b + z, m"/>
    <field name="v" type="vector" doc="velocity, m/s"/>
    <field name="V" doc="water volume per unit width, m^2"/>
    <field name="A" doc="particle length V/b, m"/>
    <field name="R" doc="support radius, m"/>
    <field name="S" doc="kernel sum of the particle lengths (1 after calibration)"/>
    <field name="b_target" doc="prescribed initial depth, m"/>
    <field name="gv" type="vector" doc="velocity gradient d(v.x)/dx, 1/s"/>
    <field name="R0" doc="support radius after calibration, m"/>
    <field name="M0" doc="kernel-gradient normalisation of the start lattice, max over the particles of -sum_j A_j r_ij . gradW_ij (1 for the continuous kernel)"/>
  </fields>
  <initial field="z">0</initial>
  <initial field="b_target">initial_depth</initial>
  <initial field="b">b_target</initial>
  <initial field="eta">b + z</initial>
  <initial field="A">dx</initial>
  <initial field="V">b*A</initial>
  <initial field="R">2*hdx*A</initial>
  <initialise>
    <!-- Kernel-sum bias (docs/numerics.md, trap 2): scale the particle lengths so that their
         kernel sum is 1 (sum_j A_j W_ij = 1), with R = 2 hdx A kept consistent. This and M0
         are taken on the case's even lattice, before the layout moves the points: on a graded
         layout the kernel sums are not uniform (the largest -sum_j A_j r_ij . gradW_ij is 1.003
         where the spacing changes, against 0.985 on the even lattice, and would make every wave
         0.9 % slow).
         Wet (front = 0) with cell_volumes = 0: the volumes are then V_i = A_i <b>_i, <b>_i = sum_j
         A_j b_j W_ij the kernel average of the prescribed depth: the summation returns the
         prescribed depth wherever it is uniform, and a step is given as the smooth profile the
         particles can represent. (Rescaling V until the summation returns the step itself
         deconvolves the jump: the volumes oscillate. Volumes that jump with the depth, V = b A,
         leave a dip at the dam position in the middle state (trap 5): 9 % deep at N = 100; the
         kernel average makes it 6 %.) With cell_volumes = 1, V = b_target A: on a layout graded so
         that b_target A changes smoothly across the step there is no jump to smooth.
         Dry front (front = 1): the kernel sum is made 1 in the column's interior (its largest
         value: at the front edge the kernel is cut off, and the edge must stay an edge); then
         V = b A. -->
    <group name="calibrate" max_iterations="30">
      <equation field="S">sum(A_j*W(R_i))</equation>
      <equation field="A">front ? A/max_all(S) : A/S</equation>
      <equation field="R">2*hdx*A</equation>
      <until><![CDATA[ front ? abs(max_all(S) - 1) < 1e-12 : max_all(abs(S - 1)) < 1e-12 ]]></until>
    </group>
    <group name="lattice">
      <!-- M0 = -sum_j A_j r_ij . gradW_ij: the factor by which the SPH gradient of a linear
           field is short on the calibrated lattice (Bonet & Lok 1999, in 1D); one number
           for the run (the largest: with a front the edge's kernel is cut off). -->
      <equation field="M0">max_all(-sum(A_j*dot(gradW(R_i), r_ij)))</equation>
    </group>
    <group name="layout">
      <equation field="A">A*layout_stretch</equation>
      <equation field="x">layout</equation>
      <equation field="R">2*hdx*A</equation>
    </group>
    <group name="volumes">
      <equation field="b_target">initial_depth</equation>
      <equation field="b">b_target</equation>
      <equation field="V">(front + cell_volumes) ? b_target*A : A*sum(A_j*b_target_j*W(R_i))</equation>
      <equation field="R0">R</equation>
    </group>
  </initialise>
  <equations>
    <!-- Depth by summation and support radius R = 2 hdx V/b (capped with a front), iterated
         together (seed eqs 9-10). Wet, the symmetrised sum (header): b_i then depends on the
         neighbours' R_j too, and at strong ratios the fixed point is reached slowly (at
         1 m | 0.01 m every step of dam_break_1d uses all 12 iterations, and 40 change its L1 by
         0.2 %; at 1 m | 0.5 m none). With a front the gather sum: the front particles' supports
         (up to R_cap R0) would reach deep into the column. -->
    <group name="depth" max_iterations="12">
      <equation field="b">max(front ? sum(V_j*W(R_i)) : sum(V_j*0.5*(W(R_i) + W(R_j))), b_min)</equation>
      <equation field="A">V/b</equation>
      <equation field="R">front ? min(2*hdx*A, R_cap*R0) : 2*hdx*A</equation>
      <until><![CDATA[ max_all(abs(R - previous(R))/R) < 1e-6 ]]></until>
    </group>
    <group name="slopes">
      <equation field="eta">b + z</equation>
      <equation field="gv">grad(v.x)</equation>
    </group>
    <!-- Momentum. The pressure term is the variational form divided by the lattice's M0. The
         viscosity is (alpha c_ij - beta mu_ij) mu_ij (V_j / b_ij) gradW_ij (Monaghan 1992,
         eq. 4.1) with mu_ij = h_ij min(jump, 0) / (r^2 + 0.01 h_ij^2), h_ij = (R_i + R_j)/4:
         it acts on approaching pairs only; the quadratic term holds the strong shocks
         (Mach 12 into 0.01 m of water). jump = v_ij . r_ij minus the two limited half-slopes
         minmod(r_ij . grad(v)_k r_ij, v_ij . r_ij), k = i, j: the jump of the midpoint
         reconstructions, which is O(dx^2) where v is smooth and v_ij . r_ij at a shock. Both
         terms are antisymmetric in the pair (the mean of gradW(R_i) and gradW(R_j)), so the
         momentum changes only by the walls' forces. -->
    <group name="momentum">
      <rate field="v"><![CDATA[
        -0.5*g/M0*sum(V_j*(gradW(R_i) + gradW(R_j)))
        + dissipation*sum(
            V_j/(0.5*(b_i + b_j))
            *(alpha*0.5*(sqrt(g*b_i) + sqrt(g*b_j))
              - beta*(0.25*(R_i + R_j)
                  *min(dot(v_i - v_j, r_ij)
                       - muscl*0.5*(minmod(r_ij.x*dot(r_ij, gv_i), dot(v_i - v_j, r_ij))
                                    + minmod(r_ij.x*dot(r_ij, gv_j), dot(v_i - v_j, r_ij))), 0)
                  /(dot(r_ij, r_ij) + 0.000625*(R_i + R_j)^2)))
            *(0.25*(R_i + R_j)
              *min(dot(v_i - v_j, r_ij)
                   - muscl*0.5*(minmod(r_ij.x*dot(r_ij, gv_i), dot(v_i - v_j, r_ij))
                                + minmod(r_ij.x*dot(r_ij, gv_j), dot(v_i - v_j, r_ij))), 0)
              /(dot(r_ij, r_ij) + 0.000625*(R_i + R_j)^2))
            *0.5*(gradW(R_i) + gradW(R_j)))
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
  <diagnostic name="momentum">sum_all(V*v.x)</diagnostic>
</model>
