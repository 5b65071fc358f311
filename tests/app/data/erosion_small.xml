<?xml version="1.0" encoding="UTF-8"?>
<!-- A small project with every erosion node (generate_ports.sh): fast enough for a CLI test. -->
<orogen-project version="2">
  <terrain width="65" height="65" size-m="2000" max-height-m="500" seed="1"/>
  <node id="fbm" type="fbm" name="Hills" enabled="true"/>
  <node id="stream-power" type="stream-power" name="Rivers" enabled="true">
    <param key="duration" value="200000"/>
  </node>
  <node id="hydraulic" type="hydraulic" name="Droplets" enabled="true"/>
  <node id="thermal" type="thermal" name="Scree" enabled="true" mask="hydraulic:deposition">
    <param key="talus" value="15"/>
  </node>
</orogen-project>
