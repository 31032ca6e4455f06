<?xml version="1.0"?>
<!-- lake_at_rest: the basin and bed of lake_ellipse.xml (semi-axes 700 m x 1250 m,
     z = 2e-6 (x^2 + (y/2)^2) - 2) with still water and no wind: it must stay at rest
     (docs/numerics.md, trap 1, the gate for every lake result: speed below 1e-3 m/s, surface
     within 1 mm of 0 at every output time over 25 h). It uses the same model as the wind-driven
     lakes, models/shallow_water_2d.xml, with wx = wy = 0, so it tests exactly what they run: the
     calibrated plan areas, the bed-corrected depth summation, the free-surface-difference
     pressure term (zero for a flat surface whatever the bed), the mirror walls carrying their
     source's free surface (trap 3), the kernel-sum regularisation, the short-range pair
     repulsion and R following the number density.
     Run: seiche run xml_cases/lake_at_rest.xml -->
<case model="shallow_water_2d">
  <parameters>
    <parameter name="a" doc="semi-axis along x (east), m">700</parameter>
    <parameter name="c" doc="semi-axis along y (north), m">1250</parameter>
    <parameter name="chord" doc="half-length of the NW-SE chord along the line y = -x, m">1/sqrt(1/a^2 + 1/c^2)</parameter>
    <set name="dx">25</set>  <!-- about 4400 particles -->
    <set name="wx">0</set>
    <set name="wy">0</set>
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
  <diagnostic name="max_surface_deviation">max_all(abs(eta))</diagnostic>
  <diagnostic name="water_volume">sum_all(V)</diagnostic>
</case>
