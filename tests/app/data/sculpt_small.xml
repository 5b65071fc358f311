<?xml version="1.0" encoding="UTF-8"?>
<!-- Hills with a plateau flattened at 300 m, a raised mound and a painted mask that erodes one corner only
     (generate_sculpt.sh, docs/sculpting.md): small enough for a CLI test. -->
<orogen-project version="2">
  <terrain width="129" height="129" size-m="4000" max-height-m="1000" seed="5"/>
  <node id="hills" type="fbm" name="Hills" enabled="true">
    <param key="amplitude" value="0.3"/>
    <param key="elevation" value="0.3"/>
  </node>
  <node id="shape" type="sculpt" name="Shape" enabled="true">
    <param key="strokes" value="flatten r=600 f=0.2 s=1 h=300: 2000 2000, 2200 2100; raise r=400 f=0.6 s=120: 800 3200; smooth r=500 f=0.5 s=0.8 scale=80: 3000 800, 3400 1000; ramp r=200 f=0.3 s=1 h=200 h2=400: 500 500, 1500 500"/>
  </node>
  <node id="brush" type="paint" name="Erosion mask" enabled="true">
    <param key="strokes" value="paint r=700 f=0.5 s=1: 3200 3200; fill-slope r=900 f=0.2 s=0.5 lo=10 hi=90: 1000 1000"/>
  </node>
  <node id="bite" type="thermal" name="Bite" enabled="true" mask="brush:mask"/>
</orogen-project>
