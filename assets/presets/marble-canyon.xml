<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="3">
  <terrain width="1025" height="1025" size-m="8000" max-height-m="1300" seed="1"/>
  <node id="ridges" type="simplex" name="Warped ridges" enabled="true" x="0" y="0">
    <param key="fractal" value="ridged"/>
    <param key="octaves" value="6"/>
    <param key="frequency" value="0.35"/>
    <param key="lacunarity" value="2"/>
    <param key="persistence" value="0.5"/>
    <param key="amplitude" value="0.35"/>
    <param key="elevation" value="0.4"/>
    <param key="warp" value="900"/>
    <param key="warp_frequency" value="0.25"/>
    <param key="offset_x" value="0"/>
    <param key="offset_y" value="0"/>
    <param key="seed" value="0"/>
    <param key="blend" value="replace"/>
    <param key="weight" value="1"/>
  </node>
  <node id="canyons" type="invert" name="Canyons" enabled="true" input="ridges" x="220" y="0"/>
  <node id="strata" type="quantise" name="Strata" enabled="true" input="canyons" x="440" y="0">
    <param key="step" value="0.049"/>
    <param key="offset" value="0"/>
  </node>
  <node id="soften" type="blur" name="Soften ledges" enabled="true" input="strata" x="660" y="0">
    <param key="radius" value="40"/>
  </node>
  <node id="marble" type="warp" name="Marble swirl" enabled="true" input="soften" x="880" y="0">
    <param key="strength" value="260"/>
    <param key="frequency" value="0.9"/>
    <param key="octaves" value="4"/>
    <param key="seed" value="0"/>
  </node>
  <materials>
    <layer name="marble" colour="0.85 0.83 0.8" tint="0.1"/>
    <layer name="sediment" colour="0.6 0.5 0.4" slope-max-deg="15" slope-soft-deg="8" noise="0.5" noise-scale-m="30"/>
    <layer name="scrub" colour="0.4 0.42 0.28" slope-max-deg="6" slope-soft-deg="4" noise="0.8" opacity="0.6"/>
  </materials>
</orogen-project>
