<?xml version="1.0"?>
<!-- dam_break_dry_1d: 1D dam break onto a dry bed: a column of depth hl at rest on [0, x0]
     against a closed wall at x = 0, nothing beyond. Checked against Ritter's exact solution
     (docs/validation.md, tests/swe/dam_break_dry_test.cpp); the front stays inside [0, L] until
     t_end (it is at x0 + 2 sqrt(g hl) t_end). Particles are evenly spaced at dx in the column
     (x0 / dx of them). The physics is models/shallow_water_1d.xml with front = 1.
     Run: seiche run xml_cases/dam_break_dry_1d.xml - -set dx=5/400 -->
<case model="shallow_water_1d">
  <parameters>
    <parameter name="hl" doc="depth of the column, m">1</parameter>
    <parameter name="x0" doc="dam position (the column's length), m">5</parameter>
    <parameter name="L" doc="channel length, m">10</parameter>
    <set name="dx">x0/400</set>
    <set name="t_end">0.5</set>
    <set name="front">1</set>
    <set name="initial_depth">hl</set>
  </parameters>
  <domain lower="-L" upper="2*L"/>
  <particles name="water" spacing="dx">
    <box lower="0" upper="x0"/>
  </particles>
  <boundaries>
    <wall> <box lower="0" upper="L"/> </wall>
  </boundaries>
</case>
