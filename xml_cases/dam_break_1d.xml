<?xml version="1.0"?>
<!-- dam_break_1d: the seed's 1D wet dam break (Riemann problem), hl | hr at rest on a flat bed,
     dam at x0 in a closed channel [0, L]. Checked against the exact Stoker solution
     (docs/validation.md, tests/swe/dam_break_test.cpp and dam_break_ratios_test.cpp). The
     physics is models/shallow_water_1d.xml.
     Layout: N = L / dx particles (the lattice: evenly spaced at dx), those right of the dam left
     where they are; left of it the spacing is graded geometrically towards the dam, by the
     factor q per particle, from (hr/hl) s dx at the dam to s dx, s >= 1 chosen so that the
     N x0 / L left particles fill [0, x0] (s = 1.93 at N = 100, 1.06 at N = 800 for
     hr/hl = 0.01). Each particle holds the water of its cell (cell_volumes = 1), so the volumes
     go from hl s dx to hl (hr/hl) s dx, next to the right-hand particles' hr dx, instead of
     jumping hl/hr times at the dam (docs/numerics.md, "Graded start"). With hr >= hl the
     lattice is kept. Left of the dam, the lattice point k dx from the dam goes to
     x0 - s dx F(k), F(k) = (hr/hl) (exp((q - 1) k) - 1)/(q - 1) for k < K = ln(hl/hr)/(q - 1),
     F(k) = D + k - K beyond (D = (1 - hr/hl)/(q - 1)), s = (x0/dx)/F(x0/dx); its length is
     s dx F'(k).
     Run: seiche run xml_cases/dam_break_1d.xml - -set N=800 - -set hr=0.01 -->
<case model="shallow_water_1d">
  <parameters>
    <parameter name="hl" doc="upstream depth, m">1</parameter>
    <parameter name="hr" doc="downstream depth, m">0.5</parameter>
    <parameter name="x0" doc="dam position, m">1</parameter>
    <parameter name="L" doc="channel length, m">2</parameter>
    <parameter name="N" doc="number of particles in [0, L]">400</parameter>
    <parameter name="q" doc="spacing ratio of neighbouring particles in the graded layout left of the dam">1.15</parameter>
    <parameter name="rr" doc="spacing next to the dam over the far spacing (the depth ratio, at most 1)">min(hr/hl, 1)</parameter>
    <parameter name="K" doc="particles of the graded layout (F's exponential part)">ln(1/rr)/(q - 1)</parameter>
    <parameter name="D" doc="length of the graded layout over s dx">(1 - rr)/(q - 1)</parameter>
    <set name="dx">L/N</set>
    <set name="t_end">0.1</set>
    <set name="initial_depth"><![CDATA[ x.x < x0 ? hl : hr ]]></set>
    <set name="cell_volumes">1</set>
    <set name="layout"><![CDATA[
      vec(x.x >= x0 ? x.x
          : x0 - (x0/dx)/(x0/dx < K ? rr*(exp((q - 1)*x0/dx) - 1)/(q - 1) : D + x0/dx - K)
                 *dx*((x0 - x.x)/dx < K ? rr*(exp((q - 1)*(x0 - x.x)/dx) - 1)/(q - 1)
                                        : D + (x0 - x.x)/dx - K)) ]]></set>
    <set name="layout_stretch"><![CDATA[
      x.x >= x0 ? 1
      : (x0/dx)/(x0/dx < K ? rr*(exp((q - 1)*x0/dx) - 1)/(q - 1) : D + x0/dx - K)
        *((x0 - x.x)/dx < K ? rr*exp((q - 1)*(x0 - x.x)/dx) : 1) ]]></set>
  </parameters>
  <domain lower="-L" upper="2*L"/>
  <particles name="water" spacing="dx">
    <box lower="0" upper="L"/>
  </particles>
  <boundaries>
    <wall> <box lower="0" upper="L"/> </wall>
  </boundaries>
</case>
