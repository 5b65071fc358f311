<?xml version="1.0" encoding="UTF-8"?>
<!-- A mountain (a cone with fBm detail) and a descend-only ski run of five points from near the summit down
     to the south-east foot (generate_paths.sh, docs/paths.md): small enough for a CLI test. -->
<orogen-project version="2">
  <terrain width="257" height="257" size-m="4000" max-height-m="1500" seed="3"/>
  <node id="mountain" type="radial" name="Mountain" enabled="true">
    <param key="profile" value="cone"/>
    <param key="radius" value="2600"/>
    <param key="height" value="0.8"/>
  </node>
  <node id="detail" type="fbm" name="Detail" enabled="true">
    <param key="frequency" value="0.8"/>
    <param key="amplitude" value="0.12"/>
    <param key="elevation" value="0"/>
    <param key="blend" value="add"/>
  </node>
  <node id="run" type="path" name="Ski run" enabled="true">
    <param key="points" value="2050 1900, 2500 2150, 2700 2700, 3200 3000, 3700 3700"/>
    <param key="width" value="30"/>
    <param key="bank" value="40"/>
    <param key="profile" value="u"/>
    <param key="max_grade" value="35"/>
    <param key="descend_only" value="true"/>
  </node>
  <node id="road" type="path" name="Road" enabled="true">
    <param key="points" value="200 3000, 1200 2600, 2000 3300, 3000 3800"/>
    <param key="interpolation" value="polyline"/>
    <param key="width" value="12"/>
    <param key="bank" value="20"/>
    <param key="max_grade" value="8"/>
  </node>
</orogen-project>
