<?xml version="1.0"?>
<!-- A harmonic oscillator as a one-particle case: dv/dt = -omega^2 x, dx/dt = v, no neighbour
     operator. Exact solution x = x0 cos(omega t), v = -x0 omega sin(omega t). -->
<case dimension="1">
  <parameters>
    <parameter name="omega" doc="angular frequency, 1/s">1.3</parameter>
    <parameter name="x0" doc="initial position, m">1</parameter>
    <parameter name="periods" doc="run length in periods">1</parameter>
    <parameter name="steps_per_period">50</parameter>
    <parameter name="period">2*_pi/omega</parameter>
    <parameter name="step">period/steps_per_period</parameter>
    <parameter name="frames">4</parameter>
  </parameters>
  <domain lower="-10" upper="10"/>
  <fields>
    <field name="v" type="vector" doc="velocity, m/s"/>
  </fields>
  <particles name="mass" spacing="0.5">
    <box lower="x0 - 0.25" upper="x0 + 0.25"/>
  </particles>
  <equations>
    <group name="accelerate"><rate field="v">-omega^2 * x</rate></group>
    <group name="move"><rate field="x">v</rate></group>
  </equations>
  <integrator scheme="symplectic_euler" end_time="periods * period">
    <time_step>step</time_step>
  </integrator>
  <output frames="frames"/>
  <sph velocity="v"/>
</case>
