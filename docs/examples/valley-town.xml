<?xml version="1.0" encoding="UTF-8"?>
<!-- Shape a valley for a town (docs/sculpting.md, README): the river-valleys preset's uplands and rivers, then
     a sculpt node that flattens a plateau for the town at 690 m on the slope east of the main river and ramps
     a road up to it from the valley floor, then thermal erosion after it, which follows the hand: the steep banks
     the cut left shed scree to the angle of repose, the flat town stays flat. `orogen generate docs/examples/valley-town.xml -o town.png`. -->
<orogen-project version="4">
  <terrain width="513" height="513" size-m="10000" max-height-m="2000" seed="3"/>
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
    <param key="evolution_grid" value="257"/>
    <param key="critical_slope" value="40"/>
    <param key="random_routing" value="true"/>
    <param key="channel_width" value="150"/>
    <param key="deposition" value="1"/>
  </node>
  <node id="town" type="sculpt" name="Town" enabled="true" input="stream-power" x="440" y="0">
    <param key="strokes" value="flatten r=450 f=0.35 s=1 h=690: 5200 6400; ramp r=90 f=0.5 s=1 h=485 h2=690: 3600 6450, 4850 6380"/>
  </node>
  <node id="scree" type="thermal" name="Scree" enabled="true" input="town" x="660" y="0">
    <param key="talus" value="33"/>
  </node>
  <output input="scree"/>
  <materials>
    <layer name="grass" colour="0.29 0.44 0.2" tint="0.25" noise-scale-m="80"/>
    <layer name="rock" colour="0.42 0.39 0.36" tint="0.15" slope-min-deg="26" slope-soft-deg="8" noise="0.4" noise-scale-m="40"/>
    <layer name="alluvium" colour="0.36 0.34 0.25" slope-max-deg="5" slope-soft-deg="6" opacity="0.7" mask="stream-power:flow"/>
    <layer name="scree" colour="0.5 0.46 0.4" opacity="0.8" mask="scree:talus"/>
  </materials>
  <view>
    <camera target-x="0" target-y="690" target-z="1400" yaw="30" pitch="50" distance="3000" fov-y="45"/>
    <sun azimuth="135" elevation="35" shadows="true" ambient-occlusion="true" ao-radius="300" sky="true"/>
  </view>
</orogen-project>
