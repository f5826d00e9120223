<routes>
    <!-- Demand on the urban corridor for one hour: through traffic both ways on Main Street,
         crossing traffic at each of the five signals, and turns onto and off the arterial. -->
    <vType id="car" vClass="passenger" length="4.8" minGap="2.5" maxSpeed="50" sigma="0.5"/>
    <vType id="truck" vClass="truck" length="12" minGap="3" maxSpeed="25" sigma="0.5">
        <param key="pedal_force_N" value="150"/></vType>
    <flow id="east_through" type="car" begin="0" end="3600" from="Ein" to="Eout" vehsPerHour="520" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="west_through" type="car" begin="0" end="3600" from="Win" to="Wout" vehsPerHour="480" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="east_truck" type="truck" begin="0" end="3600" from="Ein" to="Eout" vehsPerHour="30" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="west_truck" type="truck" begin="0" end="3600" from="Win" to="Wout" vehsPerHour="30" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x1_ns" type="car" begin="0" end="3600" from="N1in" to="S1out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x1_sn" type="car" begin="0" end="3600" from="S1in" to="N1out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x1_n_east" type="car" begin="0" end="3600" from="N1in" to="Eout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x1_s_west" type="car" begin="0" end="3600" from="S1in" to="Wout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x1_east_s" type="car" begin="0" end="3600" from="Ein" to="S1out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x1_west_n" type="car" begin="0" end="3600" from="Win" to="N1out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x2_ns" type="car" begin="0" end="3600" from="N2in" to="S2out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x2_sn" type="car" begin="0" end="3600" from="S2in" to="N2out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x2_n_east" type="car" begin="0" end="3600" from="N2in" to="Eout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x2_s_west" type="car" begin="0" end="3600" from="S2in" to="Wout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x2_east_s" type="car" begin="0" end="3600" from="Ein" to="S2out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x2_west_n" type="car" begin="0" end="3600" from="Win" to="N2out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x3_ns" type="car" begin="0" end="3600" from="N3in" to="S3out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x3_sn" type="car" begin="0" end="3600" from="S3in" to="N3out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x3_n_east" type="car" begin="0" end="3600" from="N3in" to="Eout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x3_s_west" type="car" begin="0" end="3600" from="S3in" to="Wout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x3_east_s" type="car" begin="0" end="3600" from="Ein" to="S3out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x3_west_n" type="car" begin="0" end="3600" from="Win" to="N3out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x4_ns" type="car" begin="0" end="3600" from="N4in" to="S4out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x4_sn" type="car" begin="0" end="3600" from="S4in" to="N4out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x4_n_east" type="car" begin="0" end="3600" from="N4in" to="Eout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x4_s_west" type="car" begin="0" end="3600" from="S4in" to="Wout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x4_east_s" type="car" begin="0" end="3600" from="Ein" to="S4out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x4_west_n" type="car" begin="0" end="3600" from="Win" to="N4out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x5_ns" type="car" begin="0" end="3600" from="N5in" to="S5out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x5_sn" type="car" begin="0" end="3600" from="S5in" to="N5out" vehsPerHour="90" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x5_n_east" type="car" begin="0" end="3600" from="N5in" to="Eout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x5_s_west" type="car" begin="0" end="3600" from="S5in" to="Wout" vehsPerHour="35" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x5_east_s" type="car" begin="0" end="3600" from="Ein" to="S5out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="x5_west_n" type="car" begin="0" end="3600" from="Win" to="N5out" vehsPerHour="25" departLane="best" departSpeed="max" departPos="base"/>
</routes>
