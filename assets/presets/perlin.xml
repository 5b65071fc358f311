<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="10000" max-height-m="2000" seed="1"/>
  <node id="perlin" type="perlin" name="Perlin" enabled="true" x="0" y="0">
    <param key="frequency" value="0.4"/>
    <param key="amplitude" value="0.3"/>
    <param key="elevation" value="0.38"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
</orogen-project>
