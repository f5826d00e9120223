<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T16:50:31.954025+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/networks/straight_1000m/straight_1000m.nod.xml"/>
        <edge-files value="/work/main/networks/straight_1000m/straight_1000m.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/straight_1000m/straight_1000m.net.xml"/>
        <output.original-names value="false"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,-20.00" convBoundary="0.00,0.00,1400.00,220.00" origBoundary="0.00,20.00,1400.00,240.00" projParameter="!"/>

    <edge id=":t01_1000_0" function="internal">
        <lane id=":t01_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,-1.60 1000.00,-1.60"/>
    </edge>
    <edge id=":t02_1000_0" function="internal">
        <lane id=":t02_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,18.40 1000.00,18.40"/>
    </edge>
    <edge id=":t03_1000_0" function="internal">
        <lane id=":t03_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,38.40 1000.00,38.40"/>
    </edge>
    <edge id=":t04_1000_0" function="internal">
        <lane id=":t04_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,58.40 1000.00,58.40"/>
    </edge>
    <edge id=":t05_1000_0" function="internal">
        <lane id=":t05_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,78.40 1000.00,78.40"/>
    </edge>
    <edge id=":t06_1000_0" function="internal">
        <lane id=":t06_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,98.40 1000.00,98.40"/>
    </edge>
    <edge id=":t07_1000_0" function="internal">
        <lane id=":t07_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,118.40 1000.00,118.40"/>
    </edge>
    <edge id=":t08_1000_0" function="internal">
        <lane id=":t08_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,138.40 1000.00,138.40"/>
    </edge>
    <edge id=":t09_1000_0" function="internal">
        <lane id=":t09_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,158.40 1000.00,158.40"/>
    </edge>
    <edge id=":t10_1000_0" function="internal">
        <lane id=":t10_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,178.40 1000.00,178.40"/>
    </edge>
    <edge id=":t11_1000_0" function="internal">
        <lane id=":t11_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,198.40 1000.00,198.40"/>
    </edge>
    <edge id=":t12_1000_0" function="internal">
        <lane id=":t12_1000_0_0" index="0" speed="100.00" length="0.10" shape="1000.00,218.40 1000.00,218.40"/>
    </edge>

    <edge id="t01_out" from="t01_1000" to="t01_end" priority="-1">
        <lane id="t01_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,-1.60 1400.00,-1.60"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="t01_run" from="t01_start" to="t01_1000" priority="-1">
        <lane id="t01_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,-1.60 1000.00,-1.60"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="t02_out" from="t02_1000" to="t02_end" priority="-1">
        <lane id="t02_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,18.40 1400.00,18.40"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="t02_run" from="t02_start" to="t02_1000" priority="-1">
        <lane id="t02_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,18.40 1000.00,18.40"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="t03_out" from="t03_1000" to="t03_end" priority="-1">
        <lane id="t03_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,38.40 1400.00,38.40"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="t03_run" from="t03_start" to="t03_1000" priority="-1">
        <lane id="t03_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,38.40 1000.00,38.40"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="t04_out" from="t04_1000" to="t04_end" priority="-1">
        <lane id="t04_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,58.40 1400.00,58.40"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="t04_run" from="t04_start" to="t04_1000" priority="-1">
        <lane id="t04_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,58.40 1000.00,58.40"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="t05_out" from="t05_1000" to="t05_end" priority="-1">
        <lane id="t05_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,78.40 1400.00,78.40"/>
        <param key="iri" value="3.0"/>
    </edge>
    <edge id="t05_run" from="t05_start" to="t05_1000" priority="-1">
        <lane id="t05_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,78.40 1000.00,78.40"/>
        <param key="iri" value="3.0"/>
    </edge>
    <edge id="t06_out" from="t06_1000" to="t06_end" priority="-1">
        <lane id="t06_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,98.40 1400.00,98.40"/>
        <param key="iri" value="3.0"/>
    </edge>
    <edge id="t06_run" from="t06_start" to="t06_1000" priority="-1">
        <lane id="t06_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,98.40 1000.00,98.40"/>
        <param key="iri" value="3.0"/>
    </edge>
    <edge id="t07_out" from="t07_1000" to="t07_end" priority="-1">
        <lane id="t07_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,118.40 1400.00,118.40"/>
        <param key="iri" value="3.0"/>
    </edge>
    <edge id="t07_run" from="t07_start" to="t07_1000" priority="-1">
        <lane id="t07_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,118.40 1000.00,118.40"/>
        <param key="iri" value="3.0"/>
    </edge>
    <edge id="t08_out" from="t08_1000" to="t08_end" priority="-1">
        <lane id="t08_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,138.40 1400.00,138.40"/>
        <param key="iri" value="3.0"/>
    </edge>
    <edge id="t08_run" from="t08_start" to="t08_1000" priority="-1">
        <lane id="t08_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,138.40 1000.00,138.40"/>
        <param key="iri" value="3.0"/>
    </edge>
    <edge id="t09_out" from="t09_1000" to="t09_end" priority="-1">
        <lane id="t09_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,158.40 1400.00,158.40"/>
        <param key="iri" value="3.5"/>
    </edge>
    <edge id="t09_run" from="t09_start" to="t09_1000" priority="-1">
        <lane id="t09_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,158.40 1000.00,158.40"/>
        <param key="iri" value="3.5"/>
    </edge>
    <edge id="t10_out" from="t10_1000" to="t10_end" priority="-1">
        <lane id="t10_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,178.40 1400.00,178.40"/>
        <param key="iri" value="3.5"/>
    </edge>
    <edge id="t10_run" from="t10_start" to="t10_1000" priority="-1">
        <lane id="t10_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,178.40 1000.00,178.40"/>
        <param key="iri" value="3.5"/>
    </edge>
    <edge id="t11_out" from="t11_1000" to="t11_end" priority="-1">
        <lane id="t11_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,198.40 1400.00,198.40"/>
        <param key="iri" value="3.5"/>
    </edge>
    <edge id="t11_run" from="t11_start" to="t11_1000" priority="-1">
        <lane id="t11_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,198.40 1000.00,198.40"/>
        <param key="iri" value="3.5"/>
    </edge>
    <edge id="t12_out" from="t12_1000" to="t12_end" priority="-1">
        <lane id="t12_out_0" index="0" speed="100.00" length="400.00" shape="1000.00,218.40 1400.00,218.40"/>
        <param key="iri" value="3.5"/>
    </edge>
    <edge id="t12_run" from="t12_start" to="t12_1000" priority="-1">
        <lane id="t12_run_0" index="0" speed="100.00" length="1000.00" shape="0.00,218.40 1000.00,218.40"/>
        <param key="iri" value="3.5"/>
    </edge>

    <junction id="t01_1000" type="priority" x="1000.00" y="0.00" incLanes="t01_run_0" intLanes=":t01_1000_0_0" shape="1000.00,0.00 1000.00,-3.20 1000.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t01_end" type="dead_end" x="1400.00" y="0.00" incLanes="t01_out_0" intLanes="" shape="1400.00,-3.20 1400.00,0.00"/>
    <junction id="t01_start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-3.20"/>
    <junction id="t02_1000" type="priority" x="1000.00" y="20.00" incLanes="t02_run_0" intLanes=":t02_1000_0_0" shape="1000.00,20.00 1000.00,16.80 1000.00,20.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t02_end" type="dead_end" x="1400.00" y="20.00" incLanes="t02_out_0" intLanes="" shape="1400.00,16.80 1400.00,20.00"/>
    <junction id="t02_start" type="dead_end" x="0.00" y="20.00" incLanes="" intLanes="" shape="0.00,20.00 0.00,16.80"/>
    <junction id="t03_1000" type="priority" x="1000.00" y="40.00" incLanes="t03_run_0" intLanes=":t03_1000_0_0" shape="1000.00,40.00 1000.00,36.80 1000.00,40.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t03_end" type="dead_end" x="1400.00" y="40.00" incLanes="t03_out_0" intLanes="" shape="1400.00,36.80 1400.00,40.00"/>
    <junction id="t03_start" type="dead_end" x="0.00" y="40.00" incLanes="" intLanes="" shape="0.00,40.00 0.00,36.80"/>
    <junction id="t04_1000" type="priority" x="1000.00" y="60.00" incLanes="t04_run_0" intLanes=":t04_1000_0_0" shape="1000.00,60.00 1000.00,56.80 1000.00,60.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t04_end" type="dead_end" x="1400.00" y="60.00" incLanes="t04_out_0" intLanes="" shape="1400.00,56.80 1400.00,60.00"/>
    <junction id="t04_start" type="dead_end" x="0.00" y="60.00" incLanes="" intLanes="" shape="0.00,60.00 0.00,56.80"/>
    <junction id="t05_1000" type="priority" x="1000.00" y="80.00" incLanes="t05_run_0" intLanes=":t05_1000_0_0" shape="1000.00,80.00 1000.00,76.80 1000.00,80.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t05_end" type="dead_end" x="1400.00" y="80.00" incLanes="t05_out_0" intLanes="" shape="1400.00,76.80 1400.00,80.00"/>
    <junction id="t05_start" type="dead_end" x="0.00" y="80.00" incLanes="" intLanes="" shape="0.00,80.00 0.00,76.80"/>
    <junction id="t06_1000" type="priority" x="1000.00" y="100.00" incLanes="t06_run_0" intLanes=":t06_1000_0_0" shape="1000.00,100.00 1000.00,96.80 1000.00,100.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t06_end" type="dead_end" x="1400.00" y="100.00" incLanes="t06_out_0" intLanes="" shape="1400.00,96.80 1400.00,100.00"/>
    <junction id="t06_start" type="dead_end" x="0.00" y="100.00" incLanes="" intLanes="" shape="0.00,100.00 0.00,96.80"/>
    <junction id="t07_1000" type="priority" x="1000.00" y="120.00" incLanes="t07_run_0" intLanes=":t07_1000_0_0" shape="1000.00,120.00 1000.00,116.80 1000.00,120.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t07_end" type="dead_end" x="1400.00" y="120.00" incLanes="t07_out_0" intLanes="" shape="1400.00,116.80 1400.00,120.00"/>
    <junction id="t07_start" type="dead_end" x="0.00" y="120.00" incLanes="" intLanes="" shape="0.00,120.00 0.00,116.80"/>
    <junction id="t08_1000" type="priority" x="1000.00" y="140.00" incLanes="t08_run_0" intLanes=":t08_1000_0_0" shape="1000.00,140.00 1000.00,136.80 1000.00,140.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t08_end" type="dead_end" x="1400.00" y="140.00" incLanes="t08_out_0" intLanes="" shape="1400.00,136.80 1400.00,140.00"/>
    <junction id="t08_start" type="dead_end" x="0.00" y="140.00" incLanes="" intLanes="" shape="0.00,140.00 0.00,136.80"/>
    <junction id="t09_1000" type="priority" x="1000.00" y="160.00" incLanes="t09_run_0" intLanes=":t09_1000_0_0" shape="1000.00,160.00 1000.00,156.80 1000.00,160.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t09_end" type="dead_end" x="1400.00" y="160.00" incLanes="t09_out_0" intLanes="" shape="1400.00,156.80 1400.00,160.00"/>
    <junction id="t09_start" type="dead_end" x="0.00" y="160.00" incLanes="" intLanes="" shape="0.00,160.00 0.00,156.80"/>
    <junction id="t10_1000" type="priority" x="1000.00" y="180.00" incLanes="t10_run_0" intLanes=":t10_1000_0_0" shape="1000.00,180.00 1000.00,176.80 1000.00,180.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t10_end" type="dead_end" x="1400.00" y="180.00" incLanes="t10_out_0" intLanes="" shape="1400.00,176.80 1400.00,180.00"/>
    <junction id="t10_start" type="dead_end" x="0.00" y="180.00" incLanes="" intLanes="" shape="0.00,180.00 0.00,176.80"/>
    <junction id="t11_1000" type="priority" x="1000.00" y="200.00" incLanes="t11_run_0" intLanes=":t11_1000_0_0" shape="1000.00,200.00 1000.00,196.80 1000.00,200.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t11_end" type="dead_end" x="1400.00" y="200.00" incLanes="t11_out_0" intLanes="" shape="1400.00,196.80 1400.00,200.00"/>
    <junction id="t11_start" type="dead_end" x="0.00" y="200.00" incLanes="" intLanes="" shape="0.00,200.00 0.00,196.80"/>
    <junction id="t12_1000" type="priority" x="1000.00" y="220.00" incLanes="t12_run_0" intLanes=":t12_1000_0_0" shape="1000.00,220.00 1000.00,216.80 1000.00,220.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="t12_end" type="dead_end" x="1400.00" y="220.00" incLanes="t12_out_0" intLanes="" shape="1400.00,216.80 1400.00,220.00"/>
    <junction id="t12_start" type="dead_end" x="0.00" y="220.00" incLanes="" intLanes="" shape="0.00,220.00 0.00,216.80"/>

    <connection from="t01_run" to="t01_out" fromLane="0" toLane="0" via=":t01_1000_0_0" dir="s" state="M"/>
    <connection from="t02_run" to="t02_out" fromLane="0" toLane="0" via=":t02_1000_0_0" dir="s" state="M"/>
    <connection from="t03_run" to="t03_out" fromLane="0" toLane="0" via=":t03_1000_0_0" dir="s" state="M"/>
    <connection from="t04_run" to="t04_out" fromLane="0" toLane="0" via=":t04_1000_0_0" dir="s" state="M"/>
    <connection from="t05_run" to="t05_out" fromLane="0" toLane="0" via=":t05_1000_0_0" dir="s" state="M"/>
    <connection from="t06_run" to="t06_out" fromLane="0" toLane="0" via=":t06_1000_0_0" dir="s" state="M"/>
    <connection from="t07_run" to="t07_out" fromLane="0" toLane="0" via=":t07_1000_0_0" dir="s" state="M"/>
    <connection from="t08_run" to="t08_out" fromLane="0" toLane="0" via=":t08_1000_0_0" dir="s" state="M"/>
    <connection from="t09_run" to="t09_out" fromLane="0" toLane="0" via=":t09_1000_0_0" dir="s" state="M"/>
    <connection from="t10_run" to="t10_out" fromLane="0" toLane="0" via=":t10_1000_0_0" dir="s" state="M"/>
    <connection from="t11_run" to="t11_out" fromLane="0" toLane="0" via=":t11_1000_0_0" dir="s" state="M"/>
    <connection from="t12_run" to="t12_out" fromLane="0" toLane="0" via=":t12_1000_0_0" dir="s" state="M"/>

    <connection from=":t01_1000_0" to="t01_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t02_1000_0" to="t02_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t03_1000_0" to="t03_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t04_1000_0" to="t04_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t05_1000_0" to="t05_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t06_1000_0" to="t06_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t07_1000_0" to="t07_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t08_1000_0" to="t08_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t09_1000_0" to="t09_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t10_1000_0" to="t10_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t11_1000_0" to="t11_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":t12_1000_0" to="t12_out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
