<?xml version="1.0" encoding="UTF-8"?>
<!-- Tiles without a seam pass (plan_checks.sh, plan_parallel.sh): noise (local) and a blur (radius). -->
<orogen-project version="2">
  <terrain width="97" height="97" size-m="3000" max-height-m="400" seed="11"/>
  <node id="fbm" type="fbm" name="Hills" enabled="true">
    <param key="octaves" value="5"/>
  </node>
  <node id="blur" type="blur" name="Soften" enabled="true">
    <param key="radius" value="60"/>
  </node>
</orogen-project>
