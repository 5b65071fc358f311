<?xml version="1.0" encoding="UTF-8"?>
<!-- gui_brush.sh: gentle hills seen from straight above, their sculpt node (selected: the terrain's node) with no
     strokes yet, so a drag on the view paints one. -->
<orogen-project version="2">
  <terrain width="257" height="257" size-m="2000" max-height-m="200" seed="3"/>
  <node id="hills" type="fbm" name="Hills" enabled="true">
    <param key="amplitude" value="0.2"/>
    <param key="elevation" value="0.3"/>
  </node>
  <node id="shape" type="sculpt" name="Shape" enabled="true"/>
  <view>
    <camera yaw="0" pitch="89" distance="0"/>
  </view>
</orogen-project>
