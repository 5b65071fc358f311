<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="4000" max-height-m="2500" seed="1"/>
  <node id="base" type="fbm" name="Base" enabled="true" x="0" y="0">
    <param key="octaves" value="4"/>
    <param key="frequency" value="0.35"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.5"/>
    <param key="elevation" value="0.35"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="terrace" type="terrace" name="Terrace" enabled="true" input="base" x="220" y="0">
    <param key="steps" value="6"/>
    <param key="smoothness" value="0.12"/>
    <param key="uneven" value="0"/>
    <param key="seed" value="0"/>
  </node>
</orogen-project>
