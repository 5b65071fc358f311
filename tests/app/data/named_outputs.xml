<?xml version="1.0" encoding="UTF-8"?>
<!-- Issue 27: an explicit output (not the last node) and a named output, for --export outputs.NAME. -->
<orogen-project version="4">
  <terrain width="65" height="65" size-m="10000" max-height-m="2000" seed="1"/>
  <node id="base" type="fbm" name="Base" enabled="true"/>
  <node id="thermal" type="thermal" name="Thermal" enabled="true" input="base"/>
  <node id="side" type="ridged" name="Side" enabled="true"/>
  <output input="thermal"/>
  <output name="rock-mask" input="thermal:talus"/>
</orogen-project>
