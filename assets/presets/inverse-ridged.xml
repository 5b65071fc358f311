<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="10000" max-height-m="1500" seed="1"/>
  <node id="inverse-ridged" type="inverse-ridged" name="Inverse ridged" enabled="true" x="0" y="0">
    <param key="octaves" value="6"/>
    <param key="frequency" value="0.3"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="offset" value="1"/>
    <param key="sharpness" value="2"/>
    <param key="amplitude" value="1"/>
    <param key="elevation" value="0"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
</orogen-project>
