<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T16:50:32.064746+00:00 by Eclipse SUMO netconvert 1.28.0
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

    <location netOffset="0.00,300.00" convBoundary="0.00,0.00,2400.00,600.00" origBoundary="0.00,-300.00,2400.00,300.00" projParameter="!"/>

    <edge id=":a1_0" function="internal">
        <lane id=":a1_0_0" index="0" speed="6.51" length="9.03" shape="398.40,310.40 398.05,307.95 397.00,306.20 395.25,305.15 392.80,304.80"/>
    </edge>
    <edge id=":a1_1" function="internal">
        <lane id=":a1_1_0" index="0" speed="11.11" length="20.80" shape="398.40,310.40 398.40,289.60"/>
    </edge>
    <edge id=":a1_2" function="internal">
        <lane id=":a1_2_0" index="0" speed="8.67" length="5.56" shape="398.40,310.40 398.95,305.15 399.06,304.89"/>
    </edge>
    <edge id=":a1_14" function="internal">
        <lane id=":a1_14_0" index="0" speed="8.67" length="11.29" shape="399.06,304.89 400.60,301.40 403.35,299.15 407.20,298.40"/>
    </edge>
    <edge id=":a1_3" function="internal">
        <lane id=":a1_3_0" index="0" speed="6.51" length="9.03" shape="407.20,304.80 404.75,305.15 403.00,306.20 401.95,307.95 401.60,310.40"/>
    </edge>
    <edge id=":a1_4" function="internal">
        <lane id=":a1_4_0" index="0" speed="13.89" length="14.40" shape="407.20,304.80 392.80,304.80"/>
        <lane id=":a1_4_1" index="1" speed="13.89" length="14.40" shape="407.20,301.60 392.80,301.60"/>
    </edge>
    <edge id=":a1_6" function="internal">
        <lane id=":a1_6_0" index="0" speed="8.67" length="3.71" shape="407.20,301.60 403.56,300.89"/>
    </edge>
    <edge id=":a1_15" function="internal">
        <lane id=":a1_15_0" index="0" speed="8.67" length="13.14" shape="403.56,300.89 403.35,300.85 400.60,298.60 398.95,294.85 398.40,289.60"/>
    </edge>
    <edge id=":a1_7" function="internal">
        <lane id=":a1_7_0" index="0" speed="6.51" length="9.03" shape="401.60,289.60 401.95,292.05 403.00,293.80 404.75,294.85 407.20,295.20"/>
    </edge>
    <edge id=":a1_8" function="internal">
        <lane id=":a1_8_0" index="0" speed="11.11" length="20.80" shape="401.60,289.60 401.60,310.40"/>
    </edge>
    <edge id=":a1_9" function="internal">
        <lane id=":a1_9_0" index="0" speed="8.67" length="5.56" shape="401.60,289.60 401.05,294.85 400.94,295.11"/>
    </edge>
    <edge id=":a1_16" function="internal">
        <lane id=":a1_16_0" index="0" speed="8.67" length="11.29" shape="400.94,295.11 399.40,298.60 396.65,300.85 392.80,301.60"/>
    </edge>
    <edge id=":a1_10" function="internal">
        <lane id=":a1_10_0" index="0" speed="6.51" length="9.03" shape="392.80,295.20 395.25,294.85 397.00,293.80 398.05,292.05 398.40,289.60"/>
    </edge>
    <edge id=":a1_11" function="internal">
        <lane id=":a1_11_0" index="0" speed="13.89" length="14.40" shape="392.80,295.20 407.20,295.20"/>
        <lane id=":a1_11_1" index="1" speed="13.89" length="14.40" shape="392.80,298.40 407.20,298.40"/>
    </edge>
    <edge id=":a1_13" function="internal">
        <lane id=":a1_13_0" index="0" speed="8.67" length="3.71" shape="392.80,298.40 396.44,299.11"/>
    </edge>
    <edge id=":a1_17" function="internal">
        <lane id=":a1_17_0" index="0" speed="8.67" length="13.14" shape="396.44,299.11 396.65,299.15 399.40,301.40 401.05,305.15 401.60,310.40"/>
    </edge>
    <edge id=":a2_0" function="internal">
        <lane id=":a2_0_0" index="0" speed="6.51" length="9.03" shape="798.40,310.40 798.05,307.95 797.00,306.20 795.25,305.15 792.80,304.80"/>
    </edge>
    <edge id=":a2_1" function="internal">
        <lane id=":a2_1_0" index="0" speed="11.11" length="20.80" shape="798.40,310.40 798.40,289.60"/>
    </edge>
    <edge id=":a2_2" function="internal">
        <lane id=":a2_2_0" index="0" speed="8.67" length="5.56" shape="798.40,310.40 798.95,305.15 799.06,304.89"/>
    </edge>
    <edge id=":a2_14" function="internal">
        <lane id=":a2_14_0" index="0" speed="8.67" length="11.29" shape="799.06,304.89 800.60,301.40 803.35,299.15 807.20,298.40"/>
    </edge>
    <edge id=":a2_3" function="internal">
        <lane id=":a2_3_0" index="0" speed="6.51" length="9.03" shape="807.20,304.80 804.75,305.15 803.00,306.20 801.95,307.95 801.60,310.40"/>
    </edge>
    <edge id=":a2_4" function="internal">
        <lane id=":a2_4_0" index="0" speed="13.89" length="14.40" shape="807.20,304.80 792.80,304.80"/>
        <lane id=":a2_4_1" index="1" speed="13.89" length="14.40" shape="807.20,301.60 792.80,301.60"/>
    </edge>
    <edge id=":a2_6" function="internal">
        <lane id=":a2_6_0" index="0" speed="8.67" length="3.71" shape="807.20,301.60 803.56,300.89"/>
    </edge>
    <edge id=":a2_15" function="internal">
        <lane id=":a2_15_0" index="0" speed="8.67" length="13.14" shape="803.56,300.89 803.35,300.85 800.60,298.60 798.95,294.85 798.40,289.60"/>
    </edge>
    <edge id=":a2_7" function="internal">
        <lane id=":a2_7_0" index="0" speed="6.51" length="9.03" shape="801.60,289.60 801.95,292.05 803.00,293.80 804.75,294.85 807.20,295.20"/>
    </edge>
    <edge id=":a2_8" function="internal">
        <lane id=":a2_8_0" index="0" speed="11.11" length="20.80" shape="801.60,289.60 801.60,310.40"/>
    </edge>
    <edge id=":a2_9" function="internal">
        <lane id=":a2_9_0" index="0" speed="8.67" length="5.56" shape="801.60,289.60 801.05,294.85 800.94,295.11"/>
    </edge>
    <edge id=":a2_16" function="internal">
        <lane id=":a2_16_0" index="0" speed="8.67" length="11.29" shape="800.94,295.11 799.40,298.60 796.65,300.85 792.80,301.60"/>
    </edge>
    <edge id=":a2_10" function="internal">
        <lane id=":a2_10_0" index="0" speed="6.51" length="9.03" shape="792.80,295.20 795.25,294.85 797.00,293.80 798.05,292.05 798.40,289.60"/>
    </edge>
    <edge id=":a2_11" function="internal">
        <lane id=":a2_11_0" index="0" speed="13.89" length="14.40" shape="792.80,295.20 807.20,295.20"/>
        <lane id=":a2_11_1" index="1" speed="13.89" length="14.40" shape="792.80,298.40 807.20,298.40"/>
    </edge>
    <edge id=":a2_13" function="internal">
        <lane id=":a2_13_0" index="0" speed="8.67" length="3.71" shape="792.80,298.40 796.44,299.11"/>
    </edge>
    <edge id=":a2_17" function="internal">
        <lane id=":a2_17_0" index="0" speed="8.67" length="13.14" shape="796.44,299.11 796.65,299.15 799.40,301.40 801.05,305.15 801.60,310.40"/>
    </edge>
    <edge id=":a3_0" function="internal">
        <lane id=":a3_0_0" index="0" speed="6.51" length="9.03" shape="1198.40,310.40 1198.05,307.95 1197.00,306.20 1195.25,305.15 1192.80,304.80"/>
    </edge>
    <edge id=":a3_1" function="internal">
        <lane id=":a3_1_0" index="0" speed="11.11" length="20.80" shape="1198.40,310.40 1198.40,289.60"/>
    </edge>
    <edge id=":a3_2" function="internal">
        <lane id=":a3_2_0" index="0" speed="8.67" length="5.56" shape="1198.40,310.40 1198.95,305.15 1199.06,304.89"/>
    </edge>
    <edge id=":a3_14" function="internal">
        <lane id=":a3_14_0" index="0" speed="8.67" length="11.29" shape="1199.06,304.89 1200.60,301.40 1203.35,299.15 1207.20,298.40"/>
    </edge>
    <edge id=":a3_3" function="internal">
        <lane id=":a3_3_0" index="0" speed="6.51" length="9.03" shape="1207.20,304.80 1204.75,305.15 1203.00,306.20 1201.95,307.95 1201.60,310.40"/>
    </edge>
    <edge id=":a3_4" function="internal">
        <lane id=":a3_4_0" index="0" speed="13.89" length="14.40" shape="1207.20,304.80 1192.80,304.80"/>
        <lane id=":a3_4_1" index="1" speed="13.89" length="14.40" shape="1207.20,301.60 1192.80,301.60"/>
    </edge>
    <edge id=":a3_6" function="internal">
        <lane id=":a3_6_0" index="0" speed="8.67" length="3.71" shape="1207.20,301.60 1203.56,300.89"/>
    </edge>
    <edge id=":a3_15" function="internal">
        <lane id=":a3_15_0" index="0" speed="8.67" length="13.14" shape="1203.56,300.89 1203.35,300.85 1200.60,298.60 1198.95,294.85 1198.40,289.60"/>
    </edge>
    <edge id=":a3_7" function="internal">
        <lane id=":a3_7_0" index="0" speed="6.51" length="9.03" shape="1201.60,289.60 1201.95,292.05 1203.00,293.80 1204.75,294.85 1207.20,295.20"/>
    </edge>
    <edge id=":a3_8" function="internal">
        <lane id=":a3_8_0" index="0" speed="11.11" length="20.80" shape="1201.60,289.60 1201.60,310.40"/>
    </edge>
    <edge id=":a3_9" function="internal">
        <lane id=":a3_9_0" index="0" speed="8.67" length="5.56" shape="1201.60,289.60 1201.05,294.85 1200.94,295.11"/>
    </edge>
    <edge id=":a3_16" function="internal">
        <lane id=":a3_16_0" index="0" speed="8.67" length="11.29" shape="1200.94,295.11 1199.40,298.60 1196.65,300.85 1192.80,301.60"/>
    </edge>
    <edge id=":a3_10" function="internal">
        <lane id=":a3_10_0" index="0" speed="6.51" length="9.03" shape="1192.80,295.20 1195.25,294.85 1197.00,293.80 1198.05,292.05 1198.40,289.60"/>
    </edge>
    <edge id=":a3_11" function="internal">
        <lane id=":a3_11_0" index="0" speed="13.89" length="14.40" shape="1192.80,295.20 1207.20,295.20"/>
        <lane id=":a3_11_1" index="1" speed="13.89" length="14.40" shape="1192.80,298.40 1207.20,298.40"/>
    </edge>
    <edge id=":a3_13" function="internal">
        <lane id=":a3_13_0" index="0" speed="8.67" length="3.71" shape="1192.80,298.40 1196.44,299.11"/>
    </edge>
    <edge id=":a3_17" function="internal">
        <lane id=":a3_17_0" index="0" speed="8.67" length="13.14" shape="1196.44,299.11 1196.65,299.15 1199.40,301.40 1201.05,305.15 1201.60,310.40"/>
    </edge>
    <edge id=":a4_0" function="internal">
        <lane id=":a4_0_0" index="0" speed="6.51" length="9.03" shape="1598.40,310.40 1598.05,307.95 1597.00,306.20 1595.25,305.15 1592.80,304.80"/>
    </edge>
    <edge id=":a4_1" function="internal">
        <lane id=":a4_1_0" index="0" speed="11.11" length="20.80" shape="1598.40,310.40 1598.40,289.60"/>
    </edge>
    <edge id=":a4_2" function="internal">
        <lane id=":a4_2_0" index="0" speed="8.67" length="5.56" shape="1598.40,310.40 1598.95,305.15 1599.06,304.89"/>
    </edge>
    <edge id=":a4_14" function="internal">
        <lane id=":a4_14_0" index="0" speed="8.67" length="11.29" shape="1599.06,304.89 1600.60,301.40 1603.35,299.15 1607.20,298.40"/>
    </edge>
    <edge id=":a4_3" function="internal">
        <lane id=":a4_3_0" index="0" speed="6.51" length="9.03" shape="1607.20,304.80 1604.75,305.15 1603.00,306.20 1601.95,307.95 1601.60,310.40"/>
    </edge>
    <edge id=":a4_4" function="internal">
        <lane id=":a4_4_0" index="0" speed="13.89" length="14.40" shape="1607.20,304.80 1592.80,304.80"/>
        <lane id=":a4_4_1" index="1" speed="13.89" length="14.40" shape="1607.20,301.60 1592.80,301.60"/>
    </edge>
    <edge id=":a4_6" function="internal">
        <lane id=":a4_6_0" index="0" speed="8.67" length="3.71" shape="1607.20,301.60 1603.56,300.89"/>
    </edge>
    <edge id=":a4_15" function="internal">
        <lane id=":a4_15_0" index="0" speed="8.67" length="13.14" shape="1603.56,300.89 1603.35,300.85 1600.60,298.60 1598.95,294.85 1598.40,289.60"/>
    </edge>
    <edge id=":a4_7" function="internal">
        <lane id=":a4_7_0" index="0" speed="6.51" length="9.03" shape="1601.60,289.60 1601.95,292.05 1603.00,293.80 1604.75,294.85 1607.20,295.20"/>
    </edge>
    <edge id=":a4_8" function="internal">
        <lane id=":a4_8_0" index="0" speed="11.11" length="20.80" shape="1601.60,289.60 1601.60,310.40"/>
    </edge>
    <edge id=":a4_9" function="internal">
        <lane id=":a4_9_0" index="0" speed="8.67" length="5.56" shape="1601.60,289.60 1601.05,294.85 1600.94,295.11"/>
    </edge>
    <edge id=":a4_16" function="internal">
        <lane id=":a4_16_0" index="0" speed="8.67" length="11.29" shape="1600.94,295.11 1599.40,298.60 1596.65,300.85 1592.80,301.60"/>
    </edge>
    <edge id=":a4_10" function="internal">
        <lane id=":a4_10_0" index="0" speed="6.51" length="9.03" shape="1592.80,295.20 1595.25,294.85 1597.00,293.80 1598.05,292.05 1598.40,289.60"/>
    </edge>
    <edge id=":a4_11" function="internal">
        <lane id=":a4_11_0" index="0" speed="13.89" length="14.40" shape="1592.80,295.20 1607.20,295.20"/>
        <lane id=":a4_11_1" index="1" speed="13.89" length="14.40" shape="1592.80,298.40 1607.20,298.40"/>
    </edge>
    <edge id=":a4_13" function="internal">
        <lane id=":a4_13_0" index="0" speed="8.67" length="3.71" shape="1592.80,298.40 1596.44,299.11"/>
    </edge>
    <edge id=":a4_17" function="internal">
        <lane id=":a4_17_0" index="0" speed="8.67" length="13.14" shape="1596.44,299.11 1596.65,299.15 1599.40,301.40 1601.05,305.15 1601.60,310.40"/>
    </edge>
    <edge id=":a5_0" function="internal">
        <lane id=":a5_0_0" index="0" speed="6.51" length="9.03" shape="1998.40,310.40 1998.05,307.95 1997.00,306.20 1995.25,305.15 1992.80,304.80"/>
    </edge>
    <edge id=":a5_1" function="internal">
        <lane id=":a5_1_0" index="0" speed="11.11" length="20.80" shape="1998.40,310.40 1998.40,289.60"/>
    </edge>
    <edge id=":a5_2" function="internal">
        <lane id=":a5_2_0" index="0" speed="8.67" length="5.56" shape="1998.40,310.40 1998.95,305.15 1999.06,304.89"/>
    </edge>
    <edge id=":a5_14" function="internal">
        <lane id=":a5_14_0" index="0" speed="8.67" length="11.29" shape="1999.06,304.89 2000.60,301.40 2003.35,299.15 2007.20,298.40"/>
    </edge>
    <edge id=":a5_3" function="internal">
        <lane id=":a5_3_0" index="0" speed="6.51" length="9.03" shape="2007.20,304.80 2004.75,305.15 2003.00,306.20 2001.95,307.95 2001.60,310.40"/>
    </edge>
    <edge id=":a5_4" function="internal">
        <lane id=":a5_4_0" index="0" speed="13.89" length="14.40" shape="2007.20,304.80 1992.80,304.80"/>
        <lane id=":a5_4_1" index="1" speed="13.89" length="14.40" shape="2007.20,301.60 1992.80,301.60"/>
    </edge>
    <edge id=":a5_6" function="internal">
        <lane id=":a5_6_0" index="0" speed="8.67" length="3.71" shape="2007.20,301.60 2003.56,300.89"/>
    </edge>
    <edge id=":a5_15" function="internal">
        <lane id=":a5_15_0" index="0" speed="8.67" length="13.14" shape="2003.56,300.89 2003.35,300.85 2000.60,298.60 1998.95,294.85 1998.40,289.60"/>
    </edge>
    <edge id=":a5_7" function="internal">
        <lane id=":a5_7_0" index="0" speed="6.51" length="9.03" shape="2001.60,289.60 2001.95,292.05 2003.00,293.80 2004.75,294.85 2007.20,295.20"/>
    </edge>
    <edge id=":a5_8" function="internal">
        <lane id=":a5_8_0" index="0" speed="11.11" length="20.80" shape="2001.60,289.60 2001.60,310.40"/>
    </edge>
    <edge id=":a5_9" function="internal">
        <lane id=":a5_9_0" index="0" speed="8.67" length="5.56" shape="2001.60,289.60 2001.05,294.85 2000.94,295.11"/>
    </edge>
    <edge id=":a5_16" function="internal">
        <lane id=":a5_16_0" index="0" speed="8.67" length="11.29" shape="2000.94,295.11 1999.40,298.60 1996.65,300.85 1992.80,301.60"/>
    </edge>
    <edge id=":a5_10" function="internal">
        <lane id=":a5_10_0" index="0" speed="6.51" length="9.03" shape="1992.80,295.20 1995.25,294.85 1997.00,293.80 1998.05,292.05 1998.40,289.60"/>
    </edge>
    <edge id=":a5_11" function="internal">
        <lane id=":a5_11_0" index="0" speed="13.89" length="14.40" shape="1992.80,295.20 2007.20,295.20"/>
        <lane id=":a5_11_1" index="1" speed="13.89" length="14.40" shape="1992.80,298.40 2007.20,298.40"/>
    </edge>
    <edge id=":a5_13" function="internal">
        <lane id=":a5_13_0" index="0" speed="8.67" length="3.71" shape="1992.80,298.40 1996.44,299.11"/>
    </edge>
    <edge id=":a5_17" function="internal">
        <lane id=":a5_17_0" index="0" speed="8.67" length="13.14" shape="1996.44,299.11 1996.65,299.15 1999.40,301.40 2001.05,305.15 2001.60,310.40"/>
    </edge>

    <edge id="E0" from="a0" to="a1" name="Main Street" priority="-1">
        <lane id="E0_0" index="0" speed="13.89" length="392.80" shape="0.00,295.20 392.80,295.20"/>
        <lane id="E0_1" index="1" speed="13.89" length="392.80" shape="0.00,298.40 392.80,298.40"/>
        <param key="iri" value="1.6"/>
    </edge>
    <edge id="E1" from="a1" to="a2" name="Main Street" priority="-1">
        <lane id="E1_0" index="0" speed="13.89" length="385.60" shape="407.20,295.20 792.80,295.20"/>
        <lane id="E1_1" index="1" speed="13.89" length="385.60" shape="407.20,298.40 792.80,298.40"/>
        <param key="iri" value="2.4"/>
    </edge>
    <edge id="E2" from="a2" to="a3" name="Main Street" priority="-1">
        <lane id="E2_0" index="0" speed="13.89" length="385.60" shape="807.20,295.20 1192.80,295.20"/>
        <lane id="E2_1" index="1" speed="13.89" length="385.60" shape="807.20,298.40 1192.80,298.40"/>
        <param key="iri" value="4.8"/>
    </edge>
    <edge id="E3" from="a3" to="a4" name="Main Street" priority="-1">
        <lane id="E3_0" index="0" speed="13.89" length="385.60" shape="1207.20,295.20 1592.80,295.20"/>
        <lane id="E3_1" index="1" speed="13.89" length="385.60" shape="1207.20,298.40 1592.80,298.40"/>
        <param key="iri" value="3.1"/>
    </edge>
    <edge id="E4" from="a4" to="a5" name="Main Street" priority="-1">
        <lane id="E4_0" index="0" speed="13.89" length="385.60" shape="1607.20,295.20 1992.80,295.20"/>
        <lane id="E4_1" index="1" speed="13.89" length="385.60" shape="1607.20,298.40 1992.80,298.40"/>
        <param key="iri" value="5.9"/>
    </edge>
    <edge id="E5" from="a5" to="a6" name="Main Street" priority="-1">
        <lane id="E5_0" index="0" speed="13.89" length="392.80" shape="2007.20,295.20 2400.00,295.20"/>
        <lane id="E5_1" index="1" speed="13.89" length="392.80" shape="2007.20,298.40 2400.00,298.40"/>
        <param key="iri" value="2.0"/>
    </edge>
    <edge id="N1in" from="n1" to="a1" name="Cross Street 1" priority="-1">
        <lane id="N1in_0" index="0" speed="11.11" length="289.60" shape="398.40,600.00 398.40,310.40"/>
        <param key="iri" value="2.8"/>
    </edge>
    <edge id="N1out" from="a1" to="n1" name="Cross Street 1" priority="-1">
        <lane id="N1out_0" index="0" speed="11.11" length="289.60" shape="401.60,310.40 401.60,600.00"/>
        <param key="iri" value="2.8"/>
    </edge>
    <edge id="N2in" from="n2" to="a2" name="Cross Street 2" priority="-1">
        <lane id="N2in_0" index="0" speed="11.11" length="289.60" shape="798.40,600.00 798.40,310.40"/>
        <param key="iri" value="3.6"/>
    </edge>
    <edge id="N2out" from="a2" to="n2" name="Cross Street 2" priority="-1">
        <lane id="N2out_0" index="0" speed="11.11" length="289.60" shape="801.60,310.40 801.60,600.00"/>
        <param key="iri" value="3.6"/>
    </edge>
    <edge id="N3in" from="n3" to="a3" name="Cross Street 3" priority="-1">
        <lane id="N3in_0" index="0" speed="11.11" length="289.60" shape="1198.40,600.00 1198.40,310.40"/>
        <param key="iri" value="4.2"/>
    </edge>
    <edge id="N3out" from="a3" to="n3" name="Cross Street 3" priority="-1">
        <lane id="N3out_0" index="0" speed="11.11" length="289.60" shape="1201.60,310.40 1201.60,600.00"/>
        <param key="iri" value="4.2"/>
    </edge>
    <edge id="N4in" from="n4" to="a4" name="Cross Street 4" priority="-1">
        <lane id="N4in_0" index="0" speed="11.11" length="289.60" shape="1598.40,600.00 1598.40,310.40"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="N4out" from="a4" to="n4" name="Cross Street 4" priority="-1">
        <lane id="N4out_0" index="0" speed="11.11" length="289.60" shape="1601.60,310.40 1601.60,600.00"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="N5in" from="n5" to="a5" name="Cross Street 5" priority="-1">
        <lane id="N5in_0" index="0" speed="11.11" length="289.60" shape="1998.40,600.00 1998.40,310.40"/>
        <param key="iri" value="3.9"/>
    </edge>
    <edge id="N5out" from="a5" to="n5" name="Cross Street 5" priority="-1">
        <lane id="N5out_0" index="0" speed="11.11" length="289.60" shape="2001.60,310.40 2001.60,600.00"/>
        <param key="iri" value="3.9"/>
    </edge>
    <edge id="S1in" from="s1" to="a1" name="Cross Street 1" priority="-1">
        <lane id="S1in_0" index="0" speed="11.11" length="289.60" shape="401.60,0.00 401.60,289.60"/>
        <param key="iri" value="2.8"/>
    </edge>
    <edge id="S1out" from="a1" to="s1" name="Cross Street 1" priority="-1">
        <lane id="S1out_0" index="0" speed="11.11" length="289.60" shape="398.40,289.60 398.40,0.00"/>
        <param key="iri" value="2.8"/>
    </edge>
    <edge id="S2in" from="s2" to="a2" name="Cross Street 2" priority="-1">
        <lane id="S2in_0" index="0" speed="11.11" length="289.60" shape="801.60,0.00 801.60,289.60"/>
        <param key="iri" value="3.6"/>
    </edge>
    <edge id="S2out" from="a2" to="s2" name="Cross Street 2" priority="-1">
        <lane id="S2out_0" index="0" speed="11.11" length="289.60" shape="798.40,289.60 798.40,0.00"/>
        <param key="iri" value="3.6"/>
    </edge>
    <edge id="S3in" from="s3" to="a3" name="Cross Street 3" priority="-1">
        <lane id="S3in_0" index="0" speed="11.11" length="289.60" shape="1201.60,0.00 1201.60,289.60"/>
        <param key="iri" value="4.2"/>
    </edge>
    <edge id="S3out" from="a3" to="s3" name="Cross Street 3" priority="-1">
        <lane id="S3out_0" index="0" speed="11.11" length="289.60" shape="1198.40,289.60 1198.40,0.00"/>
        <param key="iri" value="4.2"/>
    </edge>
    <edge id="S4in" from="s4" to="a4" name="Cross Street 4" priority="-1">
        <lane id="S4in_0" index="0" speed="11.11" length="289.60" shape="1601.60,0.00 1601.60,289.60"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="S4out" from="a4" to="s4" name="Cross Street 4" priority="-1">
        <lane id="S4out_0" index="0" speed="11.11" length="289.60" shape="1598.40,289.60 1598.40,0.00"/>
        <param key="iri" value="2.5"/>
    </edge>
    <edge id="S5in" from="s5" to="a5" name="Cross Street 5" priority="-1">
        <lane id="S5in_0" index="0" speed="11.11" length="289.60" shape="2001.60,0.00 2001.60,289.60"/>
        <param key="iri" value="3.9"/>
    </edge>
    <edge id="S5out" from="a5" to="s5" name="Cross Street 5" priority="-1">
        <lane id="S5out_0" index="0" speed="11.11" length="289.60" shape="1998.40,289.60 1998.40,0.00"/>
        <param key="iri" value="3.9"/>
    </edge>
    <edge id="W0" from="a1" to="a0" name="Main Street" priority="-1">
        <lane id="W0_0" index="0" speed="13.89" length="392.80" shape="392.80,304.80 0.00,304.80"/>
        <lane id="W0_1" index="1" speed="13.89" length="392.80" shape="392.80,301.60 0.00,301.60"/>
        <param key="iri" value="1.5"/>
    </edge>
    <edge id="W1" from="a2" to="a1" name="Main Street" priority="-1">
        <lane id="W1_0" index="0" speed="13.89" length="385.60" shape="792.80,304.80 407.20,304.80"/>
        <lane id="W1_1" index="1" speed="13.89" length="385.60" shape="792.80,301.60 407.20,301.60"/>
        <param key="iri" value="2.6"/>
    </edge>
    <edge id="W2" from="a3" to="a2" name="Main Street" priority="-1">
        <lane id="W2_0" index="0" speed="13.89" length="385.60" shape="1192.80,304.80 807.20,304.80"/>
        <lane id="W2_1" index="1" speed="13.89" length="385.60" shape="1192.80,301.60 807.20,301.60"/>
        <param key="iri" value="5.2"/>
    </edge>
    <edge id="W3" from="a4" to="a3" name="Main Street" priority="-1">
        <lane id="W3_0" index="0" speed="13.89" length="385.60" shape="1592.80,304.80 1207.20,304.80"/>
        <lane id="W3_1" index="1" speed="13.89" length="385.60" shape="1592.80,301.60 1207.20,301.60"/>
        <param key="iri" value="3.4"/>
    </edge>
    <edge id="W4" from="a5" to="a4" name="Main Street" priority="-1">
        <lane id="W4_0" index="0" speed="13.89" length="385.60" shape="1992.80,304.80 1607.20,304.80"/>
        <lane id="W4_1" index="1" speed="13.89" length="385.60" shape="1992.80,301.60 1607.20,301.60"/>
        <param key="iri" value="5.6"/>
    </edge>
    <edge id="W5" from="a6" to="a5" name="Main Street" priority="-1">
        <lane id="W5_0" index="0" speed="13.89" length="392.80" shape="2400.00,304.80 2007.20,304.80"/>
        <lane id="W5_1" index="1" speed="13.89" length="392.80" shape="2400.00,301.60 2007.20,301.60"/>
        <param key="iri" value="2.2"/>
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

    <junction id="a0" type="dead_end" x="0.00" y="300.00" incLanes="W0_0 W0_1" intLanes="" shape="0.00,300.00 0.00,306.40 0.00,300.00"/>
    <junction id="a1" type="traffic_light" x="400.00" y="300.00" incLanes="N1in_0 W1_0 W1_1 S1in_0 E0_0 E0_1" intLanes=":a1_0_0 :a1_1_0 :a1_14_0 :a1_3_0 :a1_4_0 :a1_4_1 :a1_15_0 :a1_7_0 :a1_8_0 :a1_16_0 :a1_10_0 :a1_11_0 :a1_11_1 :a1_17_0" shape="396.80,310.40 403.20,310.40 403.64,308.18 404.20,307.40 404.98,306.84 405.98,306.51 407.20,306.40 407.20,293.60 404.98,293.16 404.20,292.60 403.64,291.82 403.31,290.82 403.20,289.60 396.80,289.60 396.36,291.82 395.80,292.60 395.02,293.16 394.02,293.49 392.80,293.60 392.80,306.40 395.02,306.84 395.80,307.40 396.36,308.18 396.69,309.18">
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
    <junction id="a2" type="traffic_light" x="800.00" y="300.00" incLanes="N2in_0 W2_0 W2_1 S2in_0 E1_0 E1_1" intLanes=":a2_0_0 :a2_1_0 :a2_14_0 :a2_3_0 :a2_4_0 :a2_4_1 :a2_15_0 :a2_7_0 :a2_8_0 :a2_16_0 :a2_10_0 :a2_11_0 :a2_11_1 :a2_17_0" shape="796.80,310.40 803.20,310.40 803.64,308.18 804.20,307.40 804.98,306.84 805.98,306.51 807.20,306.40 807.20,293.60 804.98,293.16 804.20,292.60 803.64,291.82 803.31,290.82 803.20,289.60 796.80,289.60 796.36,291.82 795.80,292.60 795.02,293.16 794.02,293.49 792.80,293.60 792.80,306.40 795.02,306.84 795.80,307.40 796.36,308.18 796.69,309.18">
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
    <junction id="a3" type="traffic_light" x="1200.00" y="300.00" incLanes="N3in_0 W3_0 W3_1 S3in_0 E2_0 E2_1" intLanes=":a3_0_0 :a3_1_0 :a3_14_0 :a3_3_0 :a3_4_0 :a3_4_1 :a3_15_0 :a3_7_0 :a3_8_0 :a3_16_0 :a3_10_0 :a3_11_0 :a3_11_1 :a3_17_0" shape="1196.80,310.40 1203.20,310.40 1203.64,308.18 1204.20,307.40 1204.98,306.84 1205.98,306.51 1207.20,306.40 1207.20,293.60 1204.98,293.16 1204.20,292.60 1203.64,291.82 1203.31,290.82 1203.20,289.60 1196.80,289.60 1196.36,291.82 1195.80,292.60 1195.02,293.16 1194.02,293.49 1192.80,293.60 1192.80,306.40 1195.02,306.84 1195.80,307.40 1196.36,308.18 1196.69,309.18">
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
    <junction id="a4" type="traffic_light" x="1600.00" y="300.00" incLanes="N4in_0 W4_0 W4_1 S4in_0 E3_0 E3_1" intLanes=":a4_0_0 :a4_1_0 :a4_14_0 :a4_3_0 :a4_4_0 :a4_4_1 :a4_15_0 :a4_7_0 :a4_8_0 :a4_16_0 :a4_10_0 :a4_11_0 :a4_11_1 :a4_17_0" shape="1596.80,310.40 1603.20,310.40 1603.64,308.18 1604.20,307.40 1604.98,306.84 1605.98,306.51 1607.20,306.40 1607.20,293.60 1604.98,293.16 1604.20,292.60 1603.64,291.82 1603.31,290.82 1603.20,289.60 1596.80,289.60 1596.36,291.82 1595.80,292.60 1595.02,293.16 1594.02,293.49 1592.80,293.60 1592.80,306.40 1595.02,306.84 1595.80,307.40 1596.36,308.18 1596.69,309.18">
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
    <junction id="a5" type="traffic_light" x="2000.00" y="300.00" incLanes="N5in_0 W5_0 W5_1 S5in_0 E4_0 E4_1" intLanes=":a5_0_0 :a5_1_0 :a5_14_0 :a5_3_0 :a5_4_0 :a5_4_1 :a5_15_0 :a5_7_0 :a5_8_0 :a5_16_0 :a5_10_0 :a5_11_0 :a5_11_1 :a5_17_0" shape="1996.80,310.40 2003.20,310.40 2003.64,308.18 2004.20,307.40 2004.98,306.84 2005.98,306.51 2007.20,306.40 2007.20,293.60 2004.98,293.16 2004.20,292.60 2003.64,291.82 2003.31,290.82 2003.20,289.60 1996.80,289.60 1996.36,291.82 1995.80,292.60 1995.02,293.16 1994.02,293.49 1992.80,293.60 1992.80,306.40 1995.02,306.84 1995.80,307.40 1996.36,308.18 1996.69,309.18">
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
    <junction id="a6" type="dead_end" x="2400.00" y="300.00" incLanes="E5_0 E5_1" intLanes="" shape="2400.00,300.00 2400.00,293.60 2400.00,300.00"/>
    <junction id="n1" type="dead_end" x="400.00" y="600.00" incLanes="N1out_0" intLanes="" shape="400.00,600.00 403.20,600.00 400.00,600.00"/>
    <junction id="n2" type="dead_end" x="800.00" y="600.00" incLanes="N2out_0" intLanes="" shape="800.00,600.00 803.20,600.00 800.00,600.00"/>
    <junction id="n3" type="dead_end" x="1200.00" y="600.00" incLanes="N3out_0" intLanes="" shape="1200.00,600.00 1203.20,600.00 1200.00,600.00"/>
    <junction id="n4" type="dead_end" x="1600.00" y="600.00" incLanes="N4out_0" intLanes="" shape="1600.00,600.00 1603.20,600.00 1600.00,600.00"/>
    <junction id="n5" type="dead_end" x="2000.00" y="600.00" incLanes="N5out_0" intLanes="" shape="2000.00,600.00 2003.20,600.00 2000.00,600.00"/>
    <junction id="s1" type="dead_end" x="400.00" y="0.00" incLanes="S1out_0" intLanes="" shape="400.00,0.00 396.80,0.00 400.00,0.00"/>
    <junction id="s2" type="dead_end" x="800.00" y="0.00" incLanes="S2out_0" intLanes="" shape="800.00,0.00 796.80,0.00 800.00,0.00"/>
    <junction id="s3" type="dead_end" x="1200.00" y="0.00" incLanes="S3out_0" intLanes="" shape="1200.00,0.00 1196.80,0.00 1200.00,0.00"/>
    <junction id="s4" type="dead_end" x="1600.00" y="0.00" incLanes="S4out_0" intLanes="" shape="1600.00,0.00 1596.80,0.00 1600.00,0.00"/>
    <junction id="s5" type="dead_end" x="2000.00" y="0.00" incLanes="S5out_0" intLanes="" shape="2000.00,0.00 1996.80,0.00 2000.00,0.00"/>

    <junction id=":a1_14_0" type="internal" x="399.06" y="304.89" incLanes=":a1_2_0 S1in_0" intLanes=":a1_4_0 :a1_4_1 :a1_6_0 :a1_7_0 :a1_8_0 :a1_11_0 :a1_11_1 :a1_13_0"/>
    <junction id=":a1_15_0" type="internal" x="403.56" y="300.89" incLanes=":a1_6_0 E0_0 E0_1" intLanes=":a1_1_0 :a1_2_0 :a1_8_0 :a1_9_0 :a1_10_0 :a1_11_0 :a1_11_1"/>
    <junction id=":a1_16_0" type="internal" x="400.94" y="295.11" incLanes=":a1_9_0 N1in_0" intLanes=":a1_0_0 :a1_1_0 :a1_4_0 :a1_4_1 :a1_6_0 :a1_11_0 :a1_11_1 :a1_13_0"/>
    <junction id=":a1_17_0" type="internal" x="396.44" y="299.11" incLanes=":a1_13_0 W1_0 W1_1" intLanes=":a1_1_0 :a1_2_0 :a1_3_0 :a1_4_0 :a1_4_1 :a1_8_0 :a1_9_0"/>
    <junction id=":a2_14_0" type="internal" x="799.06" y="304.89" incLanes=":a2_2_0 S2in_0" intLanes=":a2_4_0 :a2_4_1 :a2_6_0 :a2_7_0 :a2_8_0 :a2_11_0 :a2_11_1 :a2_13_0"/>
    <junction id=":a2_15_0" type="internal" x="803.56" y="300.89" incLanes=":a2_6_0 E1_0 E1_1" intLanes=":a2_1_0 :a2_2_0 :a2_8_0 :a2_9_0 :a2_10_0 :a2_11_0 :a2_11_1"/>
    <junction id=":a2_16_0" type="internal" x="800.94" y="295.11" incLanes=":a2_9_0 N2in_0" intLanes=":a2_0_0 :a2_1_0 :a2_4_0 :a2_4_1 :a2_6_0 :a2_11_0 :a2_11_1 :a2_13_0"/>
    <junction id=":a2_17_0" type="internal" x="796.44" y="299.11" incLanes=":a2_13_0 W2_0 W2_1" intLanes=":a2_1_0 :a2_2_0 :a2_3_0 :a2_4_0 :a2_4_1 :a2_8_0 :a2_9_0"/>
    <junction id=":a3_14_0" type="internal" x="1199.06" y="304.89" incLanes=":a3_2_0 S3in_0" intLanes=":a3_4_0 :a3_4_1 :a3_6_0 :a3_7_0 :a3_8_0 :a3_11_0 :a3_11_1 :a3_13_0"/>
    <junction id=":a3_15_0" type="internal" x="1203.56" y="300.89" incLanes=":a3_6_0 E2_0 E2_1" intLanes=":a3_1_0 :a3_2_0 :a3_8_0 :a3_9_0 :a3_10_0 :a3_11_0 :a3_11_1"/>
    <junction id=":a3_16_0" type="internal" x="1200.94" y="295.11" incLanes=":a3_9_0 N3in_0" intLanes=":a3_0_0 :a3_1_0 :a3_4_0 :a3_4_1 :a3_6_0 :a3_11_0 :a3_11_1 :a3_13_0"/>
    <junction id=":a3_17_0" type="internal" x="1196.44" y="299.11" incLanes=":a3_13_0 W3_0 W3_1" intLanes=":a3_1_0 :a3_2_0 :a3_3_0 :a3_4_0 :a3_4_1 :a3_8_0 :a3_9_0"/>
    <junction id=":a4_14_0" type="internal" x="1599.06" y="304.89" incLanes=":a4_2_0 S4in_0" intLanes=":a4_4_0 :a4_4_1 :a4_6_0 :a4_7_0 :a4_8_0 :a4_11_0 :a4_11_1 :a4_13_0"/>
    <junction id=":a4_15_0" type="internal" x="1603.56" y="300.89" incLanes=":a4_6_0 E3_0 E3_1" intLanes=":a4_1_0 :a4_2_0 :a4_8_0 :a4_9_0 :a4_10_0 :a4_11_0 :a4_11_1"/>
    <junction id=":a4_16_0" type="internal" x="1600.94" y="295.11" incLanes=":a4_9_0 N4in_0" intLanes=":a4_0_0 :a4_1_0 :a4_4_0 :a4_4_1 :a4_6_0 :a4_11_0 :a4_11_1 :a4_13_0"/>
    <junction id=":a4_17_0" type="internal" x="1596.44" y="299.11" incLanes=":a4_13_0 W4_0 W4_1" intLanes=":a4_1_0 :a4_2_0 :a4_3_0 :a4_4_0 :a4_4_1 :a4_8_0 :a4_9_0"/>
    <junction id=":a5_14_0" type="internal" x="1999.06" y="304.89" incLanes=":a5_2_0 S5in_0" intLanes=":a5_4_0 :a5_4_1 :a5_6_0 :a5_7_0 :a5_8_0 :a5_11_0 :a5_11_1 :a5_13_0"/>
    <junction id=":a5_15_0" type="internal" x="2003.56" y="300.89" incLanes=":a5_6_0 E4_0 E4_1" intLanes=":a5_1_0 :a5_2_0 :a5_8_0 :a5_9_0 :a5_10_0 :a5_11_0 :a5_11_1"/>
    <junction id=":a5_16_0" type="internal" x="2000.94" y="295.11" incLanes=":a5_9_0 N5in_0" intLanes=":a5_0_0 :a5_1_0 :a5_4_0 :a5_4_1 :a5_6_0 :a5_11_0 :a5_11_1 :a5_13_0"/>
    <junction id=":a5_17_0" type="internal" x="1996.44" y="299.11" incLanes=":a5_13_0 W5_0 W5_1" intLanes=":a5_1_0 :a5_2_0 :a5_3_0 :a5_4_0 :a5_4_1 :a5_8_0 :a5_9_0"/>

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

</net>
