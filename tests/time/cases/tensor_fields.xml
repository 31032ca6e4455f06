<?xml version="1.0"?>
<!-- Tensor fields end to end on a small plate in a box: G = grad(v) and the kernel-gradient
     correction matrix M = -sum_j V_j gradW_ij (x) r_ij (Bonet & Lok 1999) every step, a tensor
     K advanced in time, a limit on M's Frobenius norm, tensors in the output, a probe and a
     diagnostic. The rate of K has an inverse of a singular tensor in the branch `t < -1` never
     takes: both branches are evaluated, the selection discards the non-finite one. -->
<case dimension="2">
  <parameters>
    <parameter name="dx" doc="particle spacing, m">0.1</parameter>
    <parameter name="step" doc="time step, s">0.01</parameter>
  </parameters>
  <domain lower="-0.5, -0.5" upper="1.5, 1.5"/>
  <sph kernel="wendland_c2" radius="R" volume="V" velocity="v"/>
  <fields>
    <field name="V" doc="particle area, m^2"/>
    <field name="R" doc="support radius, m"/>
    <field name="v" type="vector" doc="a velocity, m/s"/>
    <field name="G" type="tensor" doc="grad(v), 1/s"/>
    <field name="M" type="tensor" doc="correction matrix"/>
    <field name="K" type="tensor" doc="a tensor advanced in time"/>
  </fields>
  <particles name="plate" spacing="dx">
    <box lower="0, 0" upper="1, 1"/>
    <initial field="V">dx^2</initial>
    <initial field="R">3 * dx</initial>
    <initial field="v">vec(2*x.x + x.y, x.x - 3*x.y)</initial>
    <initial field="K">tensor(vec(1, 0), vec(0, 1))</initial>
  </particles>
  <boundaries>
    <wall> <box lower="0, 0" upper="1, 1"/> </wall>
  </boundaries>
  <equations>
    <group name="gradients">
      <equation field="G">grad(v)</equation>
      <equation field="M">-sum(V_j*outer(gradW(R_i), r_ij))</equation>
    </group>
    <group name="evolve">
      <rate field="K">t &lt; -1 ? inverse(tensor(v + vec(1, 1), 0*v)) : 0.1*dot(M, transpose(G))</rate>
    </group>
  </equations>
  <limit field="M" max="10"/>
  <integrator scheme="symplectic_euler" end_time="10*step">
    <time_step>step</time_step>
  </integrator>
  <output frames="2" fields="G, M, K, v"/>
  <probe name="centre" fields="K, M" points="0.5, 0.5"/>
  <diagnostic name="trace_K">max_all(trace(K))</diagnostic>
  <diagnostic name="det_M">min_all(det(M))</diagnostic>
</case>
