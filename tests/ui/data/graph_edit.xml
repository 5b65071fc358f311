<?xml version="1.0" encoding="UTF-8"?>
<!-- gui_graph.sh: two nodes, Hills (fbm) feeding Out (clamp, the terrain output), at 257² so each run is
     quick. Without positions: the reader lays them out (Hills in column 0, Out in column 1). -->
<orogen-project version="2">
  <terrain width="257" height="257" size-m="8000" max-height-m="2000" seed="1"/>
  <node id="hills" type="fbm" name="Hills"/>
  <node id="out" type="clamp" name="Out" input="hills"/>
</orogen-project>
