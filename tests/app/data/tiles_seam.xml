<?xml version="1.0" encoding="UTF-8"?>
<!-- Tiles with a seam pass (plan_checks.sh, plan_slurm.sh): droplet erosion is global. -->
<orogen-project version="2">
  <terrain width="97" height="97" size-m="3000" max-height-m="400" seed="11"/>
  <node id="fbm" type="fbm" name="Hills" enabled="true"/>
  <node id="hydraulic" type="hydraulic" name="Droplets" enabled="true">
    <param key="droplets" value="2000"/>
  </node>
</orogen-project>
