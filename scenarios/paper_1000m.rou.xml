<routes>
    <!-- The paper's experiment: one vehicle per (IRI, pedal force), each alone on its own
         track of networks/straight_1000m, from rest at the start line. SUMO keeps every
         controlled vehicle within its vType's accel and decel: a test track's vehicles
         get bounds that the model never reaches, so the model alone sets the motion. -->
    <vType id="fy50" maxSpeed="100" accel="100" decel="100" sigma="0" length="5" minGap="2.5" color="0,0.6,1"><param key="pedal_force_N" value="50"/></vType>
    <vType id="fy100" maxSpeed="100" accel="100" decel="100" sigma="0" length="5" minGap="2.5" color="0,0.6,1"><param key="pedal_force_N" value="100"/></vType>
    <vType id="fy150" maxSpeed="100" accel="100" decel="100" sigma="0" length="5" minGap="2.5" color="0,0.6,1"><param key="pedal_force_N" value="150"/></vType>
    <vType id="fy200" maxSpeed="100" accel="100" decel="100" sigma="0" length="5" minGap="2.5" color="0,0.6,1"><param key="pedal_force_N" value="200"/></vType>
    <vehicle id="iri2.0_fy50" type="fy50" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t01_run t01_out"/></vehicle>
    <vehicle id="iri2.0_fy100" type="fy100" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t02_run t02_out"/></vehicle>
    <vehicle id="iri2.0_fy150" type="fy150" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t03_run t03_out"/></vehicle>
    <vehicle id="iri2.0_fy200" type="fy200" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t04_run t04_out"/></vehicle>
    <vehicle id="iri3.0_fy50" type="fy50" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t05_run t05_out"/></vehicle>
    <vehicle id="iri3.0_fy100" type="fy100" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t06_run t06_out"/></vehicle>
    <vehicle id="iri3.0_fy150" type="fy150" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t07_run t07_out"/></vehicle>
    <vehicle id="iri3.0_fy200" type="fy200" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t08_run t08_out"/></vehicle>
    <vehicle id="iri3.5_fy50" type="fy50" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t09_run t09_out"/></vehicle>
    <vehicle id="iri3.5_fy100" type="fy100" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t10_run t10_out"/></vehicle>
    <vehicle id="iri3.5_fy150" type="fy150" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t11_run t11_out"/></vehicle>
    <vehicle id="iri3.5_fy200" type="fy200" depart="0" departPos="0" departSpeed="0" departLane="0"><route edges="t12_run t12_out"/></vehicle>
</routes>
