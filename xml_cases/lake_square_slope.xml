<?xml version="1.0"?>
<!-- lake_square_slope: wind-driven circulation in a 2 km x 2 km square lake (0 <= x, y <= 2000 m)
     with solid walls and a single E-W slope, z = -0.5 m at the west wall to -2 m at the east
     wall. Still water at t = 0, the model's wind ramped up over `ramp`. Vorticity comes only
     from the wind stress crossing the depth gradient (curl of tau / b), so the lake turns in one
     gyre: downwind flow over the shallows, return flow over the deep part (docs/numerics.md,
     "What the lakes must show"); checked against the grid reference lake_grid. The physics is
     models/shallow_water_2d.xml.
     Run: seiche run xml_cases/lake_square_slope.xml -->
<case model="shallow_water_2d">
  <parameters>
    <parameter name="side" doc="side of the square lake, m">2000</parameter>
    <set name="dx">side/55</set>  <!-- 55 x 55 = 3025 particles -->
    <set name="bed">-0.5 - 1.5*x.x/side</set>
  </parameters>
  <domain lower="-100, -100" upper="side + 100, side + 100"/>
  <particles name="water" spacing="dx">
    <box lower="0, 0" upper="side, side"/>
  </particles>
  <boundaries>
    <wall> <box lower="0, 0" upper="side, side"/> </wall>
  </boundaries>
  <transect name="nw_se" fields="eta, b, v" from="0.02*side, 0.98*side" to="0.98*side, 0.02*side" points="81"/>
  <transect name="west_east" fields="eta, b, v" from="0.02*side, side/2" to="0.98*side, side/2" points="81"/>
  <diagnostic name="setup">max_all(eta) - min_all(eta)</diagnostic>
  <diagnostic name="water_volume">sum_all(V)</diagnostic>
</case>
