<?xml version="1.0" encoding="UTF-8"?>
<!-- The hydrology nodes in a row (fill, flow, rivers) on 8-octave fBm: a quick CLI check of their ports. -->
<orogen-project version="2">
  <terrain width="129" height="129" size-m="10000" max-height-m="2000" seed="1"/>
  <node id="fbm" type="fbm" name="Hills" enabled="true">
    <param key="octaves" value="8"/>
  </node>
  <node id="fill" type="fill" name="Fill" enabled="true"/>
  <node id="flow" type="flow" name="Flow" enabled="true">
    <param key="method" value="mfd"/>
  </node>
  <node id="rivers" type="rivers" name="Rivers" enabled="true"/>
</orogen-project>
