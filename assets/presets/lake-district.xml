<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="12000" max-height-m="900" seed="5" sea-level-m="180"/>
  <node id="fells" type="ridged" name="Fells" enabled="true" x="0" y="0">
    <param key="octaves" value="6"/>
    <param key="frequency" value="0.45"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="offset" value="1"/>
    <param key="sharpness" value="2"/>
    <param key="amplitude" value="0.55"/>
    <param key="elevation" value="0.1"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="hills" type="fbm" name="Hills" enabled="true" input="fells" x="220" y="0">
    <param key="octaves" value="7"/>
    <param key="frequency" value="0.7"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.2"/>
    <param key="elevation" value="0"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="add"/>
    <param key="weight" value="1"/>
  </node>
  <node id="fill" type="fill" name="Lakes" enabled="true" input="hills" x="440" y="0">
    <param key="mode" value="fill"/>
    <param key="lake_depth" value="40"/>
    <param key="min_depth" value="12"/>
  </node>
  <node id="rivers" type="rivers" name="Rivers" enabled="true" input="fill" x="660" y="0">
    <param key="threshold" value="2"/>
    <param key="width_coef" value="5"/>
    <param key="width_exp" value="0.5"/>
    <param key="depth_coef" value="1.5"/>
    <param key="depth_exp" value="0.4"/>
    <param key="bank" value="40"/>
    <param key="max_width" value="300"/>
    <param key="water_fill" value="0.8"/>
    <param key="lake_area" value="0.25"/>
  </node>
  <node id="beds" type="min" name="Lake beds" enabled="true" input="rivers" input2="hills" x="880" y="0">
    <param key="weight" value="1"/>
  </node>
  <materials>
    <layer name="grass" colour="0.3 0.45 0.2" tint="0.25" noise-scale-m="80"/>
    <layer name="sand" colour="0.7 0.66 0.5" height-max-m="190" height-soft-m="10"/>
    <layer name="heather" colour="0.4 0.33 0.3" tint="0.2" height-min-m="450" height-soft-m="150" noise="0.5" noise-scale-m="60"/>
    <layer name="rock" colour="0.42 0.4 0.38" tint="0.15" slope-min-deg="32" slope-soft-deg="8" noise="0.4" noise-scale-m="40"/>
    <layer name="riverbed" colour="0.42 0.4 0.33" opacity="0.9" mask="rivers:rivers"/>
  </materials>
  <view>
    <camera target-x="0" target-y="0" target-z="0" yaw="-35" pitch="40" distance="0" fov-y="45"/>
    <shading mode="slope" exaggeration="1" ambient="0.3" fog="0.35" wireframe="false" smooth-normals="true"/>
    <sun azimuth="135" elevation="40" shadows="true" ambient-occlusion="true" ao-radius="300" sky="true"/>
    <palette rock="0.42 0.38 0.35" grass="0.29 0.45 0.2" dirt="0.5 0.43 0.3" sand="0.76 0.7 0.5" snow="0.95 0.96 0.98" background="0.62 0.72 0.84"/>
    <thresholds rock-slope="35" slope-blend="8" sand-height="0.06" snow-height="0.95" height-blend="0.04"/>
  </view>
</orogen-project>
