<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T16:56:20.340554+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/networks/urban_corridor/urban_corridor.nod.xml"/>
        <edge-files value="/work/main/networks/urban_corridor/urban_corridor.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/urban_corridor/urban_corridor.net.xml"/>
        <output.street-names value="true"/>
        <output.original-names value="false"/>
    </output>

    <tls_building>
        <tls.cycle.time value="80"/>
        <tls.yellow.time value="3"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="300.00,300.00" convBoundary="0.00,0.00,3000.00,600.00" origBoundary="-300.00,-300.00,2700.00,300.00" projParameter="!"/>

    <edge id=":a0_0" function="internal">
        <lane id=":a0_0_0" index="0" speed="13.89" length="0.10" shape="300.00,304.80 300.00,304.80"/>
        <lane id=":a0_0_1" index="1" speed="13.89" length="0.10" shape="300.00,301.60 300.00,301.60"/>
    </edge>
    <edge id=":a0_2" function="internal">
        <lane id=":a0_2_0" index="0" speed="13.89" length="0.10" shape="300.00,295.20 300.00,295.20"/>
        <lane id=":a0_2_1" index="1" speed="13.89" length="0.10" shape="300.00,298.40 300.00,298.40"/>
    </edge>
    <edge id=":a1_0" function="internal">
        <lane id=":a1_0_0" index="0" speed="6.51" length="9.03" shape="698.40,310.40 698.05,307.95 697.00,306.20 695.25,305.15 692.80,304.80"/>
    </edge>
    <edge id=":a1_1" function="internal">
        <lane id=":a1_1_0" index="0" speed="11.11" length="20.80" shape="698.40,310.40 698.40,289.60"/>
    </edge>
    <edge id=":a1_2" function="internal">
        <lane id=":a1_2_0" index="0" speed="8.67" length="5.56" shape="698.40,310.40 698.95,305.15 699.06,304.89"/>
    </edge>
    <edge id=":a1_14" function="internal">
        <lane id=":a1_14_0" index="0" speed="8.67" length="11.29" shape="699.06,304.89 700.60,301.40 703.35,299.15 707.20,298.40"/>
    </edge>
    <edge id=":a1_3" function="internal">
        <lane id=":a1_3_0" index="0" speed="6.51" length="9.03" shape="707.20,304.80 704.75,305.15 703.00,306.20 701.95,307.95 701.60,310.40"/>
    </edge>
    <edge id=":a1_4" function="internal">
        <lane id=":a1_4_0" index="0" speed="13.89" length="14.40" shape="707.20,304.80 692.80,304.80"/>
        <lane id=":a1_4_1" index="1" speed="13.89" length="14.40" shape="707.20,301.60 692.80,301.60"/>
    </edge>
    <edge id=":a1_6" function="internal">
        <lane id=":a1_6_0" index="0" speed="8.67" length="3.71" shape="707.20,301.60 703.56,300.89"/>
    </edge>
    <edge id=":a1_15" function="internal">
        <lane id=":a1_15_0" index="0" speed="8.67" length="13.14" shape="703.56,300.89 703.35,300.85 700.60,298.60 698.95,294.85 698.40,289.60"/>
    </edge>
    <edge id=":a1_7" function="internal">
        <lane id=":a1_7_0" index="0" speed="6.51" length="9.03" shape="701.60,289.60 701.95,292.05 703.00,293.80 704.75,294.85 707.20,295.20"/>
    </edge>
    <edge id=":a1_8" function="internal">
        <lane id=":a1_8_0" index="0" speed="11.11" length="20.80" shape="701.60,289.60 701.60,310.40"/>
    </edge>
    <edge id=":a1_9" function="internal">
        <lane id=":a1_9_0" index="0" speed="8.67" length="5.56" shape="701.60,289.60 701.05,294.85 700.94,295.11"/>
    </edge>
    <edge id=":a1_16" function="internal">
        <lane id=":a1_16_0" index="0" speed="8.67" length="11.29" shape="700.94,295.11 699.40,298.60 696.65,300.85 692.80,301.60"/>
    </edge>
    <edge id=":a1_10" function="internal">
        <lane id=":a1_10_0" index="0" speed="6.51" length="9.03" shape="692.80,295.20 695.25,294.85 697.00,293.80 698.05,292.05 698.40,289.60"/>
    </edge>
    <edge id=":a1_11" function="internal">
        <lane id=":a1_11_0" index="0" speed="13.89" length="14.40" shape="692.80,295.20 707.20,295.20"/>
        <lane id=":a1_11_1" index="1" speed="13.89" length="14.40" shape="692.80,298.40 707.20,298.40"/>
    </edge>
    <edge id=":a1_13" function="internal">
        <lane id=":a1_13_0" index="0" speed="8.67" length="3.71" shape="692.80,298.40 696.44,299.11"/>
    </edge>
    <edge id=":a1_17" function="internal">
        <lane id=":a1_17_0" index="0" speed="8.67" length="13.14" shape="696.44,299.11 696.65,299.15 699.40,301.40 701.05,305.15 701.60,310.40"/>
    </edge>
    <edge id=":a2_0" function="internal">
        <lane id=":a2_0_0" index="0" speed="6.51" length="9.03" shape="1098.40,310.40 1098.05,307.95 1097.00,306.20 1095.25,305.15 1092.80,304.80"/>
    </edge>
    <edge id=":a2_1" function="internal">
        <lane id=":a2_1_0" index="0" speed="11.11" length="20.80" shape="1098.40,310.40 1098.40,289.60"/>
    </edge>
    <edge id=":a2_2" function="internal">
        <lane id=":a2_2_0" index="0" speed="8.67" length="5.56" shape="1098.40,310.40 1098.95,305.15 1099.06,304.89"/>
    </edge>
    <edge id=":a2_14" function="internal">
        <lane id=":a2_14_0" index="0" speed="8.67" length="11.29" shape="1099.06,304.89 1100.60,301.40 1103.35,299.15 1107.20,298.40"/>
    </edge>
    <edge id=":a2_3" function="internal">
        <lane id=":a2_3_0" index="0" speed="6.51" length="9.03" shape="1107.20,304.80 1104.75,305.15 1103.00,306.20 1101.95,307.95 1101.60,310.40"/>
    </edge>
    <edge id=":a2_4" function="internal">
        <lane id=":a2_4_0" index="0" speed="13.89" length="14.40" shape="1107.20,304.80 1092.80,304.80"/>
        <lane id=":a2_4_1" index="1" speed="13.89" length="14.40" shape="1107.20,301.60 1092.80,301.60"/>
    </edge>
    <edge id=":a2_6" function="internal">
        <lane id=":a2_6_0" index="0" speed="8.67" length="3.71" shape="1107.20,301.60 1103.56,300.89"/>
    </edge>
    <edge id=":a2_15" function="internal">
        <lane id=":a2_15_0" index="0" speed="8.67" length="13.14" shape="1103.56,300.89 1103.35,300.85 1100.60,298.60 1098.95,294.85 1098.40,289.60"/>
    </edge>
    <edge id=":a2_7" function="internal">
        <lane id=":a2_7_0" index="0" speed="6.51" length="9.03" shape="1101.60,289.60 1101.95,292.05 1103.00,293.80 1104.75,294.85 1107.20,295.20"/>
    </edge>
    <edge id=":a2_8" function="internal">
        <lane id=":a2_8_0" index="0" speed="11.11" length="20.80" shape="1101.60,289.60 1101.60,310.40"/>
    </edge>
    <edge id=":a2_9" function="internal">
        <lane id=":a2_9_0" index="0" speed="8.67" length="5.56" shape="1101.60,289.60 1101.05,294.85 1100.94,295.11"/>
    </edge>
    <edge id=":a2_16" function="internal">
        <lane id=":a2_16_0" index="0" speed="8.67" length="11.29" shape="1100.94,295.11 1099.40,298.60 1096.65,300.85 1092.80,301.60"/>
    </edge>
    <edge id=":a2_10" function="internal">
        <lane id=":a2_10_0" index="0" speed="6.51" length="9.03" shape="1092.80,295.20 1095.25,294.85 1097.00,293.80 1098.05,292.05 1098.40,289.60"/>
    </edge>
    <edge id=":a2_11" function="internal">
        <lane id=":a2_11_0" index="0" speed="13.89" length="14.40" shape="1092.80,295.20 1107.20,295.20"/>
        <lane id=":a2_11_1" index="1" speed="13.89" length="14.40" shape="1092.80,298.40 1107.20,298.40"/>
    </edge>
    <edge id=":a2_13" function="internal">
        <lane id=":a2_13_0" index="0" speed="8.67" length="3.71" shape="1092.80,298.40 1096.44,299.11"/>
    </edge>
    <edge id=":a2_17" function="internal">
        <lane id=":a2_17_0" index="0" speed="8.67" length="13.14" shape="1096.44,299.11 1096.65,299.15 1099.40,301.40 1101.05,305.15 1101.60,310.40"/>
    </edge>
    <edge id=":a3_0" function="internal">
        <lane id=":a3_0_0" index="0" speed="6.51" length="9.03" shape="1498.40,310.40 1498.05,307.95 1497.00,306.20 1495.25,305.15 1492.80,304.80"/>
    </edge>
    <edge id=":a3_1" function="internal">
        <lane id=":a3_1_0" index="0" speed="11.11" length="20.80" shape="1498.40,310.40 1498.40,289.60"/>
    </edge>
    <edge id=":a3_2" function="internal">
        <lane id=":a3_2_0" index="0" speed="8.67" length="5.56" shape="1498.40,310.40 1498.95,305.15 1499.06,304.89"/>
    </edge>
    <edge id=":a3_14" function="internal">
        <lane id=":a3_14_0" index="0" speed="8.67" length="11.29" shape="1499.06,304.89 1500.60,301.40 1503.35,299.15 1507.20,298.40"/>
    </edge>
    <edge id=":a3_3" function="internal">
        <lane id=":a3_3_0" index="0" speed="6.51" length="9.03" shape="1507.20,304.80 1504.75,305.15 1503.00,306.20 1501.95,307.95 1501.60,310.40"/>
    </edge>
    <edge id=":a3_4" function="internal">
        <lane id=":a3_4_0" index="0" speed="13.89" length="14.40" shape="1507.20,304.80 1492.80,304.80"/>
        <lane id=":a3_4_1" index="1" speed="13.89" length="14.40" shape="1507.20,301.60 1492.80,301.60"/>
    </edge>
    <edge id=":a3_6" function="internal">
        <lane id=":a3_6_0" index="0" speed="8.67" length="3.71" shape="1507.20,301.60 1503.56,300.89"/>
    </edge>
    <edge id=":a3_15" function="internal">
        <lane id=":a3_15_0" index="0" speed="8.67" length="13.14" shape="1503.56,300.89 1503.35,300.85 1500.60,298.60 1498.95,294.85 1498.40,289.60"/>
    </edge>
    <edge id=":a3_7" function="internal">
        <lane id=":a3_7_0" index="0" speed="6.51" length="9.03" shape="1501.60,289.60 1501.95,292.05 1503.00,293.80 1504.75,294.85 1507.20,295.20"/>
    </edge>
    <edge id=":a3_8" function="internal">
        <lane id=":a3_8_0" index="0" speed="11.11" length="20.80" shape="1501.60,289.60 1501.60,310.40"/>
    </edge>
    <edge id=":a3_9" function="internal">
        <lane id=":a3_9_0" index="0" speed="8.67" length="5.56" shape="1501.60,289.60 1501.05,294.85 1500.94,295.11"/>
    </edge>
    <edge id=":a3_16" function="internal">
        <lane id=":a3_16_0" index="0" speed="8.67" length="11.29" shape="1500.94,295.11 1499.40,298.60 1496.65,300.85 1492.80,301.60"/>
    </edge>
    <edge id=":a3_10" function="internal">
        <lane id=":a3_10_0" index="0" speed="6.51" length="9.03" shape="1492.80,295.20 1495.25,294.85 1497.00,293.80 1498.05,292.05 1498.40,289.60"/>
    </edge>
    <edge id=":a3_11" function="internal">
        <lane id=":a3_11_0" index="0" speed="13.89" length="14.40" shape="1492.80,295.20 1507.20,295.20"/>
        <lane id=":a3_11_1" index="1" speed="13.89" length="14.40" shape="1492.80,298.40 1507.20,298.40"/>
    </edge>
    <edge id=":a3_13" function="internal">
        <lane id=":a3_13_0" index="0" speed="8.67" length="3.71" shape="1492.80,298.40 1496.44,299.11"/>
    </edge>
    <edge id=":a3_17" function="internal">
        <lane id=":a3_17_0" index="0" speed="8.67" length="13.14" shape="1496.44,299.11 1496.65,299.15 1499.40,301.40 1501.05,305.15 1501.60,310.40"/>
    </edge>
    <edge id=":a4_0" function="internal">
        <lane id=":a4_0_0" index="0" speed="6.51" length="9.03" shape="1898.40,310.40 1898.05,307.95 1897.00,306.20 1895.25,305.15 1892.80,304.80"/>
    </edge>
    <edge id=":a4_1" function="internal">
        <lane id=":a4_1_0" index="0" speed="11.11" length="20.80" shape="1898.40,310.40 1898.40,289.60"/>
    </edge>
    <edge id=":a4_2" function="internal">
        <lane id=":a4_2_0" index="0" speed="8.67" length="5.56" shape="1898.40,310.40 1898.95,305.15 1899.06,304.89"/>
    </edge>
    <edge id=":a4_14" function="internal">
        <lane id=":a4_14_0" index="0" speed="8.67" length="11.29" shape="1899.06,304.89 1900.60,301.40 1903.35,299.15 1907.20,298.40"/>
    </edge>
    <edge id=":a4_3" function="internal">
        <lane id=":a4_3_0" index="0" speed="6.51" length="9.03" shape="1907.20,304.80 1904.75,305.15 1903.00,306.20 1901.95,307.95 1901.60,310.40"/>
    </edge>
    <edge id=":a4_4" function="internal">
        <lane id=":a4_4_0" index="0" speed="13.89" length="14.40" shape="1907.20,304.80 1892.80,304.80"/>
        <lane id=":a4_4_1" index="1" speed="13.89" length="14.40" shape="1907.20,301.60 1892.80,301.60"/>
    </edge>
    <edge id=":a4_6" function="internal">
        <lane id=":a4_6_0" index="0" speed="8.67" length="3.71" shape="1907.20,301.60 1903.56,300.89"/>
    </edge>
    <edge id=":a4_15" function="internal">
        <lane id=":a4_15_0" index="0" speed="8.67" length="13.14" shape="1903.56,300.89 1903.35,300.85 1900.60,298.60 1898.95,294.85 1898.40,289.60"/>
    </edge>
    <edge id=":a4_7" function="internal">
        <lane id=":a4_7_0" index="0" speed="6.51" length="9.03" shape="1901.60,289.60 1901.95,292.05 1903.00,293.80 1904.75,294.85 1907.20,295.20"/>
    </edge>
    <edge id=":a4_8" function="internal">
        <lane id=":a4_8_0" index="0" speed="11.11" length="20.80" shape="1901.60,289.60 1901.60,310.40"/>
    </edge>
    <edge id=":a4_9" function="internal">
        <lane id=":a4_9_0" index="0" speed="8.67" length="5.56" shape="1901.60,289.60 1901.05,294.85 1900.94,295.11"/>
    </edge>
    <edge id=":a4_16" function="internal">
        <lane id=":a4_16_0" index="0" speed="8.67" length="11.29" shape="1900.94,295.11 1899.40,298.60 1896.65,300.85 1892.80,301.60"/>
    </edge>
    <edge id=":a4_10" function="internal">
        <lane id=":a4_10_0" index="0" speed="6.51" length="9.03" shape="1892.80,295.20 1895.25,294.85 1897.00,293.80 1898.05,292.05 1898.40,289.60"/>
    </edge>
    <edge id=":a4_11" function="internal">
        <lane id=":a4_11_0" index="0" speed="13.89" length="14.40" shape="1892.80,295.20 1907.20,295.20"/>
        <lane id=":a4_11_1" index="1" speed="13.89" length="14.40" shape="1892.80,298.40 1907.20,298.40"/>
    </edge>
    <edge id=":a4_13" function="internal">
        <lane id=":a4_13_0" index="0" speed="8.67" length="3.71" shape="1892.80,298.40 1896.44,299.11"/>
    </edge>
    <edge id=":a4_17" function="internal">
        <lane id=":a4_17_0" index="0" speed="8.67" length="13.14" shape="1896.44,299.11 1896.65,299.15 1899.40,301.40 1901.05,305.15 1901.60,310.40"/>
    </edge>
    <edge id=":a5_0" function="internal">
        <lane id=":a5_0_0" index="0" speed="6.51" length="9.03" shape="2298.40,310.40 2298.05,307.95 2297.00,306.20 2295.25,305.15 2292.80,304.80"/>
    </edge>
    <edge id=":a5_1" function="internal">
        <lane id=":a5_1_0" index="0" speed="11.11" length="20.80" shape="2298.40,310.40 2298.40,289.60"/>
    </edge>
    <edge id=":a5_2" function="internal">
        <lane id=":a5_2_0" index="0" speed="8.67" length="5.56" shape="2298.40,310.40 2298.95,305.15 2299.06,304.89"/>
    </edge>
    <edge id=":a5_14" function="internal">
        <lane id=":a5_14_0" index="0" speed="8.67" length="11.29" shape="2299.06,304.89 2300.60,301.40 2303.35,299.15 2307.20,298.40"/>
    </edge>
    <edge id=":a5_3" function="internal">
        <lane id=":a5_3_0" index="0" speed="6.51" length="9.03" shape="2307.20,304.80 2304.75,305.15 2303.00,306.20 2301.95,307.95 2301.60,310.40"/>
    </edge>
    <edge id=":a5_4" function="internal">
        <lane id=":a5_4_0" index="0" speed="13.89" length="14.40" shape="2307.20,304.80 2292.80,304.80"/>
        <lane id=":a5_4_1" index="1" speed="13.89" length="14.40" shape="2307.20,301.60 2292.80,301.60"/>
    </edge>
    <edge id=":a5_6" function="internal">
        <lane id=":a5_6_0" index="0" speed="8.67" length="3.71" shape="2307.20,301.60 2303.56,300.89"/>
    </edge>
    <edge id=":a5_15" function="internal">
        <lane id=":a5_15_0" index="0" speed="8.67" length="13.14" shape="2303.56,300.89 2303.35,300.85 2300.60,298.60 2298.95,294.85 2298.40,289.60"/>
    </edge>
    <edge id=":a5_7" function="internal">
        <lane id=":a5_7_0" index="0" speed="6.51" length="9.03" shape="2301.60,289.60 2301.95,292.05 2303.00,293.80 2304.75,294.85 2307.20,295.20"/>
    </edge>
    <edge id=":a5_8" function="internal">
        <lane id=":a5_8_0" index="0" speed="11.11" length="20.80" shape="2301.60,289.60 2301.60,310.40"/>
    </edge>
    <edge id=":a5_9" function="internal">
        <lane id=":a5_9_0" index="0" speed="8.67" length="5.56" shape="2301.60,289.60 2301.05,294.85 2300.94,295.11"/>
    </edge>
    <edge id=":a5_16" function="internal">
        <lane id=":a5_16_0" index="0" speed="8.67" length="11.29" shape="2300.94,295.11 2299.40,298.60 2296.65,300.85 2292.80,301.60"/>
    </edge>
    <edge id=":a5_10" function="internal">
        <lane id=":a5_10_0" index="0" speed="6.51" length="9.03" shape="2292.80,295.20 2295.25,294.85 2297.00,293.80 2298.05,292.05 2298.40,289.60"/>
    </edge>
    <edge id=":a5_11" function="internal">
        <lane id=":a5_11_0" index="0" speed="13.89" length="14.40" shape="2292.80,295.20 2307.20,295.20"/>
        <lane id=":a5_11_1" index="1" speed="13.89" length="14.40" shape="2292.80,298.40 2307.20,298.40"/>
    </edge>
    <edge id=":a5_13" function="internal">
        <lane id=":a5_13_0" index="0" speed="8.67" length="3.71" shape="2292.80,298.40 2296.44,299.11"/>
    </edge>
    <edge id=":a5_17" function="internal">
        <lane id=":a5_17_0" index="0" speed="8.67" length="13.14" shape="2296.44,299.11 2296.65,299.15 2299.40,301.40 2301.05,305.15 2301.60,310.40"/>
    </edge>
    <edge id=":a6_0" function="internal">
        <lane id=":a6_0_0" index="0" speed="13.89" length="0.10" shape="2700.00,304.80 2700.00,304.80"/>
        <lane id=":a6_0_1" index="1" speed="13.89" length="0.10" shape="2700.00,301.60 2700.00,301.60"/>
    </edge>
    <edge id=":a6_2" function="internal">
        <lane id=":a6_2_0" index="0" speed="13.89" length="0.10" shape="2700.00,295.20 2700.00,295.20"/>
        <lane id=":a6_2_1" index="1" speed="13.89" length="0.10" shape="2700.00,298.40 2700.00,298.40"/>
    </edge>

    <edge id="E0" from="a0" to="a1" name="Main Street" priority="-1">
        <lane id="E0_0" index="0" speed="13.89" length="392.80" shape="300.00,295.20 692.80,295.20"/>
        <lane id="E0_1" index="1" speed="13.89" length="392.80" shape="300.00,298.40 692.80,298.40"/>
        <param key="iri" value="1.6"/>
    </edge>
    <edge id="E1" from="a1" to="a2" name="Main Street" priority="-1">
        <lane id="E1_0" index="0" speed="13.89" length="385.60" shape="707.20,295.20 1092.80,295.20"/>
        <lane id="E1_1" index="1" speed="13.89" length="385.60" shape="707.20,298.40 1092.80,298.40"/>
        <param key="iri" value="2.4"/>
    </edge>
    <edge id="E2" from="a2" to="a3" name="Main Street" priority="-1">
        <lane id="E2_0" index="0" speed="13.89" length="385.60" shape="1107.20,295.20 1492.80,295.20"/>
        <lane id="E2_1" index="1" speed="13.89" length="385.60" shape="1107.20,298.40 1492.80,298.40"/>
        <param key="iri" value="4.8"/>
    </edge>
    <edge id="E3" from="a3" to="a4" name="Main Street" priority="-1">
        <lane id="E3_0" index="0" speed="13.89" length="385.60" shape="1507.20,295.20 1892.80,295.20"/>
        <lane id="E3_1" index="1" speed="13.89" length="385.60" shape="1507.20,298.40 1892.80,298.40"/>
        <param key="iri" value="3.1"/>
    </edge>
    <edge id="E4" from="a4" to="a5" name="Main Street" priority="-1">
        <lane id="E4_0" index="0" speed="13.89" length="385.60" shape="1907.20,295.20 2292.80,295.20"/>
        <lane id="E4_1" index="1" speed="13.89" length="385.60" shape="1907.20,298.40 2292.80,298.40"/>
        <param key="iri" value="5.9"/>
    </edge>
    <edge id="E5" from="a5" to="a6" name="Main Street" priority="-1">
        <lane id="E5_0" index="0" speed="13.89" length="392.80" shape="2307.20,295.20 2700.00,295.20"/>
        <lane id="E5_1" index="1" speed="13.89" length="392.80" shape="2307.20,298.40 2700.00,298.40"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="Ein" from="w" to="a0" name="Main Street" priority="-1">
        <lane id="Ein_0" index="0" speed="13.89" length="300.00" shape="0.00,295.20 300.00,295.20"/>
        <lane id="Ein_1" index="1" speed="13.89" length="300.00" shape="0.00,298.40 300.00,298.40"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="Eout" from="a6" to="e" name="Main Street" priority="-1">
        <lane id="Eout_0" index="0" speed="13.89" length="300.00" shape="2700.00,295.20 3000.00,295.20"/>
        <lane id="Eout_1" index="1" speed="13.89" length="300.00" shape="2700.00,298.40 3000.00,298.40"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="N1in" from="n1" to="a1" name="Cross Street 1" priority="-1">
        <lane id="N1in_0" index="0" speed="11.11" length="289.60" shape="698.40,600.00 698.40,310.40"/>
        <param key="iri" value="2.8"/>
    </edge>
    <edge id="N1out" from="a1" to="n1" name="Cross Street 1" priority="-1">
        <lane id="N1out_0" index="0" speed="11.11" length="289.60" shape="701.60,310.40 701.60,600.00"/>
        <param key="iri" value="2.8"/>
    </edge>
    <edge id="N2in" from="n2" to="a2" name="Cross Street 2" priority="-1">
        <lane id="N2in_0" index="0" speed="11.11" length="289.60" shape="1098.40,600.00 1098.40,310.40"/>
        <param key="iri" value="3.6"/>
    </edge>
    <edge id="N2out" from="a2" to="n2" name="Cross Street 2" priority="-1">
        <lane id="N2out_0" index="0" speed="11.11" length="289.60" shape="1101.60,310.40 1101.60,600.00"/>
        <param key="iri" value="3.6"/>
    </edge>
    <edge id="N3in" from="n3" to="a3" name="Cross Street 3" priority="-1">
        <lane id="N3in_0" index="0" speed="11.11" length="289.60" shape="1498.40,600.00 1498.40,310.40"/>
        <param key="iri" value="4.2"/>
    </edge>
    <edge id="N3out" from="a3" to="n3" name="Cross Street 3" priority="-1">
        <lane id="N3out_0" index="0" speed="11.11" length="289.60" shape="1501.60,310.40 1501.60,600.00"/>
        <param key="iri" value="4.2"/>
    </edge>
    <edge id="N4in" from="n4" to="a4" name="Cross Street 4" priority="-1">
        <lane id="N4in_0" index="0" speed="11.11" length="289.60" shape="1898.40,600.00 1898.40,310.40"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="N4out" from="a4" to="n4" name="Cross Street 4" priority="-1">
        <lane id="N4out_0" index="0" speed="11.11" length="289.60" shape="1901.60,310.40 1901.60,600.00"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="N5in" from="n5" to="a5" name="Cross Street 5" priority="-1">
        <lane id="N5in_0" index="0" speed="11.11" length="289.60" shape="2298.40,600.00 2298.40,310.40"/>
        <param key="iri" value="3.9"/>
    </edge>
    <edge id="N5out" from="a5" to="n5" name="Cross Street 5" priority="-1">
        <lane id="N5out_0" index="0" speed="11.11" length="289.60" shape="2301.60,310.40 2301.60,600.00"/>
        <param key="iri" value="3.9"/>
    </edge>
    <edge id="S1in" from="s1" to="a1" name="Cross Street 1" priority="-1">
        <lane id="S1in_0" index="0" speed="11.11" length="289.60" shape="701.60,0.00 701.60,289.60"/>
        <param key="iri" value="2.8"/>
    </edge>
    <edge id="S1out" from="a1" to="s1" name="Cross Street 1" priority="-1">
        <lane id="S1out_0" index="0" speed="11.11" length="289.60" shape="698.40,289.60 698.40,0.00"/>
        <param key="iri" value="2.8"/>
    </edge>
    <edge id="S2in" from="s2" to="a2" name="Cross Street 2" priority="-1">
        <lane id="S2in_0" index="0" speed="11.11" length="289.60" shape="1101.60,0.00 1101.60,289.60"/>
        <param key="iri" value="3.6"/>
    </edge>
    <edge id="S2out" from="a2" to="s2" name="Cross Street 2" priority="-1">
        <lane id="S2out_0" index="0" speed="11.11" length="289.60" shape="1098.40,289.60 1098.40,0.00"/>
        <param key="iri" value="3.6"/>
    </edge>
    <edge id="S3in" from="s3" to="a3" name="Cross Street 3" priority="-1">
        <lane id="S3in_0" index="0" speed="11.11" length="289.60" shape="1501.60,0.00 1501.60,289.60"/>
        <param key="iri" value="4.2"/>
    </edge>
    <edge id="S3out" from="a3" to="s3" name="Cross Street 3" priority="-1">
        <lane id="S3out_0" index="0" speed="11.11" length="289.60" shape="1498.40,289.60 1498.40,0.00"/>
        <param key="iri" value="4.2"/>
    </edge>
    <edge id="S4in" from="s4" to="a4" name="Cross Street 4" priority="-1">
        <lane id="S4in_0" index="0" speed="11.11" length="289.60" shape="1901.60,0.00 1901.60,289.60"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="S4out" from="a4" to="s4" name="Cross Street 4" priority="-1">
        <lane id="S4out_0" index="0" speed="11.11" length="289.60" shape="1898.40,289.60 1898.40,0.00"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="S5in" from="s5" to="a5" name="Cross Street 5" priority="-1">
        <lane id="S5in_0" index="0" speed="11.11" length="289.60" shape="2301.60,0.00 2301.60,289.60"/>
        <param key="iri" value="3.9"/>
    </edge>
    <edge id="S5out" from="a5" to="s5" name="Cross Street 5" priority="-1">
        <lane id="S5out_0" index="0" speed="11.11" length="289.60" shape="2298.40,289.60 2298.40,0.00"/>
        <param key="iri" value="3.9"/>
    </edge>
    <edge id="W0" from="a1" to="a0" name="Main Street" priority="-1">
        <lane id="W0_0" index="0" speed="13.89" length="392.80" shape="692.80,304.80 300.00,304.80"/>
        <lane id="W0_1" index="1" speed="13.89" length="392.80" shape="692.80,301.60 300.00,301.60"/>
        <param key="iri" value="1.5"/>
    </edge>
    <edge id="W1" from="a2" to="a1" name="Main Street" priority="-1">
        <lane id="W1_0" index="0" speed="13.89" length="385.60" shape="1092.80,304.80 707.20,304.80"/>
        <lane id="W1_1" index="1" speed="13.89" length="385.60" shape="1092.80,301.60 707.20,301.60"/>
        <param key="iri" value="2.6"/>
    </edge>
    <edge id="W2" from="a3" to="a2" name="Main Street" priority="-1">
        <lane id="W2_0" index="0" speed="13.89" length="385.60" shape="1492.80,304.80 1107.20,304.80"/>
        <lane id="W2_1" index="1" speed="13.89" length="385.60" shape="1492.80,301.60 1107.20,301.60"/>
        <param key="iri" value="5.2"/>
    </edge>
    <edge id="W3" from="a4" to="a3" name="Main Street" priority="-1">
        <lane id="W3_0" index="0" speed="13.89" length="385.60" shape="1892.80,304.80 1507.20,304.80"/>
        <lane id="W3_1" index="1" speed="13.89" length="385.60" shape="1892.80,301.60 1507.20,301.60"/>
        <param key="iri" value="3.4"/>
    </edge>
    <edge id="W4" from="a5" to="a4" name="Main Street" priority="-1">
        <lane id="W4_0" index="0" speed="13.89" length="385.60" shape="2292.80,304.80 1907.20,304.80"/>
        <lane id="W4_1" index="1" speed="13.89" length="385.60" shape="2292.80,301.60 1907.20,301.60"/>
        <param key="iri" value="5.6"/>
    </edge>
    <edge id="W5" from="a6" to="a5" name="Main Street" priority="-1">
        <lane id="W5_0" index="0" speed="13.89" length="392.80" shape="2700.00,304.80 2307.20,304.80"/>
        <lane id="W5_1" index="1" speed="13.89" length="392.80" shape="2700.00,301.60 2307.20,301.60"/>
        <param key="iri" value="2.2"/>
    </edge>
    <edge id="Win" from="e" to="a6" name="Main Street" priority="-1">
        <lane id="Win_0" index="0" speed="13.89" length="300.00" shape="3000.00,304.80 2700.00,304.80"/>
        <lane id="Win_1" index="1" speed="13.89" length="300.00" shape="3000.00,301.60 2700.00,301.60"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="Wout" from="a0" to="w" name="Main Street" priority="-1">
        <lane id="Wout_0" index="0" speed="13.89" length="300.00" shape="300.00,304.80 0.00,304.80"/>
        <lane id="Wout_1" index="1" speed="13.89" length="300.00" shape="300.00,301.60 0.00,301.60"/>
        <param key="iri" value="2.5"/>
    </edge>

    <tlLogic id="a1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="a2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="a3" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="a4" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="a5" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="37" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
    </tlLogic>

    <junction id="a0" type="priority" x="300.00" y="300.00" incLanes="W0_0 W0_1 Ein_0 Ein_1" intLanes=":a0_0_0 :a0_0_1 :a0_2_0 :a0_2_1" shape="300.00,306.40 300.00,293.60 300.00,306.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="a1" type="traffic_light" x="700.00" y="300.00" incLanes="N1in_0 W1_0 W1_1 S1in_0 E0_0 E0_1" intLanes=":a1_0_0 :a1_1_0 :a1_14_0 :a1_3_0 :a1_4_0 :a1_4_1 :a1_15_0 :a1_7_0 :a1_8_0 :a1_16_0 :a1_10_0 :a1_11_0 :a1_11_1 :a1_17_0" shape="696.80,310.40 703.20,310.40 703.64,308.18 704.20,307.40 704.98,306.84 705.98,306.51 707.20,306.40 707.20,293.60 704.98,293.16 704.20,292.60 703.64,291.82 703.31,290.82 703.20,289.60 696.80,289.60 696.36,291.82 695.80,292.60 695.02,293.16 694.02,293.49 692.80,293.60 692.80,306.40 695.02,306.84 695.80,307.40 696.36,308.18 696.69,309.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a2" type="traffic_light" x="1100.00" y="300.00" incLanes="N2in_0 W2_0 W2_1 S2in_0 E1_0 E1_1" intLanes=":a2_0_0 :a2_1_0 :a2_14_0 :a2_3_0 :a2_4_0 :a2_4_1 :a2_15_0 :a2_7_0 :a2_8_0 :a2_16_0 :a2_10_0 :a2_11_0 :a2_11_1 :a2_17_0" shape="1096.80,310.40 1103.20,310.40 1103.64,308.18 1104.20,307.40 1104.98,306.84 1105.98,306.51 1107.20,306.40 1107.20,293.60 1104.98,293.16 1104.20,292.60 1103.64,291.82 1103.31,290.82 1103.20,289.60 1096.80,289.60 1096.36,291.82 1095.80,292.60 1095.02,293.16 1094.02,293.49 1092.80,293.60 1092.80,306.40 1095.02,306.84 1095.80,307.40 1096.36,308.18 1096.69,309.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a3" type="traffic_light" x="1500.00" y="300.00" incLanes="N3in_0 W3_0 W3_1 S3in_0 E2_0 E2_1" intLanes=":a3_0_0 :a3_1_0 :a3_14_0 :a3_3_0 :a3_4_0 :a3_4_1 :a3_15_0 :a3_7_0 :a3_8_0 :a3_16_0 :a3_10_0 :a3_11_0 :a3_11_1 :a3_17_0" shape="1496.80,310.40 1503.20,310.40 1503.64,308.18 1504.20,307.40 1504.98,306.84 1505.98,306.51 1507.20,306.40 1507.20,293.60 1504.98,293.16 1504.20,292.60 1503.64,291.82 1503.31,290.82 1503.20,289.60 1496.80,289.60 1496.36,291.82 1495.80,292.60 1495.02,293.16 1494.02,293.49 1492.80,293.60 1492.80,306.40 1495.02,306.84 1495.80,307.40 1496.36,308.18 1496.69,309.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a4" type="traffic_light" x="1900.00" y="300.00" incLanes="N4in_0 W4_0 W4_1 S4in_0 E3_0 E3_1" intLanes=":a4_0_0 :a4_1_0 :a4_14_0 :a4_3_0 :a4_4_0 :a4_4_1 :a4_15_0 :a4_7_0 :a4_8_0 :a4_16_0 :a4_10_0 :a4_11_0 :a4_11_1 :a4_17_0" shape="1896.80,310.40 1903.20,310.40 1903.64,308.18 1904.20,307.40 1904.98,306.84 1905.98,306.51 1907.20,306.40 1907.20,293.60 1904.98,293.16 1904.20,292.60 1903.64,291.82 1903.31,290.82 1903.20,289.60 1896.80,289.60 1896.36,291.82 1895.80,292.60 1895.02,293.16 1894.02,293.49 1892.80,293.60 1892.80,306.40 1895.02,306.84 1895.80,307.40 1896.36,308.18 1896.69,309.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a5" type="traffic_light" x="2300.00" y="300.00" incLanes="N5in_0 W5_0 W5_1 S5in_0 E4_0 E4_1" intLanes=":a5_0_0 :a5_1_0 :a5_14_0 :a5_3_0 :a5_4_0 :a5_4_1 :a5_15_0 :a5_7_0 :a5_8_0 :a5_16_0 :a5_10_0 :a5_11_0 :a5_11_1 :a5_17_0" shape="2296.80,310.40 2303.20,310.40 2303.64,308.18 2304.20,307.40 2304.98,306.84 2305.98,306.51 2307.20,306.40 2307.20,293.60 2304.98,293.16 2304.20,292.60 2303.64,291.82 2303.31,290.82 2303.20,289.60 2296.80,289.60 2296.36,291.82 2295.80,292.60 2295.02,293.16 2294.02,293.49 2292.80,293.60 2292.80,306.40 2295.02,306.84 2295.80,307.40 2296.36,308.18 2296.69,309.18">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="a6" type="priority" x="2700.00" y="300.00" incLanes="Win_0 Win_1 E5_0 E5_1" intLanes=":a6_0_0 :a6_0_1 :a6_2_0 :a6_2_1" shape="2700.00,306.40 2700.00,293.60 2700.00,306.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="e" type="dead_end" x="3000.00" y="300.00" incLanes="Eout_0 Eout_1" intLanes="" shape="3000.00,300.00 3000.00,293.60 3000.00,300.00"/>
    <junction id="n1" type="dead_end" x="700.00" y="600.00" incLanes="N1out_0" intLanes="" shape="700.00,600.00 703.20,600.00 700.00,600.00"/>
    <junction id="n2" type="dead_end" x="1100.00" y="600.00" incLanes="N2out_0" intLanes="" shape="1100.00,600.00 1103.20,600.00 1100.00,600.00"/>
    <junction id="n3" type="dead_end" x="1500.00" y="600.00" incLanes="N3out_0" intLanes="" shape="1500.00,600.00 1503.20,600.00 1500.00,600.00"/>
    <junction id="n4" type="dead_end" x="1900.00" y="600.00" incLanes="N4out_0" intLanes="" shape="1900.00,600.00 1903.20,600.00 1900.00,600.00"/>
    <junction id="n5" type="dead_end" x="2300.00" y="600.00" incLanes="N5out_0" intLanes="" shape="2300.00,600.00 2303.20,600.00 2300.00,600.00"/>
    <junction id="s1" type="dead_end" x="700.00" y="0.00" incLanes="S1out_0" intLanes="" shape="700.00,0.00 696.80,0.00 700.00,0.00"/>
    <junction id="s2" type="dead_end" x="1100.00" y="0.00" incLanes="S2out_0" intLanes="" shape="1100.00,0.00 1096.80,0.00 1100.00,0.00"/>
    <junction id="s3" type="dead_end" x="1500.00" y="0.00" incLanes="S3out_0" intLanes="" shape="1500.00,0.00 1496.80,0.00 1500.00,0.00"/>
    <junction id="s4" type="dead_end" x="1900.00" y="0.00" incLanes="S4out_0" intLanes="" shape="1900.00,0.00 1896.80,0.00 1900.00,0.00"/>
    <junction id="s5" type="dead_end" x="2300.00" y="0.00" incLanes="S5out_0" intLanes="" shape="2300.00,0.00 2296.80,0.00 2300.00,0.00"/>
    <junction id="w" type="dead_end" x="0.00" y="300.00" incLanes="Wout_0 Wout_1" intLanes="" shape="0.00,300.00 0.00,306.40 0.00,300.00"/>

    <junction id=":a1_14_0" type="internal" x="699.06" y="304.89" incLanes=":a1_2_0 S1in_0" intLanes=":a1_4_0 :a1_4_1 :a1_6_0 :a1_7_0 :a1_8_0 :a1_11_0 :a1_11_1 :a1_13_0"/>
    <junction id=":a1_15_0" type="internal" x="703.56" y="300.89" incLanes=":a1_6_0 E0_0 E0_1" intLanes=":a1_1_0 :a1_2_0 :a1_8_0 :a1_9_0 :a1_10_0 :a1_11_0 :a1_11_1"/>
    <junction id=":a1_16_0" type="internal" x="700.94" y="295.11" incLanes=":a1_9_0 N1in_0" intLanes=":a1_0_0 :a1_1_0 :a1_4_0 :a1_4_1 :a1_6_0 :a1_11_0 :a1_11_1 :a1_13_0"/>
    <junction id=":a1_17_0" type="internal" x="696.44" y="299.11" incLanes=":a1_13_0 W1_0 W1_1" intLanes=":a1_1_0 :a1_2_0 :a1_3_0 :a1_4_0 :a1_4_1 :a1_8_0 :a1_9_0"/>
    <junction id=":a2_14_0" type="internal" x="1099.06" y="304.89" incLanes=":a2_2_0 S2in_0" intLanes=":a2_4_0 :a2_4_1 :a2_6_0 :a2_7_0 :a2_8_0 :a2_11_0 :a2_11_1 :a2_13_0"/>
    <junction id=":a2_15_0" type="internal" x="1103.56" y="300.89" incLanes=":a2_6_0 E1_0 E1_1" intLanes=":a2_1_0 :a2_2_0 :a2_8_0 :a2_9_0 :a2_10_0 :a2_11_0 :a2_11_1"/>
    <junction id=":a2_16_0" type="internal" x="1100.94" y="295.11" incLanes=":a2_9_0 N2in_0" intLanes=":a2_0_0 :a2_1_0 :a2_4_0 :a2_4_1 :a2_6_0 :a2_11_0 :a2_11_1 :a2_13_0"/>
    <junction id=":a2_17_0" type="internal" x="1096.44" y="299.11" incLanes=":a2_13_0 W2_0 W2_1" intLanes=":a2_1_0 :a2_2_0 :a2_3_0 :a2_4_0 :a2_4_1 :a2_8_0 :a2_9_0"/>
    <junction id=":a3_14_0" type="internal" x="1499.06" y="304.89" incLanes=":a3_2_0 S3in_0" intLanes=":a3_4_0 :a3_4_1 :a3_6_0 :a3_7_0 :a3_8_0 :a3_11_0 :a3_11_1 :a3_13_0"/>
    <junction id=":a3_15_0" type="internal" x="1503.56" y="300.89" incLanes=":a3_6_0 E2_0 E2_1" intLanes=":a3_1_0 :a3_2_0 :a3_8_0 :a3_9_0 :a3_10_0 :a3_11_0 :a3_11_1"/>
    <junction id=":a3_16_0" type="internal" x="1500.94" y="295.11" incLanes=":a3_9_0 N3in_0" intLanes=":a3_0_0 :a3_1_0 :a3_4_0 :a3_4_1 :a3_6_0 :a3_11_0 :a3_11_1 :a3_13_0"/>
    <junction id=":a3_17_0" type="internal" x="1496.44" y="299.11" incLanes=":a3_13_0 W3_0 W3_1" intLanes=":a3_1_0 :a3_2_0 :a3_3_0 :a3_4_0 :a3_4_1 :a3_8_0 :a3_9_0"/>
    <junction id=":a4_14_0" type="internal" x="1899.06" y="304.89" incLanes=":a4_2_0 S4in_0" intLanes=":a4_4_0 :a4_4_1 :a4_6_0 :a4_7_0 :a4_8_0 :a4_11_0 :a4_11_1 :a4_13_0"/>
    <junction id=":a4_15_0" type="internal" x="1903.56" y="300.89" incLanes=":a4_6_0 E3_0 E3_1" intLanes=":a4_1_0 :a4_2_0 :a4_8_0 :a4_9_0 :a4_10_0 :a4_11_0 :a4_11_1"/>
    <junction id=":a4_16_0" type="internal" x="1900.94" y="295.11" incLanes=":a4_9_0 N4in_0" intLanes=":a4_0_0 :a4_1_0 :a4_4_0 :a4_4_1 :a4_6_0 :a4_11_0 :a4_11_1 :a4_13_0"/>
    <junction id=":a4_17_0" type="internal" x="1896.44" y="299.11" incLanes=":a4_13_0 W4_0 W4_1" intLanes=":a4_1_0 :a4_2_0 :a4_3_0 :a4_4_0 :a4_4_1 :a4_8_0 :a4_9_0"/>
    <junction id=":a5_14_0" type="internal" x="2299.06" y="304.89" incLanes=":a5_2_0 S5in_0" intLanes=":a5_4_0 :a5_4_1 :a5_6_0 :a5_7_0 :a5_8_0 :a5_11_0 :a5_11_1 :a5_13_0"/>
    <junction id=":a5_15_0" type="internal" x="2303.56" y="300.89" incLanes=":a5_6_0 E4_0 E4_1" intLanes=":a5_1_0 :a5_2_0 :a5_8_0 :a5_9_0 :a5_10_0 :a5_11_0 :a5_11_1"/>
    <junction id=":a5_16_0" type="internal" x="2300.94" y="295.11" incLanes=":a5_9_0 N5in_0" intLanes=":a5_0_0 :a5_1_0 :a5_4_0 :a5_4_1 :a5_6_0 :a5_11_0 :a5_11_1 :a5_13_0"/>
    <junction id=":a5_17_0" type="internal" x="2296.44" y="299.11" incLanes=":a5_13_0 W5_0 W5_1" intLanes=":a5_1_0 :a5_2_0 :a5_3_0 :a5_4_0 :a5_4_1 :a5_8_0 :a5_9_0"/>

    <connection from="E0" to="S1out" fromLane="0" toLane="0" via=":a1_10_0" tl="a1" linkIndex="10" dir="r" state="O"/>
    <connection from="E0" to="E1" fromLane="0" toLane="0" via=":a1_11_0" tl="a1" linkIndex="11" dir="s" state="O"/>
    <connection from="E0" to="E1" fromLane="1" toLane="1" via=":a1_11_1" tl="a1" linkIndex="12" dir="s" state="O"/>
    <connection from="E0" to="N1out" fromLane="1" toLane="0" via=":a1_13_0" tl="a1" linkIndex="13" dir="l" state="o"/>
    <connection from="E1" to="S2out" fromLane="0" toLane="0" via=":a2_10_0" tl="a2" linkIndex="10" dir="r" state="O"/>
    <connection from="E1" to="E2" fromLane="0" toLane="0" via=":a2_11_0" tl="a2" linkIndex="11" dir="s" state="O"/>
    <connection from="E1" to="E2" fromLane="1" toLane="1" via=":a2_11_1" tl="a2" linkIndex="12" dir="s" state="O"/>
    <connection from="E1" to="N2out" fromLane="1" toLane="0" via=":a2_13_0" tl="a2" linkIndex="13" dir="l" state="o"/>
    <connection from="E2" to="S3out" fromLane="0" toLane="0" via=":a3_10_0" tl="a3" linkIndex="10" dir="r" state="O"/>
    <connection from="E2" to="E3" fromLane="0" toLane="0" via=":a3_11_0" tl="a3" linkIndex="11" dir="s" state="O"/>
    <connection from="E2" to="E3" fromLane="1" toLane="1" via=":a3_11_1" tl="a3" linkIndex="12" dir="s" state="O"/>
    <connection from="E2" to="N3out" fromLane="1" toLane="0" via=":a3_13_0" tl="a3" linkIndex="13" dir="l" state="o"/>
    <connection from="E3" to="S4out" fromLane="0" toLane="0" via=":a4_10_0" tl="a4" linkIndex="10" dir="r" state="O"/>
    <connection from="E3" to="E4" fromLane="0" toLane="0" via=":a4_11_0" tl="a4" linkIndex="11" dir="s" state="O"/>
    <connection from="E3" to="E4" fromLane="1" toLane="1" via=":a4_11_1" tl="a4" linkIndex="12" dir="s" state="O"/>
    <connection from="E3" to="N4out" fromLane="1" toLane="0" via=":a4_13_0" tl="a4" linkIndex="13" dir="l" state="o"/>
    <connection from="E4" to="S5out" fromLane="0" toLane="0" via=":a5_10_0" tl="a5" linkIndex="10" dir="r" state="O"/>
    <connection from="E4" to="E5" fromLane="0" toLane="0" via=":a5_11_0" tl="a5" linkIndex="11" dir="s" state="O"/>
    <connection from="E4" to="E5" fromLane="1" toLane="1" via=":a5_11_1" tl="a5" linkIndex="12" dir="s" state="O"/>
    <connection from="E4" to="N5out" fromLane="1" toLane="0" via=":a5_13_0" tl="a5" linkIndex="13" dir="l" state="o"/>
    <connection from="E5" to="Eout" fromLane="0" toLane="0" via=":a6_2_0" dir="s" state="M"/>
    <connection from="E5" to="Eout" fromLane="1" toLane="1" via=":a6_2_1" dir="s" state="M"/>
    <connection from="Ein" to="E0" fromLane="0" toLane="0" via=":a0_2_0" dir="s" state="M"/>
    <connection from="Ein" to="E0" fromLane="1" toLane="1" via=":a0_2_1" dir="s" state="M"/>
    <connection from="N1in" to="W0" fromLane="0" toLane="0" via=":a1_0_0" tl="a1" linkIndex="0" dir="r" state="o"/>
    <connection from="N1in" to="S1out" fromLane="0" toLane="0" via=":a1_1_0" tl="a1" linkIndex="1" dir="s" state="o"/>
    <connection from="N1in" to="E1" fromLane="0" toLane="1" via=":a1_2_0" tl="a1" linkIndex="2" dir="l" state="o"/>
    <connection from="N2in" to="W1" fromLane="0" toLane="0" via=":a2_0_0" tl="a2" linkIndex="0" dir="r" state="o"/>
    <connection from="N2in" to="S2out" fromLane="0" toLane="0" via=":a2_1_0" tl="a2" linkIndex="1" dir="s" state="o"/>
    <connection from="N2in" to="E2" fromLane="0" toLane="1" via=":a2_2_0" tl="a2" linkIndex="2" dir="l" state="o"/>
    <connection from="N3in" to="W2" fromLane="0" toLane="0" via=":a3_0_0" tl="a3" linkIndex="0" dir="r" state="o"/>
    <connection from="N3in" to="S3out" fromLane="0" toLane="0" via=":a3_1_0" tl="a3" linkIndex="1" dir="s" state="o"/>
    <connection from="N3in" to="E3" fromLane="0" toLane="1" via=":a3_2_0" tl="a3" linkIndex="2" dir="l" state="o"/>
    <connection from="N4in" to="W3" fromLane="0" toLane="0" via=":a4_0_0" tl="a4" linkIndex="0" dir="r" state="o"/>
    <connection from="N4in" to="S4out" fromLane="0" toLane="0" via=":a4_1_0" tl="a4" linkIndex="1" dir="s" state="o"/>
    <connection from="N4in" to="E4" fromLane="0" toLane="1" via=":a4_2_0" tl="a4" linkIndex="2" dir="l" state="o"/>
    <connection from="N5in" to="W4" fromLane="0" toLane="0" via=":a5_0_0" tl="a5" linkIndex="0" dir="r" state="o"/>
    <connection from="N5in" to="S5out" fromLane="0" toLane="0" via=":a5_1_0" tl="a5" linkIndex="1" dir="s" state="o"/>
    <connection from="N5in" to="E5" fromLane="0" toLane="1" via=":a5_2_0" tl="a5" linkIndex="2" dir="l" state="o"/>
    <connection from="S1in" to="E1" fromLane="0" toLane="0" via=":a1_7_0" tl="a1" linkIndex="7" dir="r" state="o"/>
    <connection from="S1in" to="N1out" fromLane="0" toLane="0" via=":a1_8_0" tl="a1" linkIndex="8" dir="s" state="o"/>
    <connection from="S1in" to="W0" fromLane="0" toLane="1" via=":a1_9_0" tl="a1" linkIndex="9" dir="l" state="o"/>
    <connection from="S2in" to="E2" fromLane="0" toLane="0" via=":a2_7_0" tl="a2" linkIndex="7" dir="r" state="o"/>
    <connection from="S2in" to="N2out" fromLane="0" toLane="0" via=":a2_8_0" tl="a2" linkIndex="8" dir="s" state="o"/>
    <connection from="S2in" to="W1" fromLane="0" toLane="1" via=":a2_9_0" tl="a2" linkIndex="9" dir="l" state="o"/>
    <connection from="S3in" to="E3" fromLane="0" toLane="0" via=":a3_7_0" tl="a3" linkIndex="7" dir="r" state="o"/>
    <connection from="S3in" to="N3out" fromLane="0" toLane="0" via=":a3_8_0" tl="a3" linkIndex="8" dir="s" state="o"/>
    <connection from="S3in" to="W2" fromLane="0" toLane="1" via=":a3_9_0" tl="a3" linkIndex="9" dir="l" state="o"/>
    <connection from="S4in" to="E4" fromLane="0" toLane="0" via=":a4_7_0" tl="a4" linkIndex="7" dir="r" state="o"/>
    <connection from="S4in" to="N4out" fromLane="0" toLane="0" via=":a4_8_0" tl="a4" linkIndex="8" dir="s" state="o"/>
    <connection from="S4in" to="W3" fromLane="0" toLane="1" via=":a4_9_0" tl="a4" linkIndex="9" dir="l" state="o"/>
    <connection from="S5in" to="E5" fromLane="0" toLane="0" via=":a5_7_0" tl="a5" linkIndex="7" dir="r" state="o"/>
    <connection from="S5in" to="N5out" fromLane="0" toLane="0" via=":a5_8_0" tl="a5" linkIndex="8" dir="s" state="o"/>
    <connection from="S5in" to="W4" fromLane="0" toLane="1" via=":a5_9_0" tl="a5" linkIndex="9" dir="l" state="o"/>
    <connection from="W0" to="Wout" fromLane="0" toLane="0" via=":a0_0_0" dir="s" state="M"/>
    <connection from="W0" to="Wout" fromLane="1" toLane="1" via=":a0_0_1" dir="s" state="M"/>
    <connection from="W1" to="N1out" fromLane="0" toLane="0" via=":a1_3_0" tl="a1" linkIndex="3" dir="r" state="O"/>
    <connection from="W1" to="W0" fromLane="0" toLane="0" via=":a1_4_0" tl="a1" linkIndex="4" dir="s" state="O"/>
    <connection from="W1" to="W0" fromLane="1" toLane="1" via=":a1_4_1" tl="a1" linkIndex="5" dir="s" state="O"/>
    <connection from="W1" to="S1out" fromLane="1" toLane="0" via=":a1_6_0" tl="a1" linkIndex="6" dir="l" state="o"/>
    <connection from="W2" to="N2out" fromLane="0" toLane="0" via=":a2_3_0" tl="a2" linkIndex="3" dir="r" state="O"/>
    <connection from="W2" to="W1" fromLane="0" toLane="0" via=":a2_4_0" tl="a2" linkIndex="4" dir="s" state="O"/>
    <connection from="W2" to="W1" fromLane="1" toLane="1" via=":a2_4_1" tl="a2" linkIndex="5" dir="s" state="O"/>
    <connection from="W2" to="S2out" fromLane="1" toLane="0" via=":a2_6_0" tl="a2" linkIndex="6" dir="l" state="o"/>
    <connection from="W3" to="N3out" fromLane="0" toLane="0" via=":a3_3_0" tl="a3" linkIndex="3" dir="r" state="O"/>
    <connection from="W3" to="W2" fromLane="0" toLane="0" via=":a3_4_0" tl="a3" linkIndex="4" dir="s" state="O"/>
    <connection from="W3" to="W2" fromLane="1" toLane="1" via=":a3_4_1" tl="a3" linkIndex="5" dir="s" state="O"/>
    <connection from="W3" to="S3out" fromLane="1" toLane="0" via=":a3_6_0" tl="a3" linkIndex="6" dir="l" state="o"/>
    <connection from="W4" to="N4out" fromLane="0" toLane="0" via=":a4_3_0" tl="a4" linkIndex="3" dir="r" state="O"/>
    <connection from="W4" to="W3" fromLane="0" toLane="0" via=":a4_4_0" tl="a4" linkIndex="4" dir="s" state="O"/>
    <connection from="W4" to="W3" fromLane="1" toLane="1" via=":a4_4_1" tl="a4" linkIndex="5" dir="s" state="O"/>
    <connection from="W4" to="S4out" fromLane="1" toLane="0" via=":a4_6_0" tl="a4" linkIndex="6" dir="l" state="o"/>
    <connection from="W5" to="N5out" fromLane="0" toLane="0" via=":a5_3_0" tl="a5" linkIndex="3" dir="r" state="O"/>
    <connection from="W5" to="W4" fromLane="0" toLane="0" via=":a5_4_0" tl="a5" linkIndex="4" dir="s" state="O"/>
    <connection from="W5" to="W4" fromLane="1" toLane="1" via=":a5_4_1" tl="a5" linkIndex="5" dir="s" state="O"/>
    <connection from="W5" to="S5out" fromLane="1" toLane="0" via=":a5_6_0" tl="a5" linkIndex="6" dir="l" state="o"/>
    <connection from="Win" to="W5" fromLane="0" toLane="0" via=":a6_0_0" dir="s" state="M"/>
    <connection from="Win" to="W5" fromLane="1" toLane="1" via=":a6_0_1" dir="s" state="M"/>

    <connection from=":a0_0" to="Wout" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_0" to="Wout" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a0_2" to="E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_2" to="E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a1_0" to="W0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a1_1" to="S1out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_2" to="E1" fromLane="0" toLane="1" via=":a1_14_0" dir="l" state="m"/>
    <connection from=":a1_14" to="E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a1_3" to="N1out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a1_4" to="W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_4" to="W0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a1_6" to="S1out" fromLane="0" toLane="0" via=":a1_15_0" dir="l" state="m"/>
    <connection from=":a1_15" to="S1out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a1_7" to="E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a1_8" to="N1out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_9" to="W0" fromLane="0" toLane="1" via=":a1_16_0" dir="l" state="m"/>
    <connection from=":a1_16" to="W0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a1_10" to="S1out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a1_11" to="E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_11" to="E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a1_13" to="N1out" fromLane="0" toLane="0" via=":a1_17_0" dir="l" state="m"/>
    <connection from=":a1_17" to="N1out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a2_0" to="W1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a2_1" to="S2out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_2" to="E2" fromLane="0" toLane="1" via=":a2_14_0" dir="l" state="m"/>
    <connection from=":a2_14" to="E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a2_3" to="N2out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a2_4" to="W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_4" to="W1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a2_6" to="S2out" fromLane="0" toLane="0" via=":a2_15_0" dir="l" state="m"/>
    <connection from=":a2_15" to="S2out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a2_7" to="E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a2_8" to="N2out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_9" to="W1" fromLane="0" toLane="1" via=":a2_16_0" dir="l" state="m"/>
    <connection from=":a2_16" to="W1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a2_10" to="S2out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a2_11" to="E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_11" to="E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a2_13" to="N2out" fromLane="0" toLane="0" via=":a2_17_0" dir="l" state="m"/>
    <connection from=":a2_17" to="N2out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a3_0" to="W2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a3_1" to="S3out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_2" to="E3" fromLane="0" toLane="1" via=":a3_14_0" dir="l" state="m"/>
    <connection from=":a3_14" to="E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a3_3" to="N3out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a3_4" to="W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_4" to="W2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a3_6" to="S3out" fromLane="0" toLane="0" via=":a3_15_0" dir="l" state="m"/>
    <connection from=":a3_15" to="S3out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a3_7" to="E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a3_8" to="N3out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_9" to="W2" fromLane="0" toLane="1" via=":a3_16_0" dir="l" state="m"/>
    <connection from=":a3_16" to="W2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a3_10" to="S3out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a3_11" to="E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_11" to="E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a3_13" to="N3out" fromLane="0" toLane="0" via=":a3_17_0" dir="l" state="m"/>
    <connection from=":a3_17" to="N3out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a4_0" to="W3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a4_1" to="S4out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_2" to="E4" fromLane="0" toLane="1" via=":a4_14_0" dir="l" state="m"/>
    <connection from=":a4_14" to="E4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a4_3" to="N4out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a4_4" to="W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_4" to="W3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a4_6" to="S4out" fromLane="0" toLane="0" via=":a4_15_0" dir="l" state="m"/>
    <connection from=":a4_15" to="S4out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a4_7" to="E4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a4_8" to="N4out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_9" to="W3" fromLane="0" toLane="1" via=":a4_16_0" dir="l" state="m"/>
    <connection from=":a4_16" to="W3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a4_10" to="S4out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a4_11" to="E4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_11" to="E4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a4_13" to="N4out" fromLane="0" toLane="0" via=":a4_17_0" dir="l" state="m"/>
    <connection from=":a4_17" to="N4out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a5_0" to="W4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a5_1" to="S5out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_2" to="E5" fromLane="0" toLane="1" via=":a5_14_0" dir="l" state="m"/>
    <connection from=":a5_14" to="E5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a5_3" to="N5out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a5_4" to="W4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_4" to="W4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a5_6" to="S5out" fromLane="0" toLane="0" via=":a5_15_0" dir="l" state="m"/>
    <connection from=":a5_15" to="S5out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a5_7" to="E5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a5_8" to="N5out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_9" to="W4" fromLane="0" toLane="1" via=":a5_16_0" dir="l" state="m"/>
    <connection from=":a5_16" to="W4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a5_10" to="S5out" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":a5_11" to="E5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_11" to="E5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a5_13" to="N5out" fromLane="0" toLane="0" via=":a5_17_0" dir="l" state="m"/>
    <connection from=":a5_17" to="N5out" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":a6_0" to="W5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a6_0" to="W5" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a6_2" to="Eout" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a6_2" to="Eout" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
