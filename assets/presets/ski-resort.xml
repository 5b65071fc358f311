<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="4000" max-height-m="1500" seed="3"/>
  <node id="mountain" type="radial" name="Mountain" enabled="true" x="0" y="0">
    <param key="profile" value="cone"/>
    <param key="center_x" value="0.5"/>
    <param key="center_y" value="0.5"/>
    <param key="radius" value="2900"/>
    <param key="falloff" value="0.5"/>
    <param key="height" value="0.78"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="ridges" type="ridged" name="Ridges" enabled="true" input="mountain" x="220" y="0">
    <param key="octaves" value="6"/>
    <param key="frequency" value="1.1"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="offset" value="1"/>
    <param key="sharpness" value="2"/>
    <param key="amplitude" value="0.08"/>
    <param key="elevation" value="-0.03"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="add"/>
    <param key="weight" value="1"/>
  </node>
  <node id="detail" type="fbm" name="Detail" enabled="true" input="ridges" x="440" y="0">
    <param key="octaves" value="7"/>
    <param key="frequency" value="2.5"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.03"/>
    <param key="elevation" value="0"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="add"/>
    <param key="weight" value="1"/>
  </node>
  <node id="black-run" type="path" name="Black run" enabled="true" input="detail" x="660" y="0">
    <param key="points" value="2000 1950, 2150 1500, 2000 1050, 2300 650, 2250 250"/>
    <param key="interpolation" value="catmull-rom"/>
    <param key="width" value="30"/>
    <param key="bank" value="35"/>
    <param key="profile" value="u"/>
    <param key="profile_depth" value="1.5"/>
    <param key="max_grade" value="60"/>
    <param key="descend_only" value="true"/>
    <param key="smoothing" value="50"/>
  </node>
  <node id="red-run" type="path" name="Red run" enabled="true" input="black-run" x="880" y="0">
    <param key="points" value="2050 2050, 2450 2250, 2700 2700, 3200 2850, 3450 3300, 3800 3500"/>
    <param key="interpolation" value="catmull-rom"/>
    <param key="width" value="40"/>
    <param key="bank" value="40"/>
    <param key="profile" value="u"/>
    <param key="profile_depth" value="1.5"/>
    <param key="max_grade" value="40"/>
    <param key="descend_only" value="true"/>
    <param key="smoothing" value="50"/>
  </node>
  <node id="blue-run" type="path" name="Blue run" enabled="true" input="red-run" x="1100" y="0">
    <param key="points" value="1950 2050, 1500 2300, 1150 2150, 850 2550, 500 2600, 350 3100, 150 3300"/>
    <param key="interpolation" value="catmull-rom"/>
    <param key="width" value="45"/>
    <param key="bank" value="45"/>
    <param key="profile" value="u"/>
    <param key="profile_depth" value="1"/>
    <param key="max_grade" value="30"/>
    <param key="descend_only" value="true"/>
    <param key="smoothing" value="50"/>
  </node>
  <materials>
    <layer name="grass" colour="0.27 0.42 0.18" tint="0.25" noise-scale-m="60"/>
    <layer name="rock" colour="0.42 0.39 0.36" tint="0.15" slope-min-deg="36" slope-soft-deg="8" noise="0.4" noise-scale-m="30"/>
    <layer name="snow" colour="0.94 0.95 0.97" height-min-m="700" height-soft-m="200" slope-max-deg="40" slope-soft-deg="8" noise="0.5" noise-scale-m="40"/>
    <layer name="piste" colour="0.98 0.98 1" mask="black-run:path"/>
  </materials>
  <view>
    <camera target-x="0" target-y="0" target-z="0" yaw="-20" pitch="32" distance="0" fov-y="45"/>
    <shading mode="slope" exaggeration="1" ambient="0.3" fog="0.35" wireframe="false" smooth-normals="true"/>
    <sun azimuth="135" elevation="35" shadows="true" ambient-occlusion="true" ao-radius="300" sky="true"/>
    <palette rock="0.42 0.38 0.35" grass="0.29 0.45 0.2" dirt="0.5 0.43 0.3" sand="0.76 0.7 0.5" snow="0.95 0.96 0.98" background="0.62 0.72 0.84"/>
    <thresholds rock-slope="42" slope-blend="8" sand-height="0.08" snow-height="0.42" height-blend="0.04"/>
  </view>
</orogen-project>
