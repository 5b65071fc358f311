<?xml version="1.0" encoding="UTF-8"?>
<!-- fBm hills with a branching valley network carved by an L-system (docs/lsystem.md). -->
<orogen-project version="2">
  <terrain width="513" height="513" size-m="10000" max-height-m="1000" seed="3"/>
  <node id="hills" type="fbm" name="Hills" enabled="true">
    <param key="amplitude" value="0.6"/>
  </node>
  <node id="valleys" type="lsystem" name="Valleys" enabled="true">
    <param key="axiom" value="X"/>
    <param key="rules" value="X=(1)F[+X]-F[-X]+X; X=(1)F[-X]+F[+X]-X; X=(1)F[+X]F-X; X=(1)F[-X]F+X"/>
    <param key="iterations" value="6"/>
    <param key="angle" value="30"/>
    <param key="step" value="650"/>
    <param key="step_scale" value="0.72"/>
    <param key="start_x" value="5000"/>
    <param key="start_y" value="10000"/>
    <param key="heading" value="90"/>
    <param key="width" value="40"/>
    <param key="width_scale" value="0.8"/>
    <param key="falloff" value="220"/>
    <param key="depth" value="-150"/>
    <param key="seed" value="4"/>
  </node>
</orogen-project>
