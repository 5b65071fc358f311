<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="5000" max-height-m="900" seed="1"/>
  <node id="hills" type="fbm" name="Hills" enabled="true" x="0" y="0">
    <param key="octaves" value="3"/>
    <param key="frequency" value="0.45"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.6"/>
    <param key="elevation" value="0.35"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="detail" type="perlin" name="Detail" enabled="true" input="hills" x="220" y="0">
    <param key="frequency" value="1.5"/>
    <param key="amplitude" value="0.5"/>
    <param key="elevation" value="0.5"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="add"/>
    <param key="weight" value="0.1"/>
  </node>
  <materials>
    <layer name="grass" colour="0.3 0.46 0.2" tint="0.3" noise-scale-m="60"/>
    <layer name="meadow" colour="0.42 0.5 0.22" slope-max-deg="10" slope-soft-deg="8" noise="0.7" noise-scale-m="80" opacity="0.7"/>
    <layer name="earth" colour="0.45 0.38 0.27" slope-min-deg="22" slope-soft-deg="8" noise="0.5" noise-scale-m="30"/>
  </materials>
</orogen-project>
