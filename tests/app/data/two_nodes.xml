<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="1">
  <terrain width="33" height="33" size-m="1000" max-height-m="200" seed="7"/>
  <node id="base" type="constant" name="Base" enabled="true">
    <param key="height" value="0.2"/>
  </node>
  <node id="hills" type="fbm" name="Hills" enabled="true">
    <param key="octaves" value="4"/>
    <param key="blend" value="add"/>
    <param key="weight" value="0.5"/>
  </node>
</orogen-project>
