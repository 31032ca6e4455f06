<?xml version="1.0"?>
<!-- The benchmark copy of xml_cases/lake_ellipse.xml on the per-component model that
     bench/native/lake_step.cpp implements by hand (bench_native_cases).
     lake_ellipse: wind-driven circulation in an elliptic shallow lake (after B. Toth's study with
     Nauticle; Curto et al. 2006 for the double gyre). Semi-axes 700 m (x, east) and 1250 m
     (y, north), bed z = 2e-6 (x^2 + (y/2)^2) - 2 (origin at the centre), solid walls on the
     ellipse, still water at t = 0, the model's wind (10 m/s from the south-east) ramped up over
     `ramp`. The physics is models/shallow_water_2d.xml.
     Run: ./run.sh   (or: seiche run xml_cases/lake_ellipse.xml - -set dx=...) -->
<case model="shallow_water_2d_components.xml">
  <parameters>
    <parameter name="a" doc="semi-axis along x (east), m">700</parameter>
    <parameter name="c" doc="semi-axis along y (north), m">1250</parameter>
    <parameter name="chord" doc="half-length of the NW-SE chord along the line y = -x, m">1/sqrt(1/a^2 + 1/c^2)</parameter>
    <set name="dx">25</set>  <!-- about 4400 particles -->
    <set name="bed">2e-6*(x.x^2 + (x.y/2)^2) - 2</set>
  </parameters>
  <domain lower="-a - 100, -c - 100" upper="a + 100, c + 100"/>
  <particles name="water" spacing="dx">
    <ellipse centre="0, 0" semi_axes="a, c"/>
  </particles>
  <boundaries>
    <wall> <ellipse centre="0, 0" semi_axes="a, c"/> </wall>
  </boundaries>
  <transect name="nw_se" fields="eta, b, v" from="-0.97*chord, 0.97*chord" to="0.97*chord, -0.97*chord" points="81"/>
  <transect name="east_west" fields="eta, b, v" from="-0.97*a, 0" to="0.97*a, 0" points="57"/>
  <diagnostic name="setup">max_all(eta) - min_all(eta)</diagnostic>
  <diagnostic name="water_volume">sum_all(V)</diagnostic>
</case>
