<?xml version="1.0" encoding="UTF-8"?>
<!-- Stamps (docs/sculpting.md, "Stamps"): gentle fBm plains with a crater (blend add: a bowl 0.4 x its height
     below the plain, a rim at 0.6 of its radius) and a mesa at an absolute level (blend max: it raises the ground
     to its flat top at 450 m and never lowers it). `orogen generate docs/examples/stamps.xml -o stamps.png`. -->
<orogen-project version="4">
  <terrain width="513" height="513" size-m="10000" max-height-m="1000" seed="7"/>
  <node id="plains" type="fbm" name="Plains" enabled="true" x="0" y="0">
    <param key="octaves" value="7"/>
    <param key="frequency" value="0.3"/>
    <param key="amplitude" value="0.08"/>
    <param key="elevation" value="0.2"/>
  </node>
  <node id="crater" type="stamp" name="Crater" enabled="true" input="plains" x="220" y="0">
    <param key="shape" value="crater"/>
    <param key="x" value="3600"/>
    <param key="y" value="5600"/>
    <param key="size" value="3200"/>
    <param key="height" value="180"/>
    <param key="blend" value="add"/>
    <param key="falloff" value="0.15"/>
  </node>
  <node id="mesa" type="stamp" name="Mesa" enabled="true" input="crater" x="440" y="0">
    <param key="shape" value="mesa"/>
    <param key="x" value="7200"/>
    <param key="y" value="3600"/>
    <param key="rotation" value="30"/>
    <param key="size" value="2600"/>
    <param key="aspect" value="0.6"/>
    <param key="height" value="250"/>
    <param key="base" value="200"/>
    <param key="blend" value="max"/>
  </node>
  <output input="mesa"/>
  <materials>
    <layer name="grass" colour="0.36 0.45 0.22" tint="0.3" noise-scale-m="80"/>
    <layer name="rock" colour="0.5 0.44 0.38" tint="0.15" slope-min-deg="22" slope-soft-deg="8" noise="0.3" noise-scale-m="40"/>
  </materials>
  <view>
    <camera target-x="0" target-y="250" target-z="0" yaw="20" pitch="30" distance="8500" fov-y="45"/>
    <shading mode="slope" exaggeration="2"/>
    <sun azimuth="120" elevation="25" shadows="true" ambient-occlusion="true" ao-radius="300" sky="true"/>
  </view>
</orogen-project>
