<?xml version="1.0" encoding="UTF-8"?>
<!-- Erosion as a brush (docs/sculpting.md): the eroded-alps preset's ridges and foothills, a paint node whose
     mask covers the north-west flank and the peaks south of it, and a hydraulic node masked by it
     (mask="where:mask"), so the droplets cut gullies only where the mask was painted; elsewhere the terrain
     is its input bit for bit. The "painted" material layer tints the mask.
     `orogen generate docs/examples/painted-erosion.xml -o eroded.png --export where:mask=mask.png`. -->
<orogen-project version="4">
  <terrain width="513" height="513" size-m="12000" max-height-m="3000" seed="1"/>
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
  <node id="where" type="paint" name="Where" enabled="true" input="foothills" x="440" y="0">
    <param key="strokes" value="paint r=1400 f=0.5 s=1: 2500 2500, 3500 6000, 3000 9000; paint r=900 f=0.6 s=1: 5000 3000, 7000 2500"/>
  </node>
  <node id="gullies" type="hydraulic" name="Gullies" enabled="true" input="where" mask="where:mask" x="660" y="0">
    <param key="droplets" value="40000"/>
    <param key="radius" value="40"/>
  </node>
  <output input="gullies"/>
  <materials>
    <layer name="grass" colour="0.29 0.44 0.2" tint="0.25" noise-scale-m="80"/>
    <layer name="rock" colour="0.42 0.39 0.36" tint="0.15" slope-min-deg="30" slope-soft-deg="8" noise="0.4" noise-scale-m="40"/>
    <layer name="sediment" colour="0.55 0.47 0.33" opacity="0.9" mask="gullies:deposition"/>
    <layer name="painted" colour="0.85 0.2 0.15" opacity="0.35" mask="where:mask"/>
  </materials>
  <view>
    <camera target-x="0" target-y="1500" target-z="0" yaw="135" pitch="42" distance="10500" fov-y="45"/>
    <sun azimuth="300" elevation="40" shadows="true" ambient-occlusion="true" ao-radius="300" sky="true"/>
  </view>
</orogen-project>
