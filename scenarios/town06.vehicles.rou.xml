<routes>
    <vTypeDistribution id="traffic">
        <vType id="car_compact" vClass="passenger" guiShape="passenger/hatchback" length="3.9" width="1.7" height="1.5" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="45.0" minGap="2.5" probability="0.30"/>
        <vType id="car_sedan" vClass="passenger" guiShape="passenger/sedan" length="4.7" width="1.85" height="1.45" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="50.0" minGap="2.5" probability="0.28"/>
        <vType id="car_suv" vClass="passenger" guiShape="passenger/van" length="5.0" width="2.0" height="1.8" accel="2.4" decel="4.5" sigma="0.5" maxSpeed="45.0" minGap="2.5" probability="0.15"/>
        <vType id="van" vClass="delivery" guiShape="delivery" length="5.6" width="2.1" height="2.4" accel="2.0" decel="4.5" sigma="0.5" maxSpeed="36.0" minGap="2.5" probability="0.08"/>
        <vType id="truck" vClass="truck" guiShape="truck" length="9.0" width="2.5" height="3.4" accel="1.3" decel="4.0" sigma="0.5" maxSpeed="25.0" minGap="3.0" probability="0.05"/>
        <vType id="bus" vClass="bus" guiShape="bus" length="12.0" width="2.55" height="3.2" accel="1.2" decel="4.0" sigma="0.5" maxSpeed="22.0" minGap="3.0" probability="0.04"/>
        <vType id="motorcycle" vClass="motorcycle" guiShape="motorcycle" length="2.2" width="0.9" height="1.5" accel="3.5" decel="6.0" sigma="0.5" maxSpeed="40.0" minGap="2.0" probability="0.10"/>
    </vTypeDistribution>
    <vType id="bike" vClass="bicycle" guiShape="bicycle" length="1.7" width="0.65" height="1.7" accel="1.2" decel="3.0" sigma="0.5" maxSpeed="5.5" minGap="1.0"/>
    <vehicle id="init_0" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="init_1" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="init_10" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="init_100" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="init_101" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="init_102" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="init_103" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="init_104" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="init_105" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="init_106" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="init_107" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="init_108" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_109" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="init_11" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="init_12" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="init_13" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="init_14" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="init_15" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="init_16" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="init_17" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="init_18" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="init_19" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="init_2" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="init_20" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="init_21" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="init_22" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="init_23" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="init_24" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="init_25" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="init_26" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="init_27" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="init_28" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="init_29" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_3" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="init_30" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="init_31" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="init_32" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="init_33" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="init_34" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="init_35" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="init_36" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="init_37" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="init_38" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="init_39" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="init_4" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="init_40" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="init_41" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_42" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="init_43" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="init_44" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="init_45" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="init_46" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="init_47" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="init_48" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="init_49" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="init_5" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="init_50" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="init_51" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="init_52" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="init_53" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="init_54" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="init_55" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="init_56" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_57" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="init_58" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="init_59" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="init_6" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="init_60" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_61" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="init_62" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="init_63" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="init_64" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="init_65" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="init_66" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="init_67" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="init_68" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="init_69" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="init_7" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="init_70" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="init_71" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="init_72" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="init_73" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="init_74" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="init_75" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_76" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="init_77" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="init_78" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="init_79" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="init_8" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="init_80" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="init_81" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="init_82" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="init_83" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="init_84" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="init_85" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="init_86" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="init_87" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="init_88" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="init_89" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="init_9" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="init_90" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="init_91" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="init_92" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="init_93" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="init_94" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_95" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="init_96" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="init_97" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="init_98" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="init_99" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="initbike_0" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="initbike_1" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="initbike_2" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="initbike_3" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="initbike_4" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="bike_0" type="bike" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_0" type="bus" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1" type="car_suv" depart="4.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_2" type="car_compact" depart="7.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_3" type="car_sedan" depart="10.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_4" type="car_suv" depart="13.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_5" type="car_compact" depart="16.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_6" type="van" depart="19.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_7" type="car_compact" depart="22.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_8" type="car_sedan" depart="25.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_9" type="van" depart="28.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_10" type="car_compact" depart="31.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_11" type="car_suv" depart="34.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_12" type="car_sedan" depart="37.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_13" type="car_sedan" depart="40.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="bike_1" type="bike" depart="41.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_14" type="car_sedan" depart="43.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_15" type="car_compact" depart="46.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_16" type="car_compact" depart="49.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_17" type="bus" depart="52.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_18" type="car_sedan" depart="55.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_19" type="car_suv" depart="58.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_20" type="car_compact" depart="61.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_21" type="car_sedan" depart="64.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_22" type="car_sedan" depart="67.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_23" type="car_suv" depart="70.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_24" type="motorcycle" depart="73.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_25" type="truck" depart="76.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_26" type="bus" depart="79.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="bike_2" type="bike" depart="81.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_27" type="car_sedan" depart="82.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_28" type="car_sedan" depart="85.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_29" type="car_compact" depart="88.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_30" type="car_compact" depart="91.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_31" type="car_sedan" depart="94.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_32" type="van" depart="97.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_33" type="car_compact" depart="100.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_34" type="motorcycle" depart="103.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_35" type="car_compact" depart="106.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_36" type="car_suv" depart="109.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_37" type="car_sedan" depart="112.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_38" type="car_compact" depart="115.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_39" type="car_compact" depart="118.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="bike_3" type="bike" depart="121.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_40" type="car_sedan" depart="121.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_41" type="motorcycle" depart="124.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_42" type="car_compact" depart="127.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_43" type="car_compact" depart="130.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_44" type="car_compact" depart="133.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_45" type="car_sedan" depart="136.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_46" type="car_compact" depart="139.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_47" type="truck" depart="142.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_48" type="car_compact" depart="145.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_49" type="car_suv" depart="148.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_50" type="car_suv" depart="151.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_51" type="car_suv" depart="154.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_52" type="car_suv" depart="157.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_53" type="motorcycle" depart="160.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_4" type="bike" depart="161.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_54" type="motorcycle" depart="163.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_55" type="car_sedan" depart="166.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_56" type="car_sedan" depart="169.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_57" type="car_suv" depart="172.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_58" type="car_compact" depart="175.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_59" type="motorcycle" depart="178.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_60" type="car_compact" depart="181.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_61" type="car_suv" depart="184.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_62" type="car_compact" depart="187.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_63" type="car_compact" depart="190.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_64" type="car_compact" depart="193.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_65" type="car_sedan" depart="196.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_66" type="motorcycle" depart="199.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="bike_5" type="bike" depart="201.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_67" type="car_compact" depart="202.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_68" type="car_compact" depart="205.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_69" type="motorcycle" depart="208.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_70" type="car_sedan" depart="211.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_71" type="car_sedan" depart="214.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_72" type="car_compact" depart="217.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_73" type="car_sedan" depart="220.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_74" type="car_compact" depart="223.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_75" type="car_compact" depart="226.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_76" type="car_compact" depart="229.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_77" type="car_compact" depart="232.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_78" type="car_suv" depart="235.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_79" type="car_sedan" depart="238.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="bike_6" type="bike" depart="241.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_80" type="car_compact" depart="241.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_81" type="car_compact" depart="244.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_82" type="car_suv" depart="247.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_83" type="car_sedan" depart="250.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_84" type="car_suv" depart="253.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_85" type="car_sedan" depart="256.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_86" type="car_sedan" depart="259.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_87" type="truck" depart="262.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_88" type="car_suv" depart="265.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_89" type="car_sedan" depart="268.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_90" type="car_sedan" depart="271.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_91" type="motorcycle" depart="274.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_92" type="car_compact" depart="277.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_93" type="car_sedan" depart="280.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="bike_7" type="bike" depart="281.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_94" type="car_compact" depart="283.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_95" type="bus" depart="286.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_96" type="car_suv" depart="289.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_97" type="motorcycle" depart="292.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_98" type="car_sedan" depart="295.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_99" type="car_sedan" depart="298.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_100" type="car_suv" depart="301.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_101" type="car_sedan" depart="304.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_102" type="bus" depart="307.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_103" type="car_sedan" depart="310.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_104" type="motorcycle" depart="313.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_105" type="car_compact" depart="316.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_106" type="car_sedan" depart="319.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="bike_8" type="bike" depart="321.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_107" type="car_sedan" depart="322.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_108" type="car_suv" depart="325.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_109" type="car_compact" depart="328.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_110" type="car_sedan" depart="331.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_111" type="car_suv" depart="334.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_112" type="van" depart="337.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_113" type="car_compact" depart="340.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_114" type="car_suv" depart="343.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_115" type="car_compact" depart="346.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_116" type="car_suv" depart="349.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_117" type="car_compact" depart="352.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_118" type="bus" depart="355.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_119" type="car_sedan" depart="358.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="bike_9" type="bike" depart="361.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_120" type="car_sedan" depart="361.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_121" type="car_compact" depart="364.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_122" type="car_sedan" depart="367.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_123" type="car_suv" depart="370.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_124" type="motorcycle" depart="373.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_125" type="truck" depart="376.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_126" type="car_compact" depart="379.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_127" type="motorcycle" depart="382.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_128" type="car_sedan" depart="385.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_129" type="car_suv" depart="388.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_130" type="car_sedan" depart="391.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_131" type="car_suv" depart="394.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_132" type="car_compact" depart="397.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_133" type="car_sedan" depart="400.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="bike_10" type="bike" depart="401.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_134" type="car_suv" depart="403.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_135" type="car_suv" depart="406.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_136" type="car_sedan" depart="409.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_137" type="car_compact" depart="412.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_138" type="truck" depart="415.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_139" type="car_suv" depart="418.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_140" type="truck" depart="421.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_141" type="motorcycle" depart="424.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_142" type="car_sedan" depart="427.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_143" type="car_compact" depart="430.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_144" type="motorcycle" depart="433.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_145" type="bus" depart="436.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_146" type="car_sedan" depart="439.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_11" type="bike" depart="441.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_147" type="motorcycle" depart="442.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_148" type="car_compact" depart="445.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_149" type="car_sedan" depart="448.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_150" type="van" depart="451.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_151" type="car_sedan" depart="454.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_152" type="car_sedan" depart="457.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_153" type="car_compact" depart="460.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_154" type="car_suv" depart="463.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_155" type="motorcycle" depart="466.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_156" type="car_compact" depart="469.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_157" type="car_sedan" depart="472.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_158" type="motorcycle" depart="475.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_159" type="car_sedan" depart="478.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="bike_12" type="bike" depart="481.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_160" type="car_compact" depart="481.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_161" type="truck" depart="484.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_162" type="truck" depart="487.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_163" type="car_sedan" depart="490.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_164" type="motorcycle" depart="493.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_165" type="car_sedan" depart="496.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_166" type="motorcycle" depart="499.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_167" type="van" depart="502.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_168" type="car_sedan" depart="505.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_169" type="truck" depart="508.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_170" type="car_sedan" depart="511.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_171" type="car_compact" depart="514.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_172" type="car_compact" depart="517.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_173" type="car_sedan" depart="520.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="bike_13" type="bike" depart="521.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_174" type="car_sedan" depart="523.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_175" type="car_suv" depart="526.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_176" type="car_sedan" depart="529.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_177" type="car_sedan" depart="532.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_178" type="van" depart="535.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_179" type="car_compact" depart="538.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_180" type="car_sedan" depart="541.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_181" type="car_compact" depart="544.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_182" type="van" depart="547.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_183" type="car_compact" depart="550.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_184" type="car_compact" depart="553.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_185" type="car_compact" depart="556.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_186" type="car_compact" depart="559.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="bike_14" type="bike" depart="561.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_187" type="car_compact" depart="562.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_188" type="motorcycle" depart="565.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_189" type="car_sedan" depart="568.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_190" type="car_compact" depart="571.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_191" type="truck" depart="574.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_192" type="car_sedan" depart="577.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_193" type="car_compact" depart="580.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_194" type="car_compact" depart="583.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_195" type="motorcycle" depart="586.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_196" type="car_compact" depart="589.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_197" type="motorcycle" depart="592.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_198" type="car_sedan" depart="595.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_199" type="van" depart="598.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="bike_15" type="bike" depart="601.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_200" type="car_sedan" depart="601.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_201" type="car_compact" depart="604.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_202" type="car_sedan" depart="607.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_203" type="car_compact" depart="610.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_204" type="van" depart="613.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_205" type="van" depart="616.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_206" type="car_suv" depart="619.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_207" type="car_compact" depart="622.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_208" type="car_sedan" depart="625.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_209" type="car_compact" depart="628.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_210" type="car_suv" depart="631.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_211" type="car_compact" depart="634.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_212" type="car_sedan" depart="637.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_213" type="van" depart="640.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="bike_16" type="bike" depart="641.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_214" type="van" depart="643.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_215" type="car_suv" depart="646.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_216" type="car_compact" depart="649.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_217" type="motorcycle" depart="652.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_218" type="car_sedan" depart="655.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_219" type="car_compact" depart="658.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_220" type="car_sedan" depart="661.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_221" type="car_compact" depart="664.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_222" type="car_sedan" depart="667.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_223" type="car_compact" depart="670.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_224" type="car_sedan" depart="673.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_225" type="motorcycle" depart="676.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_226" type="motorcycle" depart="679.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="bike_17" type="bike" depart="681.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_227" type="car_compact" depart="682.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_228" type="motorcycle" depart="685.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_229" type="car_compact" depart="688.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_230" type="car_compact" depart="691.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_231" type="car_sedan" depart="694.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_232" type="car_compact" depart="697.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_233" type="car_sedan" depart="700.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_234" type="car_sedan" depart="703.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_235" type="van" depart="706.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_236" type="truck" depart="709.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_237" type="car_sedan" depart="712.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_238" type="motorcycle" depart="715.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_239" type="car_sedan" depart="718.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="bike_18" type="bike" depart="721.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_240" type="car_compact" depart="721.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_241" type="car_compact" depart="724.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_242" type="car_sedan" depart="727.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_243" type="car_compact" depart="730.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_244" type="car_compact" depart="733.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_245" type="car_compact" depart="736.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_246" type="motorcycle" depart="739.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_247" type="car_compact" depart="742.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_248" type="car_sedan" depart="745.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_249" type="car_compact" depart="748.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_250" type="car_compact" depart="751.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_251" type="van" depart="754.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_252" type="car_sedan" depart="757.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_253" type="car_suv" depart="760.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="bike_19" type="bike" depart="761.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_254" type="car_sedan" depart="763.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_255" type="car_sedan" depart="766.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_256" type="car_suv" depart="769.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_257" type="van" depart="772.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_258" type="car_sedan" depart="775.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_259" type="car_sedan" depart="778.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_260" type="car_sedan" depart="781.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_261" type="bus" depart="784.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_262" type="car_compact" depart="787.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_263" type="car_compact" depart="790.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_264" type="car_compact" depart="793.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_265" type="car_sedan" depart="796.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_266" type="car_suv" depart="799.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_20" type="bike" depart="801.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_267" type="car_compact" depart="802.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_268" type="motorcycle" depart="805.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_269" type="bus" depart="808.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_270" type="car_suv" depart="811.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_271" type="car_compact" depart="814.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_272" type="motorcycle" depart="817.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_273" type="van" depart="820.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_274" type="car_compact" depart="823.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_275" type="car_sedan" depart="826.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_276" type="motorcycle" depart="829.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_277" type="van" depart="832.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_278" type="van" depart="835.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_279" type="van" depart="838.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_21" type="bike" depart="841.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_280" type="car_compact" depart="841.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_281" type="car_sedan" depart="844.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_282" type="car_sedan" depart="847.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_283" type="car_sedan" depart="850.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_284" type="car_compact" depart="853.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_285" type="car_sedan" depart="856.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_286" type="truck" depart="859.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_287" type="car_suv" depart="862.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_288" type="motorcycle" depart="865.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_289" type="car_compact" depart="868.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_290" type="bus" depart="871.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_291" type="car_sedan" depart="874.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_292" type="car_sedan" depart="877.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_293" type="car_sedan" depart="880.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="bike_22" type="bike" depart="881.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_294" type="motorcycle" depart="883.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_295" type="motorcycle" depart="886.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_296" type="car_suv" depart="889.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_297" type="car_sedan" depart="892.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_298" type="car_sedan" depart="895.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_299" type="motorcycle" depart="898.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_300" type="motorcycle" depart="901.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_301" type="van" depart="904.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_302" type="car_suv" depart="907.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_303" type="car_compact" depart="910.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_304" type="car_sedan" depart="913.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_305" type="motorcycle" depart="916.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_306" type="bus" depart="919.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="bike_23" type="bike" depart="921.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_307" type="car_sedan" depart="922.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_308" type="car_compact" depart="925.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_309" type="truck" depart="928.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_310" type="car_sedan" depart="931.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_311" type="car_compact" depart="934.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_312" type="motorcycle" depart="937.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_313" type="truck" depart="940.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_314" type="car_compact" depart="943.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_315" type="car_compact" depart="946.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_316" type="car_compact" depart="949.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_317" type="car_compact" depart="952.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_318" type="car_compact" depart="955.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_319" type="car_sedan" depart="958.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="bike_24" type="bike" depart="961.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_320" type="car_suv" depart="961.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_321" type="car_suv" depart="964.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_322" type="bus" depart="967.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_323" type="car_compact" depart="970.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_324" type="van" depart="973.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_325" type="bus" depart="976.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_326" type="car_suv" depart="979.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_327" type="car_compact" depart="982.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_328" type="car_suv" depart="985.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_329" type="car_sedan" depart="988.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_330" type="truck" depart="991.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_331" type="car_compact" depart="994.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_332" type="car_compact" depart="997.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_333" type="car_sedan" depart="1000.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_25" type="bike" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_334" type="car_compact" depart="1003.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_335" type="car_compact" depart="1006.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_336" type="car_compact" depart="1009.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_337" type="car_compact" depart="1012.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_338" type="truck" depart="1015.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_339" type="car_sedan" depart="1018.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_340" type="motorcycle" depart="1021.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_341" type="motorcycle" depart="1024.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_342" type="car_compact" depart="1027.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_343" type="bus" depart="1030.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_344" type="car_sedan" depart="1033.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_345" type="car_compact" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_346" type="car_sedan" depart="1039.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="bike_26" type="bike" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_347" type="car_sedan" depart="1042.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_348" type="truck" depart="1045.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_349" type="car_compact" depart="1048.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_350" type="car_sedan" depart="1051.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_351" type="car_compact" depart="1054.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_352" type="car_compact" depart="1057.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_353" type="motorcycle" depart="1060.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_354" type="motorcycle" depart="1063.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_355" type="car_suv" depart="1066.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_356" type="truck" depart="1069.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_357" type="motorcycle" depart="1072.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_358" type="car_suv" depart="1075.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_359" type="car_sedan" depart="1078.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="bike_27" type="bike" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_360" type="car_suv" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_361" type="car_compact" depart="1084.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_362" type="car_sedan" depart="1087.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_363" type="bus" depart="1090.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_364" type="van" depart="1093.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_365" type="car_sedan" depart="1096.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_366" type="truck" depart="1099.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_367" type="car_compact" depart="1102.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_368" type="car_sedan" depart="1105.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_369" type="car_compact" depart="1108.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_370" type="car_compact" depart="1111.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_371" type="van" depart="1114.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_372" type="truck" depart="1117.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_373" type="car_compact" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="bike_28" type="bike" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_374" type="car_compact" depart="1123.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_375" type="car_compact" depart="1126.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_376" type="motorcycle" depart="1129.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_377" type="motorcycle" depart="1132.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_378" type="car_suv" depart="1135.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_379" type="car_suv" depart="1138.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_380" type="van" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_381" type="car_sedan" depart="1144.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_382" type="car_compact" depart="1147.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_383" type="van" depart="1150.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_384" type="truck" depart="1153.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_385" type="car_sedan" depart="1156.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_386" type="car_sedan" depart="1159.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="bike_29" type="bike" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_387" type="car_sedan" depart="1162.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_388" type="car_sedan" depart="1165.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_389" type="car_sedan" depart="1168.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_390" type="car_compact" depart="1171.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_391" type="car_sedan" depart="1174.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_392" type="car_sedan" depart="1177.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_393" type="motorcycle" depart="1180.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_394" type="car_compact" depart="1183.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_395" type="car_compact" depart="1186.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_396" type="car_compact" depart="1189.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_397" type="motorcycle" depart="1192.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_398" type="motorcycle" depart="1195.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_399" type="car_compact" depart="1198.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="bike_30" type="bike" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_400" type="car_suv" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_401" type="car_compact" depart="1204.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_402" type="car_compact" depart="1207.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_403" type="car_compact" depart="1210.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_404" type="truck" depart="1213.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_405" type="car_compact" depart="1216.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_406" type="bus" depart="1219.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_407" type="car_compact" depart="1222.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_408" type="car_compact" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_409" type="car_compact" depart="1228.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_410" type="motorcycle" depart="1231.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_411" type="bus" depart="1234.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_412" type="motorcycle" depart="1237.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_413" type="car_sedan" depart="1240.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_31" type="bike" depart="1241.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_414" type="car_suv" depart="1243.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_415" type="car_sedan" depart="1246.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_416" type="motorcycle" depart="1249.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_417" type="bus" depart="1252.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_418" type="car_suv" depart="1255.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_419" type="car_sedan" depart="1258.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_420" type="motorcycle" depart="1261.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_421" type="car_sedan" depart="1264.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_422" type="motorcycle" depart="1267.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_423" type="car_compact" depart="1270.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_424" type="car_compact" depart="1273.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_425" type="car_compact" depart="1276.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_426" type="van" depart="1279.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="bike_32" type="bike" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_427" type="car_sedan" depart="1282.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_428" type="motorcycle" depart="1285.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_429" type="car_compact" depart="1288.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_430" type="car_compact" depart="1291.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_431" type="car_sedan" depart="1294.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_432" type="car_suv" depart="1297.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_433" type="car_sedan" depart="1300.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_434" type="car_sedan" depart="1303.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_435" type="car_compact" depart="1306.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_436" type="van" depart="1309.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_437" type="car_suv" depart="1312.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_438" type="car_sedan" depart="1315.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_439" type="car_sedan" depart="1318.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="bike_33" type="bike" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_440" type="bus" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_441" type="bus" depart="1324.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_442" type="car_sedan" depart="1327.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_443" type="van" depart="1330.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_444" type="car_sedan" depart="1333.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_445" type="car_compact" depart="1336.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_446" type="car_compact" depart="1339.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_447" type="truck" depart="1342.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_448" type="car_sedan" depart="1345.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_449" type="car_suv" depart="1348.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_450" type="car_sedan" depart="1351.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_451" type="truck" depart="1354.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_452" type="car_compact" depart="1357.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_453" type="car_compact" depart="1360.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="bike_34" type="bike" depart="1361.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_454" type="car_sedan" depart="1363.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_455" type="car_suv" depart="1366.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_456" type="car_sedan" depart="1369.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_457" type="car_suv" depart="1372.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_458" type="car_compact" depart="1375.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_459" type="car_sedan" depart="1378.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_460" type="car_suv" depart="1381.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_461" type="car_suv" depart="1384.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_462" type="car_compact" depart="1387.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_463" type="truck" depart="1390.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_464" type="bus" depart="1393.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_465" type="car_compact" depart="1396.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_466" type="car_compact" depart="1399.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_35" type="bike" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_467" type="car_suv" depart="1402.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_468" type="motorcycle" depart="1405.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_469" type="motorcycle" depart="1408.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_470" type="truck" depart="1411.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_471" type="car_suv" depart="1414.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_472" type="motorcycle" depart="1417.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_473" type="car_compact" depart="1420.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_474" type="car_suv" depart="1423.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_475" type="bus" depart="1426.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_476" type="truck" depart="1429.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_477" type="motorcycle" depart="1432.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_478" type="car_sedan" depart="1435.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_479" type="car_sedan" depart="1438.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="bike_36" type="bike" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_480" type="motorcycle" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_481" type="car_compact" depart="1444.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_482" type="car_suv" depart="1447.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_483" type="car_compact" depart="1450.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_484" type="motorcycle" depart="1453.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_485" type="car_compact" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_486" type="truck" depart="1459.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_487" type="car_suv" depart="1462.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_488" type="bus" depart="1465.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_489" type="car_compact" depart="1468.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_490" type="car_sedan" depart="1471.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_491" type="car_sedan" depart="1474.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_492" type="car_suv" depart="1477.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_493" type="bus" depart="1480.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="bike_37" type="bike" depart="1481.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_494" type="car_compact" depart="1483.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_495" type="car_compact" depart="1486.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_496" type="car_compact" depart="1489.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_497" type="car_compact" depart="1492.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_498" type="car_suv" depart="1495.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_499" type="van" depart="1498.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_500" type="motorcycle" depart="1501.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_501" type="van" depart="1504.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_502" type="car_sedan" depart="1507.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_503" type="car_suv" depart="1510.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_504" type="car_compact" depart="1513.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_505" type="car_sedan" depart="1516.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_506" type="car_suv" depart="1519.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_38" type="bike" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_507" type="car_compact" depart="1522.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_508" type="car_compact" depart="1525.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_509" type="car_sedan" depart="1528.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_510" type="car_compact" depart="1531.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_511" type="car_suv" depart="1534.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_512" type="car_sedan" depart="1537.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_513" type="van" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_514" type="car_sedan" depart="1543.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_515" type="car_compact" depart="1546.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_516" type="car_sedan" depart="1549.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_517" type="car_suv" depart="1552.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_518" type="car_compact" depart="1555.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_519" type="car_compact" depart="1558.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_39" type="bike" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_520" type="van" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_521" type="car_suv" depart="1564.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_522" type="car_compact" depart="1567.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_523" type="car_compact" depart="1570.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_524" type="motorcycle" depart="1573.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_525" type="car_compact" depart="1576.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_526" type="car_suv" depart="1579.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_527" type="car_compact" depart="1582.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_528" type="car_sedan" depart="1585.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_529" type="motorcycle" depart="1588.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_530" type="car_compact" depart="1591.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_531" type="car_sedan" depart="1594.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_532" type="car_sedan" depart="1597.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_533" type="van" depart="1600.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="bike_40" type="bike" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_534" type="car_compact" depart="1603.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_535" type="car_sedan" depart="1606.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_536" type="car_sedan" depart="1609.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_537" type="car_suv" depart="1612.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_538" type="truck" depart="1615.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_539" type="car_compact" depart="1618.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_540" type="car_sedan" depart="1621.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_541" type="car_sedan" depart="1624.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_542" type="car_sedan" depart="1627.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_543" type="car_compact" depart="1630.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_544" type="car_sedan" depart="1633.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_545" type="car_sedan" depart="1636.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_546" type="car_suv" depart="1639.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="bike_41" type="bike" depart="1641.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_547" type="car_compact" depart="1642.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_548" type="van" depart="1645.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_549" type="car_sedan" depart="1648.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_550" type="motorcycle" depart="1651.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_551" type="car_sedan" depart="1654.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_552" type="van" depart="1657.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_553" type="motorcycle" depart="1660.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_554" type="car_sedan" depart="1663.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_555" type="van" depart="1666.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_556" type="car_sedan" depart="1669.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_557" type="car_sedan" depart="1672.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_558" type="car_sedan" depart="1675.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_559" type="car_sedan" depart="1678.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_42" type="bike" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_560" type="car_sedan" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_561" type="car_compact" depart="1684.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_562" type="van" depart="1687.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_563" type="motorcycle" depart="1690.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_564" type="car_sedan" depart="1693.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_565" type="car_sedan" depart="1696.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_566" type="motorcycle" depart="1699.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_567" type="car_sedan" depart="1702.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_568" type="car_compact" depart="1705.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_569" type="van" depart="1708.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_570" type="car_sedan" depart="1711.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_571" type="bus" depart="1714.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_572" type="van" depart="1717.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_573" type="car_compact" depart="1720.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="bike_43" type="bike" depart="1721.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_574" type="car_compact" depart="1723.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_575" type="car_sedan" depart="1726.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_576" type="van" depart="1729.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_577" type="car_compact" depart="1732.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_578" type="car_compact" depart="1735.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_579" type="car_compact" depart="1738.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_580" type="motorcycle" depart="1741.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_581" type="motorcycle" depart="1744.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_582" type="motorcycle" depart="1747.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_583" type="car_suv" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_584" type="motorcycle" depart="1753.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_585" type="motorcycle" depart="1756.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_586" type="motorcycle" depart="1759.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="bike_44" type="bike" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_587" type="van" depart="1762.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_588" type="car_sedan" depart="1765.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_589" type="car_sedan" depart="1768.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_590" type="motorcycle" depart="1771.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_591" type="car_sedan" depart="1774.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_592" type="motorcycle" depart="1777.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_593" type="car_compact" depart="1780.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_594" type="bus" depart="1783.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_595" type="car_compact" depart="1786.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_596" type="car_compact" depart="1789.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_597" type="car_compact" depart="1792.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_598" type="motorcycle" depart="1795.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_599" type="car_compact" depart="1798.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_45" type="bike" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_600" type="car_compact" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_601" type="car_sedan" depart="1804.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_602" type="car_sedan" depart="1807.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_603" type="car_compact" depart="1810.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_604" type="car_suv" depart="1813.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_605" type="car_sedan" depart="1816.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_606" type="car_compact" depart="1819.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_607" type="car_sedan" depart="1822.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_608" type="van" depart="1825.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_609" type="motorcycle" depart="1828.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_610" type="van" depart="1831.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_611" type="car_compact" depart="1834.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_612" type="car_suv" depart="1837.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_613" type="car_compact" depart="1840.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="bike_46" type="bike" depart="1841.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_614" type="car_compact" depart="1843.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_615" type="bus" depart="1846.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_616" type="car_suv" depart="1849.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_617" type="car_sedan" depart="1852.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_618" type="van" depart="1855.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_619" type="car_suv" depart="1858.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_620" type="truck" depart="1861.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_621" type="car_sedan" depart="1864.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_622" type="car_sedan" depart="1867.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_623" type="motorcycle" depart="1870.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_624" type="bus" depart="1873.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_625" type="car_compact" depart="1876.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_626" type="van" depart="1879.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="bike_47" type="bike" depart="1881.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_627" type="car_sedan" depart="1882.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_628" type="car_compact" depart="1885.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_629" type="truck" depart="1888.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_630" type="car_suv" depart="1891.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_631" type="car_suv" depart="1894.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_632" type="bus" depart="1897.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_633" type="motorcycle" depart="1900.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_634" type="car_compact" depart="1903.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_635" type="car_suv" depart="1906.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_636" type="car_sedan" depart="1909.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_637" type="car_compact" depart="1912.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_638" type="motorcycle" depart="1915.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_639" type="car_sedan" depart="1918.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="bike_48" type="bike" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_640" type="car_sedan" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_641" type="car_sedan" depart="1924.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_642" type="car_suv" depart="1927.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_643" type="car_suv" depart="1930.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_644" type="car_compact" depart="1933.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_645" type="car_compact" depart="1936.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_646" type="van" depart="1939.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_647" type="car_suv" depart="1942.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_648" type="car_sedan" depart="1945.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_649" type="truck" depart="1948.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_650" type="car_sedan" depart="1951.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_651" type="car_compact" depart="1954.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_652" type="car_compact" depart="1957.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_653" type="car_compact" depart="1960.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="bike_49" type="bike" depart="1961.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_654" type="car_sedan" depart="1963.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_655" type="car_compact" depart="1966.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_656" type="motorcycle" depart="1969.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_657" type="car_sedan" depart="1972.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_658" type="car_sedan" depart="1975.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_659" type="bus" depart="1978.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_660" type="car_compact" depart="1981.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_661" type="truck" depart="1984.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_662" type="bus" depart="1987.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_663" type="motorcycle" depart="1990.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_664" type="car_sedan" depart="1993.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_665" type="truck" depart="1996.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_666" type="car_suv" depart="1999.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_50" type="bike" depart="2001.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_667" type="car_compact" depart="2002.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_668" type="van" depart="2005.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_669" type="car_sedan" depart="2008.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_670" type="van" depart="2011.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_671" type="car_sedan" depart="2014.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_672" type="car_compact" depart="2017.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_673" type="car_suv" depart="2020.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_674" type="car_compact" depart="2023.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_675" type="car_suv" depart="2026.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_676" type="car_sedan" depart="2029.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_677" type="car_compact" depart="2032.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_678" type="car_compact" depart="2035.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_679" type="van" depart="2038.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_51" type="bike" depart="2041.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_680" type="car_compact" depart="2041.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_681" type="car_sedan" depart="2044.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_682" type="car_sedan" depart="2047.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_683" type="car_sedan" depart="2050.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_684" type="car_compact" depart="2053.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_685" type="van" depart="2056.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_686" type="motorcycle" depart="2059.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_687" type="motorcycle" depart="2062.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_688" type="car_sedan" depart="2065.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_689" type="car_sedan" depart="2068.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_690" type="car_sedan" depart="2071.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_691" type="car_compact" depart="2074.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_692" type="car_compact" depart="2077.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_693" type="car_sedan" depart="2080.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_52" type="bike" depart="2081.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_694" type="car_sedan" depart="2083.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_695" type="car_sedan" depart="2086.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_696" type="van" depart="2089.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_697" type="car_suv" depart="2092.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_698" type="car_sedan" depart="2095.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_699" type="car_sedan" depart="2098.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_700" type="motorcycle" depart="2101.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_701" type="car_compact" depart="2104.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_702" type="car_compact" depart="2107.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_703" type="van" depart="2110.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_704" type="car_sedan" depart="2113.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_705" type="car_suv" depart="2116.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_706" type="car_suv" depart="2119.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="bike_53" type="bike" depart="2121.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_707" type="car_sedan" depart="2122.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_708" type="car_compact" depart="2125.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_709" type="truck" depart="2128.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_710" type="car_sedan" depart="2131.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_711" type="truck" depart="2134.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_712" type="car_compact" depart="2137.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_713" type="car_sedan" depart="2140.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_714" type="car_sedan" depart="2143.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_715" type="truck" depart="2146.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_716" type="car_sedan" depart="2149.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_717" type="car_sedan" depart="2152.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_718" type="motorcycle" depart="2155.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_719" type="car_compact" depart="2158.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_54" type="bike" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_720" type="car_sedan" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_721" type="van" depart="2164.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_722" type="car_compact" depart="2167.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_723" type="car_sedan" depart="2170.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_724" type="motorcycle" depart="2173.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_725" type="car_compact" depart="2176.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_726" type="car_compact" depart="2179.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_727" type="truck" depart="2182.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_728" type="motorcycle" depart="2185.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_729" type="car_sedan" depart="2188.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_730" type="car_sedan" depart="2191.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_731" type="car_compact" depart="2194.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_732" type="car_compact" depart="2197.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_733" type="car_sedan" depart="2200.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="bike_55" type="bike" depart="2201.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_734" type="car_sedan" depart="2203.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_735" type="car_compact" depart="2206.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_736" type="car_suv" depart="2209.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_737" type="car_compact" depart="2212.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_738" type="motorcycle" depart="2215.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_739" type="van" depart="2218.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_740" type="car_compact" depart="2221.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_741" type="car_sedan" depart="2224.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_742" type="car_suv" depart="2227.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_743" type="car_sedan" depart="2230.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_744" type="car_sedan" depart="2233.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_745" type="car_compact" depart="2236.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_746" type="car_compact" depart="2239.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_56" type="bike" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_747" type="car_compact" depart="2242.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_748" type="car_compact" depart="2245.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_749" type="motorcycle" depart="2248.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_750" type="bus" depart="2251.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_751" type="car_suv" depart="2254.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_752" type="car_compact" depart="2257.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_753" type="van" depart="2260.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_754" type="truck" depart="2263.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_755" type="bus" depart="2266.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_756" type="car_sedan" depart="2269.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_757" type="car_sedan" depart="2272.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_758" type="car_sedan" depart="2275.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_759" type="car_sedan" depart="2278.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="bike_57" type="bike" depart="2281.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_760" type="car_sedan" depart="2281.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_761" type="motorcycle" depart="2284.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_762" type="car_compact" depart="2287.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_763" type="truck" depart="2290.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_764" type="car_compact" depart="2293.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_765" type="car_sedan" depart="2296.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_766" type="van" depart="2299.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_767" type="car_suv" depart="2302.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_768" type="motorcycle" depart="2305.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_769" type="car_compact" depart="2308.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_770" type="car_suv" depart="2311.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_771" type="car_sedan" depart="2314.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_772" type="car_sedan" depart="2317.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_773" type="van" depart="2320.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="bike_58" type="bike" depart="2321.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_774" type="car_sedan" depart="2323.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_775" type="bus" depart="2326.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_776" type="van" depart="2329.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_777" type="car_compact" depart="2332.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_778" type="van" depart="2335.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_779" type="car_suv" depart="2338.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_780" type="van" depart="2341.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_781" type="car_compact" depart="2344.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_782" type="car_compact" depart="2347.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_783" type="car_compact" depart="2350.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_784" type="car_suv" depart="2353.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_785" type="car_sedan" depart="2356.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_786" type="car_sedan" depart="2359.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="bike_59" type="bike" depart="2361.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_787" type="truck" depart="2362.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_788" type="car_compact" depart="2365.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_789" type="car_compact" depart="2368.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_790" type="car_compact" depart="2371.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_791" type="car_compact" depart="2374.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_792" type="van" depart="2377.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_793" type="car_sedan" depart="2380.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_794" type="van" depart="2383.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_795" type="van" depart="2386.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_796" type="motorcycle" depart="2389.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_797" type="van" depart="2392.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_798" type="car_compact" depart="2395.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_799" type="car_compact" depart="2398.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_60" type="bike" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_800" type="car_sedan" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_801" type="car_sedan" depart="2404.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_802" type="car_compact" depart="2407.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_803" type="car_sedan" depart="2410.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_804" type="car_suv" depart="2413.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_805" type="truck" depart="2416.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_806" type="car_sedan" depart="2419.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_807" type="car_compact" depart="2422.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_808" type="car_sedan" depart="2425.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_809" type="car_sedan" depart="2428.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_810" type="car_suv" depart="2431.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_811" type="van" depart="2434.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_812" type="car_compact" depart="2437.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_813" type="truck" depart="2440.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="bike_61" type="bike" depart="2441.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_814" type="car_compact" depart="2443.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_815" type="car_compact" depart="2446.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_816" type="motorcycle" depart="2449.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_817" type="car_compact" depart="2452.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_818" type="car_suv" depart="2455.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_819" type="van" depart="2458.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_820" type="car_compact" depart="2461.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_821" type="car_compact" depart="2464.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_822" type="car_compact" depart="2467.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_823" type="car_sedan" depart="2470.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_824" type="car_suv" depart="2473.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_825" type="car_suv" depart="2476.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_826" type="bus" depart="2479.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="bike_62" type="bike" depart="2481.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_827" type="car_sedan" depart="2482.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_828" type="motorcycle" depart="2485.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_829" type="car_compact" depart="2488.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_830" type="car_suv" depart="2491.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_831" type="van" depart="2494.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_832" type="car_suv" depart="2497.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_833" type="car_sedan" depart="2500.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_834" type="car_suv" depart="2503.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_835" type="car_suv" depart="2506.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_836" type="car_compact" depart="2509.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_837" type="car_compact" depart="2512.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_838" type="car_suv" depart="2515.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_839" type="car_suv" depart="2518.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_63" type="bike" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_840" type="car_sedan" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_841" type="truck" depart="2524.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_842" type="car_suv" depart="2527.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_843" type="car_sedan" depart="2530.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_844" type="car_suv" depart="2533.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_845" type="car_suv" depart="2536.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_846" type="van" depart="2539.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_847" type="car_sedan" depart="2542.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_848" type="car_compact" depart="2545.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_849" type="car_sedan" depart="2548.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_850" type="car_compact" depart="2551.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_851" type="car_suv" depart="2554.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_852" type="car_sedan" depart="2557.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_853" type="car_sedan" depart="2560.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="bike_64" type="bike" depart="2561.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_854" type="car_sedan" depart="2563.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_855" type="car_compact" depart="2566.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_856" type="car_suv" depart="2569.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_857" type="motorcycle" depart="2572.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_858" type="car_sedan" depart="2575.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_859" type="car_compact" depart="2578.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_860" type="car_sedan" depart="2581.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_861" type="van" depart="2584.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_862" type="car_sedan" depart="2587.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_863" type="car_compact" depart="2590.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_864" type="car_compact" depart="2593.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_865" type="car_suv" depart="2596.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_866" type="motorcycle" depart="2599.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="bike_65" type="bike" depart="2601.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_867" type="car_compact" depart="2602.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_868" type="car_sedan" depart="2605.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_869" type="car_suv" depart="2608.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_870" type="car_sedan" depart="2611.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_871" type="car_compact" depart="2614.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_872" type="car_suv" depart="2617.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_873" type="car_compact" depart="2620.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_874" type="motorcycle" depart="2623.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_875" type="car_sedan" depart="2626.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_876" type="motorcycle" depart="2629.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_877" type="car_compact" depart="2632.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_878" type="car_sedan" depart="2635.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_879" type="van" depart="2638.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="bike_66" type="bike" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_880" type="car_suv" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_881" type="car_suv" depart="2644.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_882" type="car_compact" depart="2647.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_883" type="car_sedan" depart="2650.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_884" type="van" depart="2653.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_885" type="car_sedan" depart="2656.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_886" type="car_suv" depart="2659.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_887" type="car_compact" depart="2662.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_888" type="car_sedan" depart="2665.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_889" type="van" depart="2668.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_890" type="van" depart="2671.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_891" type="car_sedan" depart="2674.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_892" type="car_suv" depart="2677.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_893" type="car_suv" depart="2680.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="bike_67" type="bike" depart="2681.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_894" type="car_sedan" depart="2683.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_895" type="car_sedan" depart="2686.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_896" type="car_sedan" depart="2689.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_897" type="car_compact" depart="2692.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_898" type="bus" depart="2695.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_899" type="car_compact" depart="2698.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_900" type="car_sedan" depart="2701.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_901" type="car_compact" depart="2704.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_902" type="car_sedan" depart="2707.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_903" type="car_compact" depart="2710.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_904" type="car_compact" depart="2713.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_905" type="car_sedan" depart="2716.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_906" type="car_sedan" depart="2719.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="bike_68" type="bike" depart="2721.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_907" type="car_sedan" depart="2722.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_908" type="motorcycle" depart="2725.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_909" type="car_sedan" depart="2728.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_910" type="car_sedan" depart="2731.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_911" type="car_sedan" depart="2734.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_912" type="van" depart="2737.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_913" type="car_sedan" depart="2740.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_914" type="car_compact" depart="2743.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_915" type="car_compact" depart="2746.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_916" type="car_suv" depart="2749.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_917" type="car_compact" depart="2752.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_918" type="bus" depart="2755.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_919" type="motorcycle" depart="2758.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_69" type="bike" depart="2761.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_920" type="motorcycle" depart="2761.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_921" type="car_compact" depart="2764.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_922" type="car_compact" depart="2767.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_923" type="car_compact" depart="2770.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_924" type="car_compact" depart="2773.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_925" type="van" depart="2776.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_926" type="car_compact" depart="2779.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_927" type="car_compact" depart="2782.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_928" type="car_sedan" depart="2785.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_929" type="car_sedan" depart="2788.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_930" type="car_compact" depart="2791.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_931" type="car_suv" depart="2794.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_932" type="truck" depart="2797.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_933" type="motorcycle" depart="2800.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="bike_70" type="bike" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_934" type="car_sedan" depart="2803.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_935" type="bus" depart="2806.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_936" type="car_sedan" depart="2809.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_937" type="car_compact" depart="2812.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_938" type="car_sedan" depart="2815.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_939" type="bus" depart="2818.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_940" type="van" depart="2821.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_941" type="car_compact" depart="2824.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_942" type="car_sedan" depart="2827.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_943" type="van" depart="2830.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_944" type="car_compact" depart="2833.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_945" type="truck" depart="2836.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_946" type="truck" depart="2839.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="bike_71" type="bike" depart="2841.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_947" type="car_suv" depart="2842.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_948" type="car_compact" depart="2845.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_949" type="car_sedan" depart="2848.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_950" type="van" depart="2851.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_951" type="car_compact" depart="2854.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_952" type="motorcycle" depart="2857.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_953" type="car_compact" depart="2860.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_954" type="car_suv" depart="2863.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_955" type="car_sedan" depart="2866.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_956" type="car_sedan" depart="2869.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_957" type="car_compact" depart="2872.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_958" type="car_sedan" depart="2875.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_959" type="car_sedan" depart="2878.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_72" type="bike" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_960" type="car_sedan" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_961" type="car_suv" depart="2884.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_962" type="van" depart="2887.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_963" type="car_compact" depart="2890.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_964" type="car_sedan" depart="2893.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_965" type="bus" depart="2896.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_966" type="car_compact" depart="2899.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_967" type="car_compact" depart="2902.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_968" type="motorcycle" depart="2905.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_969" type="car_compact" depart="2908.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_970" type="car_suv" depart="2911.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_971" type="car_suv" depart="2914.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_972" type="truck" depart="2917.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_973" type="car_suv" depart="2920.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="bike_73" type="bike" depart="2921.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_974" type="car_compact" depart="2923.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_975" type="car_compact" depart="2926.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_976" type="motorcycle" depart="2929.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_977" type="car_compact" depart="2932.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_978" type="car_compact" depart="2935.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_979" type="car_suv" depart="2938.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_980" type="motorcycle" depart="2941.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_981" type="car_compact" depart="2944.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_982" type="van" depart="2947.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_983" type="car_suv" depart="2950.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_984" type="van" depart="2953.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_985" type="car_compact" depart="2956.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_986" type="car_compact" depart="2959.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="bike_74" type="bike" depart="2961.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_987" type="motorcycle" depart="2962.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_988" type="van" depart="2965.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_989" type="car_suv" depart="2968.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_990" type="car_sedan" depart="2971.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_991" type="car_compact" depart="2974.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_992" type="car_sedan" depart="2977.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_993" type="car_compact" depart="2980.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_994" type="car_sedan" depart="2983.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_995" type="car_suv" depart="2986.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_996" type="car_compact" depart="2989.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_997" type="van" depart="2992.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_998" type="car_compact" depart="2995.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_999" type="motorcycle" depart="2998.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="bike_75" type="bike" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1000" type="car_sedan" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1001" type="car_sedan" depart="3004.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1002" type="van" depart="3007.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1003" type="car_compact" depart="3010.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1004" type="motorcycle" depart="3013.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1005" type="car_sedan" depart="3016.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1006" type="car_compact" depart="3019.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1007" type="van" depart="3022.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1008" type="car_compact" depart="3025.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1009" type="car_sedan" depart="3028.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1010" type="car_compact" depart="3031.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1011" type="car_sedan" depart="3034.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1012" type="car_compact" depart="3037.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1013" type="car_compact" depart="3040.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_76" type="bike" depart="3041.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1014" type="car_compact" depart="3043.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1015" type="car_suv" depart="3046.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1016" type="van" depart="3049.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1017" type="car_suv" depart="3052.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1018" type="motorcycle" depart="3055.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1019" type="motorcycle" depart="3058.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1020" type="truck" depart="3061.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1021" type="car_compact" depart="3064.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1022" type="car_sedan" depart="3067.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1023" type="car_sedan" depart="3070.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1024" type="car_suv" depart="3073.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1025" type="car_compact" depart="3076.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1026" type="car_sedan" depart="3079.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="bike_77" type="bike" depart="3081.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1027" type="car_compact" depart="3082.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1028" type="car_sedan" depart="3085.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1029" type="car_compact" depart="3088.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1030" type="car_suv" depart="3091.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1031" type="car_sedan" depart="3094.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1032" type="motorcycle" depart="3097.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_1033" type="car_compact" depart="3100.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1034" type="car_compact" depart="3103.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1035" type="car_compact" depart="3106.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1036" type="bus" depart="3109.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1037" type="car_suv" depart="3112.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1038" type="car_suv" depart="3115.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_1039" type="car_sedan" depart="3118.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="bike_78" type="bike" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1040" type="car_compact" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1041" type="car_sedan" depart="3124.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1042" type="van" depart="3127.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1043" type="car_suv" depart="3130.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1044" type="car_suv" depart="3133.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1045" type="car_sedan" depart="3136.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1046" type="car_suv" depart="3139.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1047" type="car_suv" depart="3142.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1048" type="car_sedan" depart="3145.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1049" type="car_sedan" depart="3148.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1050" type="car_suv" depart="3151.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1051" type="car_suv" depart="3154.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1052" type="truck" depart="3157.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1053" type="motorcycle" depart="3160.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="bike_79" type="bike" depart="3161.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1054" type="car_compact" depart="3163.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1055" type="truck" depart="3166.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_1056" type="car_suv" depart="3169.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1057" type="car_sedan" depart="3172.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1058" type="car_suv" depart="3175.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1059" type="car_compact" depart="3178.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1060" type="car_sedan" depart="3181.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1061" type="motorcycle" depart="3184.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_1062" type="car_sedan" depart="3187.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1063" type="van" depart="3190.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1064" type="car_sedan" depart="3193.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1065" type="car_compact" depart="3196.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1066" type="van" depart="3199.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="bike_80" type="bike" depart="3201.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1067" type="car_suv" depart="3202.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1068" type="motorcycle" depart="3205.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1069" type="car_compact" depart="3208.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1070" type="bus" depart="3211.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1071" type="car_sedan" depart="3214.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1072" type="car_compact" depart="3217.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1073" type="car_sedan" depart="3220.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1074" type="car_compact" depart="3223.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1075" type="car_sedan" depart="3226.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1076" type="car_sedan" depart="3229.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1077" type="car_sedan" depart="3232.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1078" type="car_suv" depart="3235.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1079" type="car_compact" depart="3238.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="bike_81" type="bike" depart="3241.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1080" type="motorcycle" depart="3241.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1081" type="motorcycle" depart="3244.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1082" type="car_sedan" depart="3247.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1083" type="car_suv" depart="3250.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1084" type="truck" depart="3253.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1085" type="car_suv" depart="3256.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1086" type="car_sedan" depart="3259.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1087" type="car_compact" depart="3262.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1088" type="car_sedan" depart="3265.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1089" type="bus" depart="3268.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1090" type="car_sedan" depart="3271.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1091" type="car_sedan" depart="3274.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1092" type="car_sedan" depart="3277.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1093" type="van" depart="3280.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="bike_82" type="bike" depart="3281.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1094" type="car_sedan" depart="3283.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1095" type="motorcycle" depart="3286.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1096" type="motorcycle" depart="3289.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1097" type="bus" depart="3292.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1098" type="motorcycle" depart="3295.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1099" type="car_sedan" depart="3298.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1100" type="car_compact" depart="3301.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1101" type="car_compact" depart="3304.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1102" type="truck" depart="3307.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1103" type="truck" depart="3310.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1104" type="van" depart="3313.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1105" type="car_suv" depart="3316.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1106" type="truck" depart="3319.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_83" type="bike" depart="3321.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1107" type="car_suv" depart="3322.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1108" type="car_compact" depart="3325.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1109" type="car_sedan" depart="3328.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1110" type="motorcycle" depart="3331.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1111" type="motorcycle" depart="3334.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1112" type="car_suv" depart="3337.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1113" type="car_compact" depart="3340.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1114" type="car_compact" depart="3343.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1115" type="car_compact" depart="3346.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1116" type="car_suv" depart="3349.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1117" type="van" depart="3352.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1118" type="car_compact" depart="3355.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1119" type="motorcycle" depart="3358.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="bike_84" type="bike" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1120" type="car_compact" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1121" type="car_compact" depart="3364.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1122" type="car_sedan" depart="3367.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1123" type="car_compact" depart="3370.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_1124" type="motorcycle" depart="3373.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1125" type="car_compact" depart="3376.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1126" type="motorcycle" depart="3379.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1127" type="truck" depart="3382.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1128" type="car_sedan" depart="3385.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1129" type="bus" depart="3388.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1130" type="car_compact" depart="3391.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1131" type="car_suv" depart="3394.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1132" type="car_suv" depart="3397.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1133" type="truck" depart="3400.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="bike_85" type="bike" depart="3401.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1134" type="car_compact" depart="3403.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1135" type="car_compact" depart="3406.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1136" type="van" depart="3409.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1137" type="truck" depart="3412.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1138" type="car_sedan" depart="3415.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1139" type="car_compact" depart="3418.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1140" type="car_compact" depart="3421.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1141" type="motorcycle" depart="3424.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1142" type="bus" depart="3427.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1143" type="car_compact" depart="3430.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1144" type="car_suv" depart="3433.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1145" type="motorcycle" depart="3436.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1146" type="motorcycle" depart="3439.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_86" type="bike" depart="3441.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1147" type="car_compact" depart="3442.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1148" type="car_suv" depart="3445.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1149" type="car_sedan" depart="3448.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1150" type="car_sedan" depart="3451.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1151" type="car_sedan" depart="3454.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1152" type="car_compact" depart="3457.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1153" type="car_sedan" depart="3460.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1154" type="motorcycle" depart="3463.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1155" type="car_sedan" depart="3466.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1156" type="car_suv" depart="3469.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1157" type="car_compact" depart="3472.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1158" type="car_sedan" depart="3475.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1159" type="car_sedan" depart="3478.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_87" type="bike" depart="3481.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1160" type="bus" depart="3481.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1161" type="car_suv" depart="3484.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1162" type="car_compact" depart="3487.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1163" type="car_sedan" depart="3490.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1164" type="car_sedan" depart="3493.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1165" type="car_compact" depart="3496.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1166" type="car_suv" depart="3499.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_1167" type="car_suv" depart="3502.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1168" type="car_compact" depart="3505.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1169" type="car_compact" depart="3508.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1170" type="car_sedan" depart="3511.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1171" type="car_suv" depart="3514.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1172" type="car_compact" depart="3517.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1173" type="van" depart="3520.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="bike_88" type="bike" depart="3521.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1174" type="bus" depart="3523.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1175" type="car_sedan" depart="3526.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1176" type="car_sedan" depart="3529.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1177" type="car_sedan" depart="3532.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1178" type="car_compact" depart="3535.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1179" type="bus" depart="3538.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_1180" type="car_compact" depart="3541.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1181" type="truck" depart="3544.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1182" type="van" depart="3547.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1183" type="motorcycle" depart="3550.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1184" type="car_suv" depart="3553.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1185" type="car_sedan" depart="3556.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1186" type="van" depart="3559.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_89" type="bike" depart="3561.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1187" type="car_compact" depart="3562.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1188" type="car_compact" depart="3565.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1189" type="car_sedan" depart="3568.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1190" type="truck" depart="3571.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1191" type="car_suv" depart="3574.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1192" type="motorcycle" depart="3577.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1193" type="car_sedan" depart="3580.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1194" type="car_compact" depart="3583.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1195" type="truck" depart="3586.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1196" type="car_compact" depart="3589.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1197" type="car_sedan" depart="3592.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1198" type="car_sedan" depart="3595.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1199" type="truck" depart="3598.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
</routes>
