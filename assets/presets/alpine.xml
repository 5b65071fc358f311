<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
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
  <materials>
    <layer name="grass" colour="0.27 0.42 0.18" tint="0.25" noise-scale-m="80"/>
    <layer name="rock" colour="0.42 0.39 0.36" tint="0.15" slope-min-deg="34" slope-soft-deg="10" noise="0.5" noise-scale-m="40"/>
    <layer name="scree" colour="0.56 0.53 0.49" tint="0.1" height-min-m="1500" height-soft-m="400" slope-min-deg="22" slope-max-deg="36" slope-soft-deg="6" noise="0.6" noise-scale-m="25" opacity="0.85"/>
    <layer name="snow" colour="0.94 0.95 0.97" height-min-m="2200" height-soft-m="300" slope-max-deg="42" slope-soft-deg="10" noise="0.5" noise-scale-m="60"/>
  </materials>
</orogen-project>
