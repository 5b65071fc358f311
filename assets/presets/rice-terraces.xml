<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="2000" max-height-m="800" seed="1"/>
  <node id="slopes" type="fbm" name="Slopes" enabled="true" x="0" y="0">
    <param key="octaves" value="5"/>
    <param key="frequency" value="0.5"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.6"/>
    <param key="elevation" value="0.4"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="paddies" type="terrace" name="Paddies" enabled="true" input="slopes" x="220" y="0">
    <param key="steps" value="14"/>
    <param key="smoothness" value="0.15"/>
    <param key="uneven" value="0"/>
    <param key="seed" value="0"/>
  </node>
  <materials>
    <layer name="paddy" colour="0.35 0.5 0.2" tint="0.2" noise-scale-m="20"/>
    <layer name="bank" colour="0.45 0.38 0.26" slope-min-deg="15" slope-soft-deg="10"/>
  </materials>
</orogen-project>
