<?xml version="1.0"?>
<!-- lake_square_flat: wind set-up in a 2 km x 2 km square lake (0 <= x, y <= 2000 m) with solid
     walls and a flat bed z = -depth. Still water at t = 0, the model's wind ramped up over `ramp`.
     The steady state is exactly v = 0 with a planar surface of slope k_v |w| w / (g depth)
     (docs/numerics.md, "What the lakes must show"): the wind stress balanced by the surface
     gradient, which the kernel-gradient-corrected pressure term resolves exactly for a plane
     (trap 2b). The lattice is cell-centred, so the mirror images across the box faces continue
     it (corners get the double image) and the calibrated areas are uniform. The physics is
     models/shallow_water_2d.xml.
     Run: seiche run xml_cases/lake_square_flat.xml [- -set depth=1] [- -set wx=... - -set wy=...] -->
<case model="shallow_water_2d">
  <parameters>
    <parameter name="side" doc="side of the square lake, m">2000</parameter>
    <parameter name="depth" doc="still-water depth of the flat bed, m">2</parameter>
    <set name="dx">side/55</set>  <!-- 55 x 55 = 3025 particles -->
    <set name="bed">-depth</set>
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
