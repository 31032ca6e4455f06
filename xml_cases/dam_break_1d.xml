<?xml version="1.0"?>
<!-- dam_break_1d: the seed's 1D wet dam break (Riemann problem), hl | hr at rest on a flat bed,
     dam at x0 in a closed channel [0, L]. Checked against the exact Stoker solution
     (docs/validation.md, tests/swe/dam_break_test.cpp and dam_break_ratios_test.cpp). N particles
     are evenly spaced at dx = L / N. The physics is models/shallow_water_1d.xml.
     Run: seiche run xml_cases/dam_break_1d.xml - -set N=800 - -set hr=0.01 -->
<case model="shallow_water_1d">
  <parameters>
    <parameter name="hl" doc="upstream depth, m">1</parameter>
    <parameter name="hr" doc="downstream depth, m">0.5</parameter>
    <parameter name="x0" doc="dam position, m">1</parameter>
    <parameter name="L" doc="channel length, m">2</parameter>
    <parameter name="N" doc="number of particles in [0, L]">400</parameter>
    <set name="dx">L/N</set>
    <set name="t_end">0.1</set>
    <set name="initial_depth"><![CDATA[ x.x < x0 ? hl : hr ]]></set>
  </parameters>
  <domain lower="-L" upper="2*L"/>
  <particles name="water" spacing="dx">
    <box lower="0" upper="L"/>
  </particles>
  <boundaries>
    <wall> <box lower="0" upper="L"/> </wall>
  </boundaries>
</case>
