<?xml version="1.0" encoding="UTF-8"?>
<orogen-project version="1">
  <terrain width="33" height="33"/>
  <node id="hills" type="fractal" name="Hills"/>
</orogen-project>
