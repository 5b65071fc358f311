<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="4">
  <terrain width="1025" height="1025" size-m="3000" max-height-m="500" seed="7"/>
  <node id="ridged" type="ridged" name="Gullied ridges" enabled="true" x="0" y="0">
    <param key="octaves" value="7"/>
    <param key="frequency" value="1.2"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="offset" value="1"/>
    <param key="sharpness" value="2"/>
    <param key="amplitude" value="0.6"/>
    <param key="elevation" value="0.25"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="stream-power" type="stream-power" name="Gullies" enabled="true" input="ridged" x="220" y="0">
    <param key="uplift" value="0.002"/>
    <param key="erodibility" value="2e-04"/>
    <param key="m" value="0.45"/>
    <param key="n" value="1"/>
    <param key="diffusivity" value="0.07"/>
    <param key="time_step" value="20000"/>
    <param key="duration" value="4e+05"/>
    <param key="channel_area" value="3000"/>
    <param key="amount" value="1"/>
    <param key="uplift_follows" value="1"/>
    <param key="evolution_grid" value="193"/>
    <param key="critical_slope" value="45"/>
    <param key="random_routing" value="true"/>
    <param key="channel_width" value="20"/>
    <param key="deposition" value="1"/>
    <param key="open_edges" value="true"/>
  </node>
  <output input="stream-power"/>
  <materials>
    <layer name="clay" colour="0.66 0.5 0.38" tint="0.2" noise-scale-m="30"/>
    <layer name="rock" colour="0.72 0.56 0.42" tint="0.15" slope-min-deg="30" slope-soft-deg="8" noise="0.4" noise-scale-m="15"/>
    <layer name="sediment" colour="0.78 0.7 0.56" opacity="0.9" mask="stream-power:deposition"/>
    <layer name="wet" colour="0.45 0.38 0.3" slope-max-deg="6" slope-soft-deg="6" opacity="0.6" mask="stream-power:flow"/>
  </materials>
  <view>
    <camera target-x="0" target-y="0" target-z="0" yaw="-45" pitch="35" distance="0" fov-y="45"/>
    <shading mode="slope" exaggeration="1.5" ambient="0.3" fog="0.35" wireframe="false" smooth-normals="true"/>
    <sun azimuth="135" elevation="40" shadows="true" ambient-occlusion="true" ao-radius="300" sky="true"/>
    <palette rock="0.55 0.36 0.26" grass="0.72 0.55 0.38" dirt="0.64 0.45 0.32" sand="0.8 0.68 0.5" snow="0.9 0.85 0.78" background="0.7 0.76 0.84"/>
    <thresholds rock-slope="30" slope-blend="8" sand-height="0.1" snow-height="0.99" height-blend="0.04"/>
  </view>
</orogen-project>
