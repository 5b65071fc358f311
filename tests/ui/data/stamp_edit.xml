<?xml version="1.0" encoding="UTF-8"?>
<!-- gui_stamp_edit.sh: a gentle slope seen from straight above, its stamp node (selected: the last node) a
     ridge in the middle whose handle the test drags. -->
<orogen-project version="2">
  <terrain width="129" height="129" size-m="2000" max-height-m="200" seed="1"/>
  <node id="slope" type="linear-gradient" name="Slope" enabled="true">
    <param key="high" value="0.3"/>
  </node>
  <node id="rock" type="stamp" name="Rock" enabled="true">
    <param key="shape" value="ridge"/>
    <param key="x" value="1000"/>
    <param key="y" value="1000"/>
    <param key="size" value="600"/>
    <param key="height" value="40"/>
  </node>
  <view>
    <camera yaw="0" pitch="89" distance="0"/>
  </view>
</orogen-project>
