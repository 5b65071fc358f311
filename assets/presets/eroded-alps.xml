<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="4">
  <terrain width="1025" height="1025" size-m="12000" max-height-m="3000" seed="1"/>
  <node id="ridges" type="ridged" name="Ridges" enabled="true" x="0" y="0">
    <param key="octaves" value="8"/>
    <param key="frequency" value="0.12"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="offset" value="1"/>
    <param key="sharpness" value="2"/>
    <param key="amplitude" value="0.75"/>
    <param key="elevation" value="0"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="foothills" type="fbm" name="Foothills" enabled="true" input="ridges" x="220" y="0">
    <param key="octaves" value="8"/>
    <param key="frequency" value="0.1"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.5"/>
    <param key="elevation" value="0.5"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="add"/>
    <param key="weight" value="0.35"/>
  </node>
  <node id="stream-power" type="stream-power" name="Valleys" enabled="true" input="foothills" x="440" y="0">
    <param key="uplift" value="0.00125"/>
    <param key="erodibility" value="3e-05"/>
    <param key="m" value="0.45"/>
    <param key="n" value="1"/>
    <param key="diffusivity" value="0.2"/>
    <param key="time_step" value="20000"/>
    <param key="duration" value="1e+06"/>
    <param key="channel_area" value="50000"/>
    <param key="amount" value="0.23"/>
    <param key="uplift_follows" value="1"/>
    <param key="evolution_grid" value="193"/>
    <param key="critical_slope" value="40"/>
    <param key="random_routing" value="true"/>
    <param key="channel_width" value="175"/>
    <param key="deposition" value="0.75"/>
    <param key="open_edges" value="true"/>
  </node>
  <output input="stream-power"/>
  <materials>
    <layer name="grass" colour="0.27 0.42 0.18" tint="0.25" noise-scale-m="80"/>
    <layer name="wet" colour="0.22 0.26 0.19" slope-max-deg="8" slope-soft-deg="6" opacity="0.7" mask="stream-power:flow"/>
    <layer name="rock" colour="0.42 0.39 0.36" tint="0.15" slope-min-deg="34" slope-soft-deg="10" noise="0.5" noise-scale-m="40"/>
    <layer name="alluvium" colour="0.4 0.38 0.28" tint="0.1" opacity="0.8" mask="stream-power:deposition"/>
    <layer name="snow" colour="0.94 0.95 0.97" height-min-m="2000" height-soft-m="300" slope-max-deg="42" slope-soft-deg="10" noise="0.5" noise-scale-m="60"/>
  </materials>
</orogen-project>
