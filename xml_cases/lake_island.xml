<?xml version="1.0"?>
<!-- lake_island: wind-driven circulation around an island in a shallow lake, from a GIS shoreline
     and a bathymetry raster (docs/real-lakes.md). The files are synthetic, made by
     scripts/data/make_lake_island.py: in EPSG:32633 (UTM 33N) near Trebon (49.0 N, 14.8 E), an
     elliptic lake of semi-axes 1250 m and 900 m, its long axis 20 degrees north of east, and a
     circular island of radius 480 m (data/lake_island_shore.geojson: the shore as the outer
     ring, the island as the interior ring); the bed elevation z on 20 m cells, 1.2 m deep at both
     shores and about 3.5 m at most, no-data on land (data/lake_island_bed.tif). Solid walls on
     the shore and around the island, still water at t = 0, the model's wind (10 m/s from the
     south-east) ramped up over `ramp`. The physics is models/shallow_water_2d.xml.
     Run: ./run.sh xml_cases/lake_island.xml   (or: seiche run xml_cases/lake_island.xml - -set dx=...) -->
<case model="shallow_water_2d" crs="EPSG:32633">
  <parameters>
    <set name="dx">25</set>  <!-- about 4500 particles -->
    <set name="bed">bed_map(x)</set>
  </parameters>
  <raster name="bed_map" file="data/lake_island_bed.tif"/>
  <domain lower="482700, 5428650" upper="485300, 5430750"/>
  <particles name="water" spacing="dx">
    <polygon file="data/lake_island_shore.geojson"/>
  </particles>
  <boundaries>
    <wall> <polygon file="data/lake_island_shore.geojson"/> </wall>
  </boundaries>
  <!-- Across the two channels between the island and the shore (island to shore, along the
       lake's short axis), and along the long axis of the western basin. -->
  <transect name="north_channel" fields="eta, b, v" from="484033, 5430340" to="483937, 5430605" points="13"/>
  <transect name="south_channel" fields="eta, b, v" from="484368, 5429419" to="484533, 5428966" points="21"/>
  <transect name="west_basin" fields="eta, b, v" from="482861, 5429285" to="483774, 5429618" points="39"/>
  <diagnostic name="setup">max_all(eta) - min_all(eta)</diagnostic>
  <diagnostic name="max_surface_deviation">max_all(abs(eta))</diagnostic>
  <diagnostic name="water_volume">sum_all(V)</diagnostic>
</case>
