<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="2">
  <terrain width="1025" height="1025" size-m="10000" max-height-m="1800" seed="1" sea-level-m="60"/>
  <node id="island" type="radial" name="Island" enabled="true">
    <param key="profile" value="island"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.5"/>
    <param key="radius" value="4600"/>
    <param key="falloff" value="0.65"/>
    <param key="height" value="0.45"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="volcano" type="radial" name="Volcano" enabled="true">
    <param key="profile" value="cone"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.5"/>
    <param key="radius" value="2600"/>
    <param key="falloff" value="0.5"/>
    <param key="height" value="0.9"/>
    <param key="blend" value="max"/>
    <param key="weight" value="1"/>
  </node>
  <node id="flanks" type="ridged" name="Ridged flanks" enabled="true" mask="island">
    <param key="octaves" value="7"/>
    <param key="frequency" value="0.6"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="offset" value="1"/>
    <param key="sharpness" value="2"/>
    <param key="amplitude" value="0.35"/>
    <param key="elevation" value="-0.12"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="add"/>
    <param key="weight" value="0.6"/>
  </node>
  <node id="crater" type="radial" name="Crater" enabled="true">
    <param key="profile" value="gradient"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.5"/>
    <param key="radius" value="650"/>
    <param key="falloff" value="0.5"/>
    <param key="height" value="0.35"/>
    <param key="blend" value="subtract"/>
    <param key="weight" value="1"/>
  </node>
  <node id="sea" type="clamp" name="Sea floor" enabled="true">
    <param key="low" value="0"/>
    <param key="high" value="1"/>
  </node>
</orogen-project>
