<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="10000" max-height-m="1800" seed="1" sea-level-m="60"/>
  <node id="island" type="radial" name="Island" enabled="true" x="0" y="0">
    <param key="profile" value="island"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.5"/>
    <param key="radius" value="4600"/>
    <param key="falloff" value="0.65"/>
    <param key="height" value="0.45"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="volcano" type="radial" name="Volcano" enabled="true" input="island" x="220" y="0">
    <param key="profile" value="cone"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.5"/>
    <param key="radius" value="2600"/>
    <param key="falloff" value="0.5"/>
    <param key="height" value="0.9"/>
    <param key="blend" value="max"/>
    <param key="weight" value="1"/>
  </node>
  <node id="flanks" type="ridged" name="Ridged flanks" enabled="true" input="volcano" mask="island" x="440" y="0">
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
  <node id="crater" type="radial" name="Crater" enabled="true" input="flanks" x="660" y="0">
    <param key="profile" value="gradient"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.5"/>
    <param key="radius" value="650"/>
    <param key="falloff" value="0.5"/>
    <param key="height" value="0.35"/>
    <param key="blend" value="subtract"/>
    <param key="weight" value="1"/>
  </node>
  <node id="sea" type="clamp" name="Sea floor" enabled="true" input="crater" x="880" y="0">
    <param key="low" value="0"/>
    <param key="high" value="1"/>
  </node>
  <materials>
    <layer name="sand" colour="0.76 0.7 0.52" tint="0.1"/>
    <layer name="grass" colour="0.26 0.42 0.17" tint="0.3" height-min-m="75" height-soft-m="30" slope-max-deg="30" slope-soft-deg="8" noise="0.4" noise-scale-m="60"/>
    <layer name="rock" colour="0.3 0.28 0.27" tint="0.15" slope-min-deg="24" slope-soft-deg="8" noise="0.4" noise-scale-m="40"/>
    <layer name="ash" colour="0.22 0.21 0.21" tint="0.1" height-min-m="700" height-soft-m="250" noise="0.5" noise-scale-m="80"/>
  </materials>
</orogen-project>
