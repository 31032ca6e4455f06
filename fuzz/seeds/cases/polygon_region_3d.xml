<case dimension="3">
  <domain lower="0, 0, 0" upper="1, 1, 1"/>
  <fields><field name="q"/></fields>
  <particles name="a" spacing="0.25"><region>x.x &lt; 0.5</region></particles>
  <particles name="b" spacing="0.25"><box lower="0, 0, 0" upper="1, 1, 0.25"/></particles>
  <equations><group name="g" particles="a"><equation field="q">x.z</equation></group></equations>
  <integrator end_time="1"><time_step>0.5</time_step></integrator>
</case>
