<?xml version="1.0" encoding="UTF-8"?>
<!-- gui_path_edit.sh: a gentle slope seen from straight above, its path node (selected: the last node) with
     no points yet, so clicks on the view add them. -->
<orogen-project version="2">
  <terrain width="129" height="129" size-m="2000" max-height-m="200" seed="1"/>
  <node id="slope" type="linear-gradient" name="Slope" enabled="true">
    <param key="high" value="0.3"/>
  </node>
  <node id="trail" type="path" name="Trail" enabled="true">
    <param key="width" value="20"/>
  </node>
  <view>
    <camera yaw="0" pitch="89" distance="0"/>
  </view>
</orogen-project>
