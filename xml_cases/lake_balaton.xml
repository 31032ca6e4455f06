<?xml version="1.0"?>
<!-- lake_balaton: wind-driven circulation in Lake Balaton (Hungary), on its real shoreline and a
     SYNTHETIC bed (docs/real-lakes.md, "Lake Balaton"). Both files are in EPSG:23700 (the
     Hungarian national grid, metres) and were made by scripts/data/make_lake_balaton.py:
     - data/lake_balaton_shore.geojson: the shore from the GSHHG database (full resolution, via
       GMT; data/lake_balaton_gshhg.geojson), 557.6 km^2, 77 km along its axis (25 degrees north
       of east), its 480 vertices' corners rounded by three passes of Chaikin's corner cutting
       (3840 vertices), so that the mirror walls see a shore smooth over a kernel radius;
     - data/lake_balaton_bed.tif: the bed elevation z on 50 m cells, a depth that grows with the
       distance from the shore, 1 m at the shore, 3.83 m in the open lake, 3.2 m on average. It is
       not surveyed: the real lake is deepest in the Tihany strait, where this bed is shallow.
       Replace it by a surveyed raster of the bed elevation (or the depth: bed = -depth_map(x)).
     Solid walls on the shore, still water at t = 0, a wind of 12 m/s from the south-west (along
     the lake's axis, towards the north-east), its stress ramped up over one period of the lake's
     longitudinal seiche, so that the ramp barely rings it. The physics is models/shallow_water_2d.xml.
     Run: ./run.sh xml_cases/lake_balaton.xml   (or: seiche run xml_cases/lake_balaton.xml - -set dx=80) -->
<case model="shallow_water_2d" crs="EPSG:23700">
  <parameters>
    <parameter name="wind" doc="wind speed 10 m above the surface, m/s">12</parameter>
    <parameter name="wind_from" doc="the direction the wind blows from, degrees clockwise from north (225: south-west)">225</parameter>
    <parameter name="seiche_period" doc="period of the lake's longitudinal seiche (fundamental mode) on this bed, s (9.64 h; 9.63 h measured in the grid reference, docs/real-lakes.md, 'Lake Balaton')">34700</parameter>
    <set name="dx">100</set>  <!-- 55,284 particles; 7.4 min for 25 h on two cores -->
    <set name="bed">bed_map(x)</set>
    <set name="wx">-wind*sin(wind_from*atan(1)/45)</set>
    <set name="wy">-wind*cos(wind_from*atan(1)/45)</set>
    <set name="ramp">seiche_period</set>
    <set name="frames">25</set>
    <!-- The kernel-sum calibration needs 1200-1300 iterations on this shore (the model's default
         cap is 1000). -->
    <set name="calibration_cap">3000</set>
  </parameters>
  <raster name="bed_map" file="data/lake_balaton_bed.tif"/>
  <domain lower="512300, 152900" upper="583400, 191500"/>
  <!-- No lattice point nearer than dx/4 to the shore: its own mirror image would sit almost on
       top of it, and where the shore bends towards the water the calibration leaves it no area. -->
  <particles name="water" spacing="dx" clearance="0.25*dx">
    <polygon file="data/lake_balaton_shore.geojson"/>
  </particles>
  <boundaries>
    <wall> <polygon file="data/lake_balaton_shore.geojson"/> </wall>
  </boundaries>
  <!-- The surface 2 km inside the lake's two ends along its axis: Keszthely bay (south-west) and
       the bay of Balatonkenese (north-east); their difference is the wind's set-up. -->
  <probe name="ends" fields="eta, b, v" points="514045, 155871; 580789, 185621"/>
  <!-- Across the Tihany strait, the lake's narrowest section, and across the eastern basin. -->
  <transect name="tihany_strait" fields="eta, b, v" from="562345, 170752" to="561368, 172848" points="21"/>
  <transect name="eastern_basin" fields="eta, b, v" from="578809, 178036" to="573369, 189703" points="61"/>
  <diagnostic name="setup">max_all(eta) - min_all(eta)</diagnostic>
  <diagnostic name="max_surface_deviation">max_all(abs(eta))</diagnostic>
  <diagnostic name="water_volume">sum_all(V)</diagnostic>
</case>
