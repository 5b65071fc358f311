<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="4">
  <terrain width="1025" height="1025" size-m="8000" max-height-m="1500" seed="2"/>
  <node id="range" type="ridged" name="Range" enabled="true" x="0" y="0">
    <param key="octaves" value="7"/>
    <param key="frequency" value="0.35"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="offset" value="1"/>
    <param key="sharpness" value="2"/>
    <param key="amplitude" value="0.4"/>
    <param key="elevation" value="0.55"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="front" type="radial" name="Mountain block" enabled="true" input="range" x="220" y="0">
    <param key="profile" value="island"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.6"/>
    <param key="radius" value="4300"/>
    <param key="falloff" value="0.55"/>
    <param key="height" value="1"/>
    <param key="blend" value="multiply"/>
    <param key="weight" value="1"/>
  </node>
  <node id="bajada" type="radial" name="Bajada" enabled="true" input="front" x="440" y="0">
    <param key="profile" value="cone"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.6"/>
    <param key="radius" value="12000"/>
    <param key="falloff" value="0.5"/>
    <param key="height" value="0.2"/>
    <param key="blend" value="max"/>
    <param key="weight" value="1"/>
  </node>
  <node id="basin" type="fbm" name="Basin floor" enabled="true" input="bajada" x="660" y="0">
    <param key="octaves" value="6"/>
    <param key="frequency" value="0.8"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.03"/>
    <param key="elevation" value="0"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="7"/>
    <param key="blend" value="add"/>
    <param key="weight" value="1"/>
  </node>
  <node id="stream-power" type="stream-power" name="Fans" enabled="true" input="basin" x="880" y="0">
    <param key="uplift" value="0.001"/>
    <param key="erodibility" value="5e-05"/>
    <param key="m" value="0.45"/>
    <param key="n" value="1"/>
    <param key="diffusivity" value="0.1"/>
    <param key="time_step" value="20000"/>
    <param key="duration" value="1e+06"/>
    <param key="channel_area" value="30000"/>
    <param key="amount" value="1"/>
    <param key="uplift_follows" value="1"/>
    <param key="evolution_grid" value="193"/>
    <param key="critical_slope" value="40"/>
    <param key="random_routing" value="true"/>
    <param key="channel_width" value="60"/>
    <param key="deposition" value="2"/>
    <param key="open_edges" value="true"/>
  </node>
  <node id="bars" type="fbm" name="Bars and swales" enabled="true" input="stream-power" x="1100" y="0">
    <param key="octaves" value="4"/>
    <param key="frequency" value="4"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.006"/>
    <param key="elevation" value="0"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="11"/>
    <param key="blend" value="add"/>
    <param key="weight" value="1"/>
  </node>
  <output input="bars"/>
  <materials>
    <layer name="scrub" colour="0.55 0.5 0.36" tint="0.2" noise-scale-m="60"/>
    <layer name="rock" colour="0.52 0.44 0.38" tint="0.15" slope-min-deg="28" slope-soft-deg="8" noise="0.4" noise-scale-m="30"/>
    <layer name="gravel" colour="0.74 0.68 0.56" opacity="0.9" mask="stream-power:deposition"/>
  </materials>
</orogen-project>
