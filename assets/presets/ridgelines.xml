<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="12000" max-height-m="2500" seed="1"/>
  <node id="cells" type="worley" name="Cell borders" enabled="true" x="0" y="0">
    <param key="value" value="f2_minus_f1"/>
    <param key="metric" value="euclidean"/>
    <param key="cell_size" value="2500"/>
    <param key="jitter" value="1"/>
    <param key="octaves" value="2"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.35"/>
    <param key="amplitude" value="1"/>
    <param key="elevation" value="0"/>
    <param key="warp" value="250"/>
    <param key="warp_frequency" value="0.4"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="crests" type="invert" name="Crest lines" enabled="true" input="cells" x="220" y="0"/>
  <node id="sharpen" type="power" name="Sharper crests" enabled="true" input="crests" x="440" y="0">
    <param key="exponent" value="1.8"/>
  </node>
  <node id="detail" type="fbm" name="Rock detail" enabled="true" input="sharpen" x="660" y="0">
    <param key="octaves" value="7"/>
    <param key="frequency" value="0.6"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.4"/>
    <param key="elevation" value="0"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="add"/>
    <param key="weight" value="0.25"/>
  </node>
  <node id="fit" type="normalise" name="Fit to range" enabled="true" input="detail" x="880" y="0">
    <param key="low" value="0.05"/>
    <param key="high" value="0.95"/>
  </node>
  <materials>
    <layer name="grass" colour="0.27 0.42 0.18" tint="0.25" noise-scale-m="80"/>
    <layer name="rock" colour="0.42 0.39 0.36" tint="0.15" slope-min-deg="40" slope-soft-deg="10" noise="0.5" noise-scale-m="40"/>
    <layer name="snow" colour="0.94 0.95 0.97" height-min-m="1800" height-soft-m="300" slope-max-deg="42" slope-soft-deg="10" noise="0.5" noise-scale-m="60"/>
  </materials>
</orogen-project>
