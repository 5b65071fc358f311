<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="6000" max-height-m="1800" seed="1"/>
  <node id="midpoint" type="midpoint" name="Midpoint displacement" enabled="true" x="0" y="0">
    <param key="roughness" value="0.55"/>
    <param key="tileable" value="false"/>
    <param key="amplitude" value="0.42"/>
    <param key="elevation" value="0.42"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
</orogen-project>
