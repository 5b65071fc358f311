<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="2">
  <terrain width="1025" height="1025" size-m="10000" max-height-m="980" seed="1"/>
  <node id="plateaus" type="voronoi" name="Plateaus" enabled="true">
    <param key="mode" value="plateaus"/>
    <param key="cells" value="36"/>
    <param key="min_radius" value="500"/>
    <param key="amplitude" value="0.5"/>
    <param key="elevation" value="0.1"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="erosion" type="fbm" name="Erosion" enabled="true">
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
  <node id="steps" type="terrace" name="Terraces" enabled="true">
    <param key="steps" value="7"/>
    <param key="smoothness" value="0.25"/>
    <param key="uneven" value="0"/>
    <param key="seed" value="0"/>
  </node>
  <node id="soften" type="blur" name="Soften" enabled="true">
    <param key="radius" value="60"/>
  </node>
</orogen-project>
