<nodes>
    <node id="a0" x="0" y="0" type="priority"/>
    <node id="a1" x="400" y="0" type="traffic_light"/>
    <node id="n1" x="400" y="300" type="priority"/>
    <node id="s1" x="400" y="-300" type="priority"/>
    <node id="a2" x="800" y="0" type="traffic_light"/>
    <node id="n2" x="800" y="300" type="priority"/>
    <node id="s2" x="800" y="-300" type="priority"/>
    <node id="a3" x="1200" y="0" type="traffic_light"/>
    <node id="n3" x="1200" y="300" type="priority"/>
    <node id="s3" x="1200" y="-300" type="priority"/>
    <node id="a4" x="1600" y="0" type="traffic_light"/>
    <node id="n4" x="1600" y="300" type="priority"/>
    <node id="s4" x="1600" y="-300" type="priority"/>
    <node id="a5" x="2000" y="0" type="traffic_light"/>
    <node id="n5" x="2000" y="300" type="priority"/>
    <node id="s5" x="2000" y="-300" type="priority"/>
    <node id="a6" x="2400" y="0" type="priority"/>
    <node id="w" x="-300" y="0" type="priority"/>
    <node id="e" x="2700" y="0" type="priority"/>
</nodes>
