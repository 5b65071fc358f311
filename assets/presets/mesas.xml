<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="10000" max-height-m="980" seed="1"/>
  <node id="plateaus" type="voronoi" name="Plateaus" enabled="true" x="0" y="0">
    <param key="mode" value="plateaus"/>
    <param key="cells" value="36"/>
    <param key="min_radius" value="500"/>
    <param key="amplitude" value="0.5"/>
    <param key="elevation" value="0.1"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="erosion" type="fbm" name="Erosion" enabled="true" input="plateaus" x="220" y="0">
    <param key="octaves" value="6"/>
    <param key="frequency" value="0.8"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.5"/>
    <param key="elevation" value="0"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="add"/>
    <param key="weight" value="0.18"/>
  </node>
  <node id="steps" type="terrace" name="Terraces" enabled="true" input="erosion" x="440" y="0">
    <param key="steps" value="7"/>
    <param key="smoothness" value="0.25"/>
    <param key="uneven" value="0"/>
    <param key="seed" value="0"/>
  </node>
  <node id="soften" type="blur" name="Soften" enabled="true" input="steps" x="660" y="0">
    <param key="radius" value="60"/>
  </node>
  <materials>
    <layer name="sand" colour="0.8 0.6 0.42" tint="0.15" noise-scale-m="60"/>
    <layer name="cliff" colour="0.62 0.36 0.24" tint="0.2" slope-min-deg="35" slope-soft-deg="10" noise="0.4" noise-scale-m="20"/>
    <layer name="scrub" colour="0.45 0.42 0.28" slope-max-deg="8" slope-soft-deg="6" noise="0.8" noise-scale-m="40" opacity="0.6"/>
  </materials>
</orogen-project>
