<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="4">
  <terrain width="1025" height="1025" size-m="10000" max-height-m="2000" seed="3"/>
  <node id="fbm" type="fbm" name="Uplands" enabled="true" x="0" y="0">
    <param key="octaves" value="8"/>
    <param key="frequency" value="0.3"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.15"/>
    <param key="elevation" value="0.2"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="stream-power" type="stream-power" name="Rivers" enabled="true" input="fbm" x="220" y="0">
    <param key="uplift" value="0.02"/>
    <param key="erodibility" value="1e-04"/>
    <param key="m" value="0.45"/>
    <param key="n" value="1"/>
    <param key="diffusivity" value="0.03"/>
    <param key="time_step" value="50000"/>
    <param key="duration" value="1e+06"/>
    <param key="channel_area" value="50000"/>
    <param key="amount" value="0.6"/>
    <param key="uplift_follows" value="1"/>
    <param key="evolution_grid" value="193"/>
    <param key="critical_slope" value="40"/>
    <param key="random_routing" value="true"/>
    <param key="channel_width" value="150"/>
    <param key="deposition" value="1"/>
    <param key="open_edges" value="false"/>
  </node>
  <output input="stream-power"/>
  <materials>
    <layer name="grass" colour="0.29 0.44 0.2" tint="0.25" noise-scale-m="80"/>
    <layer name="rock" colour="0.42 0.39 0.36" tint="0.15" slope-min-deg="26" slope-soft-deg="8" noise="0.4" noise-scale-m="40"/>
    <layer name="alluvium" colour="0.36 0.34 0.25" slope-max-deg="5" slope-soft-deg="6" opacity="0.7" mask="stream-power:flow"/>
  </materials>
  <view>
    <camera target-x="0" target-y="0" target-z="0" yaw="-45" pitch="35" distance="0" fov-y="45"/>
    <shading mode="slope" exaggeration="1.5" ambient="0.3" fog="0.35" wireframe="false" smooth-normals="true"/>
    <sun azimuth="135" elevation="40" shadows="true" ambient-occlusion="true" ao-radius="300" sky="true"/>
    <palette rock="0.42 0.38 0.35" grass="0.29 0.45 0.2" dirt="0.5 0.43 0.3" sand="0.76 0.7 0.5" snow="0.95 0.96 0.98" background="0.62 0.72 0.84"/>
    <thresholds rock-slope="35" slope-blend="8" sand-height="0.08" snow-height="0.75" height-blend="0.04"/>
  </view>
</orogen-project>
