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
    <vehicle id="init_110" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="init_111" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="init_112" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </vehicle>
    <vehicle id="init_113" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="init_114" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="init_115" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="init_116" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="init_117" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_118" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="init_119" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="init_12" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="init_120" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="init_121" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="init_122" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="init_123" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="init_124" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="init_125" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="init_126" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="init_127" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="init_128" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="init_129" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="init_13" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="init_130" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="init_131" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="init_132" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="init_133" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="init_134" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="init_135" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="init_136" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="init_137" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="init_138" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="init_139" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="init_14" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="init_140" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="init_141" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="init_142" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="init_143" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_144" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="init_145" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="init_146" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="init_147" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="init_148" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_149" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="init_15" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="init_150" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="init_151" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="init_152" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="init_153" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="init_154" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="init_155" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="init_156" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="init_157" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="init_158" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="init_159" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="init_16" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="init_160" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="init_161" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="init_162" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="init_163" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="init_164" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="init_165" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="init_166" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="init_167" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="init_168" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="init_169" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="init_17" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="init_170" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="init_171" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="init_172" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="init_173" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="init_174" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="init_175" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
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
    <vehicle id="initbike_5" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="initbike_6" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="initbike_7" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="bike_0" type="bike" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_0" type="bus" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1" type="car_suv" depart="2.88" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_2" type="car_compact" depart="4.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_3" type="car_sedan" depart="6.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_4" type="car_suv" depart="8.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_5" type="car_compact" depart="10.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_6" type="van" depart="12.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_7" type="car_compact" depart="14.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_8" type="car_sedan" depart="16.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_9" type="van" depart="17.88" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_10" type="car_compact" depart="19.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_11" type="car_suv" depart="21.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_12" type="car_sedan" depart="23.50" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_13" type="car_sedan" depart="25.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="bike_1" type="bike" depart="26.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_14" type="car_sedan" depart="27.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_15" type="car_compact" depart="29.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_16" type="car_compact" depart="31.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_17" type="bus" depart="32.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_18" type="car_sedan" depart="34.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_19" type="car_suv" depart="36.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_20" type="car_compact" depart="38.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_21" type="car_sedan" depart="40.38" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_22" type="car_sedan" depart="42.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_23" type="car_suv" depart="44.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_24" type="motorcycle" depart="46.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_25" type="truck" depart="47.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_26" type="bus" depart="49.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="bike_2" type="bike" depart="51.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_27" type="car_sedan" depart="51.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_28" type="car_sedan" depart="53.50" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_29" type="car_compact" depart="55.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_30" type="car_compact" depart="57.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_31" type="car_sedan" depart="59.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_32" type="van" depart="61.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_33" type="car_compact" depart="62.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_34" type="motorcycle" depart="64.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_35" type="car_compact" depart="66.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_36" type="car_suv" depart="68.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_37" type="car_sedan" depart="70.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_38" type="car_compact" depart="72.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_39" type="car_compact" depart="74.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="bike_3" type="bike" depart="76.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_40" type="car_sedan" depart="76.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_41" type="motorcycle" depart="77.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_42" type="car_compact" depart="79.75" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_43" type="car_compact" depart="81.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_44" type="car_compact" depart="83.50" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_45" type="car_sedan" depart="85.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_46" type="car_compact" depart="87.25" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_47" type="truck" depart="89.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_48" type="car_compact" depart="91.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_49" type="car_suv" depart="92.88" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_50" type="car_suv" depart="94.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_51" type="car_suv" depart="96.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_52" type="car_suv" depart="98.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_53" type="motorcycle" depart="100.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_4" type="bike" depart="101.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_54" type="motorcycle" depart="102.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_55" type="car_sedan" depart="104.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_56" type="car_sedan" depart="106.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_57" type="car_suv" depart="107.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_58" type="car_compact" depart="109.75" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_59" type="motorcycle" depart="111.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_60" type="car_compact" depart="113.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_61" type="car_suv" depart="115.38" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_62" type="car_compact" depart="117.25" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_63" type="car_compact" depart="119.12" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_64" type="car_compact" depart="121.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_65" type="car_sedan" depart="122.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_66" type="motorcycle" depart="124.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="bike_5" type="bike" depart="126.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_67" type="car_compact" depart="126.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_68" type="car_compact" depart="128.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_69" type="motorcycle" depart="130.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_70" type="car_sedan" depart="132.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_71" type="car_sedan" depart="134.12" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_72" type="car_compact" depart="136.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_73" type="car_sedan" depart="137.88" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_74" type="car_compact" depart="139.75" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_75" type="car_compact" depart="141.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_76" type="car_compact" depart="143.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_77" type="car_compact" depart="145.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_78" type="car_suv" depart="147.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_79" type="car_sedan" depart="149.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="bike_6" type="bike" depart="151.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_80" type="car_compact" depart="151.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_81" type="car_compact" depart="152.88" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_82" type="car_suv" depart="154.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_83" type="car_sedan" depart="156.62" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_84" type="car_suv" depart="158.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_85" type="car_sedan" depart="160.38" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_86" type="car_sedan" depart="162.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_87" type="truck" depart="164.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_88" type="car_suv" depart="166.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_89" type="car_sedan" depart="167.88" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_90" type="car_sedan" depart="169.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_91" type="motorcycle" depart="171.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_92" type="car_compact" depart="173.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_93" type="car_sedan" depart="175.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="bike_7" type="bike" depart="176.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_94" type="car_compact" depart="177.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_95" type="bus" depart="179.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_96" type="car_suv" depart="181.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_97" type="motorcycle" depart="182.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_98" type="car_sedan" depart="184.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_99" type="car_sedan" depart="186.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_100" type="car_suv" depart="188.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_101" type="car_sedan" depart="190.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_102" type="bus" depart="192.25" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_103" type="car_sedan" depart="194.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_104" type="motorcycle" depart="196.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_105" type="car_compact" depart="197.88" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_106" type="car_sedan" depart="199.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="bike_8" type="bike" depart="201.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_107" type="car_sedan" depart="201.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_108" type="car_suv" depart="203.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_109" type="car_compact" depart="205.38" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_110" type="car_sedan" depart="207.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_111" type="car_suv" depart="209.12" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_112" type="van" depart="211.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_113" type="car_compact" depart="212.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_114" type="car_suv" depart="214.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_115" type="car_compact" depart="216.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_116" type="car_suv" depart="218.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_117" type="car_compact" depart="220.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_118" type="bus" depart="222.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_119" type="car_sedan" depart="224.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="bike_9" type="bike" depart="226.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_120" type="car_sedan" depart="226.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_121" type="car_compact" depart="227.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_122" type="car_sedan" depart="229.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_123" type="car_suv" depart="231.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_124" type="motorcycle" depart="233.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_125" type="truck" depart="235.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_126" type="car_compact" depart="237.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_127" type="motorcycle" depart="239.12" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_128" type="car_sedan" depart="241.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_129" type="car_suv" depart="242.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_130" type="car_sedan" depart="244.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_131" type="car_suv" depart="246.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_132" type="car_compact" depart="248.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_133" type="car_sedan" depart="250.38" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="bike_10" type="bike" depart="251.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_134" type="car_suv" depart="252.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_135" type="car_suv" depart="254.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_136" type="car_sedan" depart="256.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_137" type="car_compact" depart="257.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_138" type="truck" depart="259.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_139" type="car_suv" depart="261.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_140" type="truck" depart="263.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_141" type="motorcycle" depart="265.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_142" type="car_sedan" depart="267.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_143" type="car_compact" depart="269.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_144" type="motorcycle" depart="271.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_145" type="bus" depart="272.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_146" type="car_sedan" depart="274.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_11" type="bike" depart="276.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_147" type="motorcycle" depart="276.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_148" type="car_compact" depart="278.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_149" type="car_sedan" depart="280.38" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_150" type="van" depart="282.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_151" type="car_sedan" depart="284.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_152" type="car_sedan" depart="286.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_153" type="car_compact" depart="287.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_154" type="car_suv" depart="289.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_155" type="motorcycle" depart="291.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_156" type="car_compact" depart="293.50" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_157" type="car_sedan" depart="295.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_158" type="motorcycle" depart="297.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_159" type="car_sedan" depart="299.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="bike_12" type="bike" depart="301.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_160" type="car_compact" depart="301.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_161" type="truck" depart="302.88" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_162" type="truck" depart="304.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_163" type="car_sedan" depart="306.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_164" type="motorcycle" depart="308.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_165" type="car_sedan" depart="310.38" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_166" type="motorcycle" depart="312.25" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_167" type="van" depart="314.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_168" type="car_sedan" depart="316.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_169" type="truck" depart="317.88" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_170" type="car_sedan" depart="319.75" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_171" type="car_compact" depart="321.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_172" type="car_compact" depart="323.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_173" type="car_sedan" depart="325.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="bike_13" type="bike" depart="326.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_174" type="car_sedan" depart="327.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_175" type="car_suv" depart="329.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_176" type="car_sedan" depart="331.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_177" type="car_sedan" depart="332.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_178" type="van" depart="334.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_179" type="car_compact" depart="336.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_180" type="car_sedan" depart="338.50" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_181" type="car_compact" depart="340.38" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_182" type="van" depart="342.25" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_183" type="car_compact" depart="344.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_184" type="car_compact" depart="346.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_185" type="car_compact" depart="347.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_186" type="car_compact" depart="349.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="bike_14" type="bike" depart="351.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_187" type="car_compact" depart="351.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_188" type="motorcycle" depart="353.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_189" type="car_sedan" depart="355.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_190" type="car_compact" depart="357.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_191" type="truck" depart="359.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_192" type="car_sedan" depart="361.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_193" type="car_compact" depart="362.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_194" type="car_compact" depart="364.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_195" type="motorcycle" depart="366.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_196" type="car_compact" depart="368.50" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_197" type="motorcycle" depart="370.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_198" type="car_sedan" depart="372.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_199" type="van" depart="374.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="bike_15" type="bike" depart="376.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_200" type="car_sedan" depart="376.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_201" type="car_compact" depart="377.88" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_202" type="car_sedan" depart="379.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_203" type="car_compact" depart="381.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_204" type="van" depart="383.50" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_205" type="van" depart="385.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_206" type="car_suv" depart="387.25" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_207" type="car_compact" depart="389.12" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_208" type="car_sedan" depart="391.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_209" type="car_compact" depart="392.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_210" type="car_suv" depart="394.75" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_211" type="car_compact" depart="396.62" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_212" type="car_sedan" depart="398.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_213" type="van" depart="400.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="bike_16" type="bike" depart="401.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_214" type="van" depart="402.25" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_215" type="car_suv" depart="404.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_216" type="car_compact" depart="406.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_217" type="motorcycle" depart="407.88" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_218" type="car_sedan" depart="409.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_219" type="car_compact" depart="411.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_220" type="car_sedan" depart="413.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_221" type="car_compact" depart="415.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_222" type="car_sedan" depart="417.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_223" type="car_compact" depart="419.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_224" type="car_sedan" depart="421.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_225" type="motorcycle" depart="422.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_226" type="motorcycle" depart="424.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="bike_17" type="bike" depart="426.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_227" type="car_compact" depart="426.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_228" type="motorcycle" depart="428.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_229" type="car_compact" depart="430.38" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_230" type="car_compact" depart="432.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_231" type="car_sedan" depart="434.12" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_232" type="car_compact" depart="436.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_233" type="car_sedan" depart="437.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_234" type="car_sedan" depart="439.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_235" type="van" depart="441.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_236" type="truck" depart="443.50" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_237" type="car_sedan" depart="445.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_238" type="motorcycle" depart="447.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_239" type="car_sedan" depart="449.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="bike_18" type="bike" depart="451.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_240" type="car_compact" depart="451.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_241" type="car_compact" depart="452.88" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_242" type="car_sedan" depart="454.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_243" type="car_compact" depart="456.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_244" type="car_compact" depart="458.50" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_245" type="car_compact" depart="460.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_246" type="motorcycle" depart="462.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_247" type="car_compact" depart="464.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_248" type="car_sedan" depart="466.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_249" type="car_compact" depart="467.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_250" type="car_compact" depart="469.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_251" type="van" depart="471.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_252" type="car_sedan" depart="473.50" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_253" type="car_suv" depart="475.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="bike_19" type="bike" depart="476.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_254" type="car_sedan" depart="477.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_255" type="car_sedan" depart="479.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_256" type="car_suv" depart="481.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_257" type="van" depart="482.88" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_258" type="car_sedan" depart="484.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_259" type="car_sedan" depart="486.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_260" type="car_sedan" depart="488.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_261" type="bus" depart="490.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_262" type="car_compact" depart="492.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_263" type="car_compact" depart="494.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_264" type="car_compact" depart="496.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_265" type="car_sedan" depart="497.88" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_266" type="car_suv" depart="499.75" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_20" type="bike" depart="501.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_267" type="car_compact" depart="501.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_268" type="motorcycle" depart="503.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_269" type="bus" depart="505.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_270" type="car_suv" depart="507.25" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_271" type="car_compact" depart="509.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_272" type="motorcycle" depart="511.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_273" type="van" depart="512.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_274" type="car_compact" depart="514.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_275" type="car_sedan" depart="516.62" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_276" type="motorcycle" depart="518.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_277" type="van" depart="520.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_278" type="van" depart="522.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_279" type="van" depart="524.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_21" type="bike" depart="526.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_280" type="car_compact" depart="526.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_281" type="car_sedan" depart="527.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_282" type="car_sedan" depart="529.75" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_283" type="car_sedan" depart="531.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_284" type="car_compact" depart="533.50" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_285" type="car_sedan" depart="535.38" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_286" type="truck" depart="537.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_287" type="car_suv" depart="539.12" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_288" type="motorcycle" depart="541.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_289" type="car_compact" depart="542.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_290" type="bus" depart="544.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_291" type="car_sedan" depart="546.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_292" type="car_sedan" depart="548.50" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_293" type="car_sedan" depart="550.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="bike_22" type="bike" depart="551.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_294" type="motorcycle" depart="552.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_295" type="motorcycle" depart="554.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_296" type="car_suv" depart="556.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_297" type="car_sedan" depart="557.88" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_298" type="car_sedan" depart="559.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_299" type="motorcycle" depart="561.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_300" type="motorcycle" depart="563.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_301" type="van" depart="565.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_302" type="car_suv" depart="567.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_303" type="car_compact" depart="569.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_304" type="car_sedan" depart="571.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_305" type="motorcycle" depart="572.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_306" type="bus" depart="574.75" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="bike_23" type="bike" depart="576.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_307" type="car_sedan" depart="576.62" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_308" type="car_compact" depart="578.50" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_309" type="truck" depart="580.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_310" type="car_sedan" depart="582.25" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_311" type="car_compact" depart="584.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_312" type="motorcycle" depart="586.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_313" type="truck" depart="587.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_314" type="car_compact" depart="589.75" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_315" type="car_compact" depart="591.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_316" type="car_compact" depart="593.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_317" type="car_compact" depart="595.38" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_318" type="car_compact" depart="597.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_319" type="car_sedan" depart="599.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="bike_24" type="bike" depart="601.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_320" type="car_suv" depart="601.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_321" type="car_suv" depart="602.88" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_322" type="bus" depart="604.75" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_323" type="car_compact" depart="606.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_324" type="van" depart="608.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_325" type="bus" depart="610.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_326" type="car_suv" depart="612.25" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_327" type="car_compact" depart="614.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_328" type="car_suv" depart="616.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_329" type="car_sedan" depart="617.88" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_330" type="truck" depart="619.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_331" type="car_compact" depart="621.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_332" type="car_compact" depart="623.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_333" type="car_sedan" depart="625.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_25" type="bike" depart="626.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_334" type="car_compact" depart="627.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_335" type="car_compact" depart="629.12" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_336" type="car_compact" depart="631.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_337" type="car_compact" depart="632.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_338" type="truck" depart="634.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_339" type="car_sedan" depart="636.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_340" type="motorcycle" depart="638.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_341" type="motorcycle" depart="640.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_342" type="car_compact" depart="642.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_343" type="bus" depart="644.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_344" type="car_sedan" depart="646.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_345" type="car_compact" depart="647.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_346" type="car_sedan" depart="649.75" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="bike_26" type="bike" depart="651.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_347" type="car_sedan" depart="651.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_348" type="truck" depart="653.50" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_349" type="car_compact" depart="655.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_350" type="car_sedan" depart="657.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_351" type="car_compact" depart="659.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_352" type="car_compact" depart="661.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_353" type="motorcycle" depart="662.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_354" type="motorcycle" depart="664.75" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_355" type="car_suv" depart="666.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_356" type="truck" depart="668.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_357" type="motorcycle" depart="670.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_358" type="car_suv" depart="672.25" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_359" type="car_sedan" depart="674.12" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="bike_27" type="bike" depart="676.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_360" type="car_suv" depart="676.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_361" type="car_compact" depart="677.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_362" type="car_sedan" depart="679.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_363" type="bus" depart="681.62" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_364" type="van" depart="683.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_365" type="car_sedan" depart="685.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_366" type="truck" depart="687.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_367" type="car_compact" depart="689.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_368" type="car_sedan" depart="691.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_369" type="car_compact" depart="692.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_370" type="car_compact" depart="694.75" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_371" type="van" depart="696.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_372" type="truck" depart="698.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_373" type="car_compact" depart="700.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="bike_28" type="bike" depart="701.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_374" type="car_compact" depart="702.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_375" type="car_compact" depart="704.12" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_376" type="motorcycle" depart="706.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_377" type="motorcycle" depart="707.88" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_378" type="car_suv" depart="709.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_379" type="car_suv" depart="711.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_380" type="van" depart="713.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_381" type="car_sedan" depart="715.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_382" type="car_compact" depart="717.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_383" type="van" depart="719.12" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_384" type="truck" depart="721.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_385" type="car_sedan" depart="722.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_386" type="car_sedan" depart="724.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="bike_29" type="bike" depart="726.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_387" type="car_sedan" depart="726.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_388" type="car_sedan" depart="728.50" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_389" type="car_sedan" depart="730.38" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_390" type="car_compact" depart="732.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_391" type="car_sedan" depart="734.12" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_392" type="car_sedan" depart="736.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_393" type="motorcycle" depart="737.88" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_394" type="car_compact" depart="739.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_395" type="car_compact" depart="741.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_396" type="car_compact" depart="743.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_397" type="motorcycle" depart="745.38" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_398" type="motorcycle" depart="747.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_399" type="car_compact" depart="749.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="bike_30" type="bike" depart="751.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_400" type="car_suv" depart="751.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_401" type="car_compact" depart="752.88" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_402" type="car_compact" depart="754.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_403" type="car_compact" depart="756.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_404" type="truck" depart="758.50" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_405" type="car_compact" depart="760.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_406" type="bus" depart="762.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_407" type="car_compact" depart="764.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_408" type="car_compact" depart="766.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_409" type="car_compact" depart="767.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_410" type="motorcycle" depart="769.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_411" type="bus" depart="771.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_412" type="motorcycle" depart="773.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_413" type="car_sedan" depart="775.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_31" type="bike" depart="776.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_414" type="car_suv" depart="777.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_415" type="car_sedan" depart="779.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_416" type="motorcycle" depart="781.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_417" type="bus" depart="782.88" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_418" type="car_suv" depart="784.75" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_419" type="car_sedan" depart="786.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_420" type="motorcycle" depart="788.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_421" type="car_sedan" depart="790.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_422" type="motorcycle" depart="792.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_423" type="car_compact" depart="794.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_424" type="car_compact" depart="796.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_425" type="car_compact" depart="797.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_426" type="van" depart="799.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="bike_32" type="bike" depart="801.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_427" type="car_sedan" depart="801.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_428" type="motorcycle" depart="803.50" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_429" type="car_compact" depart="805.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_430" type="car_compact" depart="807.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_431" type="car_sedan" depart="809.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_432" type="car_suv" depart="811.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_433" type="car_sedan" depart="812.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_434" type="car_sedan" depart="814.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_435" type="car_compact" depart="816.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_436" type="van" depart="818.50" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_437" type="car_suv" depart="820.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_438" type="car_sedan" depart="822.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_439" type="car_sedan" depart="824.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="bike_33" type="bike" depart="826.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_440" type="bus" depart="826.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_441" type="bus" depart="827.88" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_442" type="car_sedan" depart="829.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_443" type="van" depart="831.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_444" type="car_sedan" depart="833.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_445" type="car_compact" depart="835.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_446" type="car_compact" depart="837.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_447" type="truck" depart="839.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_448" type="car_sedan" depart="841.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_449" type="car_suv" depart="842.88" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_450" type="car_sedan" depart="844.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_451" type="truck" depart="846.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_452" type="car_compact" depart="848.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_453" type="car_compact" depart="850.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="bike_34" type="bike" depart="851.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_454" type="car_sedan" depart="852.25" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_455" type="car_suv" depart="854.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_456" type="car_sedan" depart="856.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_457" type="car_suv" depart="857.88" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_458" type="car_compact" depart="859.75" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_459" type="car_sedan" depart="861.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_460" type="car_suv" depart="863.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_461" type="car_suv" depart="865.38" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_462" type="car_compact" depart="867.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_463" type="truck" depart="869.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_464" type="bus" depart="871.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_465" type="car_compact" depart="872.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_466" type="car_compact" depart="874.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_35" type="bike" depart="876.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_467" type="car_suv" depart="876.62" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_468" type="motorcycle" depart="878.50" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_469" type="motorcycle" depart="880.38" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_470" type="truck" depart="882.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_471" type="car_suv" depart="884.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_472" type="motorcycle" depart="886.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_473" type="car_compact" depart="887.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_474" type="car_suv" depart="889.75" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_475" type="bus" depart="891.62" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_476" type="truck" depart="893.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_477" type="motorcycle" depart="895.38" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_478" type="car_sedan" depart="897.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_479" type="car_sedan" depart="899.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="bike_36" type="bike" depart="901.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_480" type="motorcycle" depart="901.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_481" type="car_compact" depart="902.88" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_482" type="car_suv" depart="904.75" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_483" type="car_compact" depart="906.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_484" type="motorcycle" depart="908.50" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_485" type="car_compact" depart="910.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_486" type="truck" depart="912.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_487" type="car_suv" depart="914.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_488" type="bus" depart="916.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_489" type="car_compact" depart="917.88" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_490" type="car_sedan" depart="919.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_491" type="car_sedan" depart="921.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_492" type="car_suv" depart="923.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_493" type="bus" depart="925.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="bike_37" type="bike" depart="926.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_494" type="car_compact" depart="927.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_495" type="car_compact" depart="929.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_496" type="car_compact" depart="931.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_497" type="car_compact" depart="932.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_498" type="car_suv" depart="934.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_499" type="van" depart="936.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_500" type="motorcycle" depart="938.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_501" type="van" depart="940.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_502" type="car_sedan" depart="942.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_503" type="car_suv" depart="944.12" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_504" type="car_compact" depart="946.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_505" type="car_sedan" depart="947.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_506" type="car_suv" depart="949.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_38" type="bike" depart="951.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_507" type="car_compact" depart="951.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_508" type="car_compact" depart="953.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_509" type="car_sedan" depart="955.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_510" type="car_compact" depart="957.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_511" type="car_suv" depart="959.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_512" type="car_sedan" depart="961.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_513" type="van" depart="962.88" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_514" type="car_sedan" depart="964.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_515" type="car_compact" depart="966.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_516" type="car_sedan" depart="968.50" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_517" type="car_suv" depart="970.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_518" type="car_compact" depart="972.25" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_519" type="car_compact" depart="974.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_39" type="bike" depart="976.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_520" type="van" depart="976.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_521" type="car_suv" depart="977.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_522" type="car_compact" depart="979.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_523" type="car_compact" depart="981.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_524" type="motorcycle" depart="983.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_525" type="car_compact" depart="985.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_526" type="car_suv" depart="987.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_527" type="car_compact" depart="989.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_528" type="car_sedan" depart="991.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_529" type="motorcycle" depart="992.88" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_530" type="car_compact" depart="994.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_531" type="car_sedan" depart="996.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_532" type="car_sedan" depart="998.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_533" type="van" depart="1000.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="bike_40" type="bike" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_534" type="car_compact" depart="1002.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_535" type="car_sedan" depart="1004.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_536" type="car_sedan" depart="1006.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_537" type="car_suv" depart="1007.88" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_538" type="truck" depart="1009.75" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_539" type="car_compact" depart="1011.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_540" type="car_sedan" depart="1013.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_541" type="car_sedan" depart="1015.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_542" type="car_sedan" depart="1017.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_543" type="car_compact" depart="1019.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_544" type="car_sedan" depart="1021.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_545" type="car_sedan" depart="1022.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_546" type="car_suv" depart="1024.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="bike_41" type="bike" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_547" type="car_compact" depart="1026.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_548" type="van" depart="1028.50" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_549" type="car_sedan" depart="1030.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_550" type="motorcycle" depart="1032.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_551" type="car_sedan" depart="1034.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_552" type="van" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_553" type="motorcycle" depart="1037.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_554" type="car_sedan" depart="1039.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_555" type="van" depart="1041.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_556" type="car_sedan" depart="1043.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_557" type="car_sedan" depart="1045.38" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_558" type="car_sedan" depart="1047.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_559" type="car_sedan" depart="1049.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_42" type="bike" depart="1051.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_560" type="car_sedan" depart="1051.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_561" type="car_compact" depart="1052.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_562" type="van" depart="1054.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_563" type="motorcycle" depart="1056.62" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_564" type="car_sedan" depart="1058.50" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_565" type="car_sedan" depart="1060.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_566" type="motorcycle" depart="1062.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_567" type="car_sedan" depart="1064.12" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_568" type="car_compact" depart="1066.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_569" type="van" depart="1067.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_570" type="car_sedan" depart="1069.75" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_571" type="bus" depart="1071.62" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_572" type="van" depart="1073.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_573" type="car_compact" depart="1075.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="bike_43" type="bike" depart="1076.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_574" type="car_compact" depart="1077.25" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_575" type="car_sedan" depart="1079.12" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_576" type="van" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_577" type="car_compact" depart="1082.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_578" type="car_compact" depart="1084.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_579" type="car_compact" depart="1086.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_580" type="motorcycle" depart="1088.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_581" type="motorcycle" depart="1090.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_582" type="motorcycle" depart="1092.25" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_583" type="car_suv" depart="1094.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_584" type="motorcycle" depart="1096.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_585" type="motorcycle" depart="1097.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_586" type="motorcycle" depart="1099.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="bike_44" type="bike" depart="1101.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_587" type="van" depart="1101.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_588" type="car_sedan" depart="1103.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_589" type="car_sedan" depart="1105.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_590" type="motorcycle" depart="1107.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_591" type="car_sedan" depart="1109.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_592" type="motorcycle" depart="1111.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_593" type="car_compact" depart="1112.88" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_594" type="bus" depart="1114.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_595" type="car_compact" depart="1116.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_596" type="car_compact" depart="1118.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_597" type="car_compact" depart="1120.38" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_598" type="motorcycle" depart="1122.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_599" type="car_compact" depart="1124.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_45" type="bike" depart="1126.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_600" type="car_compact" depart="1126.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_601" type="car_sedan" depart="1127.88" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_602" type="car_sedan" depart="1129.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_603" type="car_compact" depart="1131.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_604" type="car_suv" depart="1133.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_605" type="car_sedan" depart="1135.38" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_606" type="car_compact" depart="1137.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_607" type="car_sedan" depart="1139.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_608" type="van" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_609" type="motorcycle" depart="1142.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_610" type="van" depart="1144.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_611" type="car_compact" depart="1146.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_612" type="car_suv" depart="1148.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_613" type="car_compact" depart="1150.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="bike_46" type="bike" depart="1151.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_614" type="car_compact" depart="1152.25" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_615" type="bus" depart="1154.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_616" type="car_suv" depart="1156.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_617" type="car_sedan" depart="1157.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_618" type="van" depart="1159.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_619" type="car_suv" depart="1161.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_620" type="truck" depart="1163.50" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_621" type="car_sedan" depart="1165.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_622" type="car_sedan" depart="1167.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_623" type="motorcycle" depart="1169.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_624" type="bus" depart="1171.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_625" type="car_compact" depart="1172.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_626" type="van" depart="1174.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="bike_47" type="bike" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_627" type="car_sedan" depart="1176.62" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_628" type="car_compact" depart="1178.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_629" type="truck" depart="1180.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_630" type="car_suv" depart="1182.25" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_631" type="car_suv" depart="1184.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_632" type="bus" depart="1186.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_633" type="motorcycle" depart="1187.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_634" type="car_compact" depart="1189.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_635" type="car_suv" depart="1191.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_636" type="car_sedan" depart="1193.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_637" type="car_compact" depart="1195.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_638" type="motorcycle" depart="1197.25" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_639" type="car_sedan" depart="1199.12" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="bike_48" type="bike" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_640" type="car_sedan" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_641" type="car_sedan" depart="1202.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_642" type="car_suv" depart="1204.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_643" type="car_suv" depart="1206.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_644" type="car_compact" depart="1208.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_645" type="car_compact" depart="1210.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_646" type="van" depart="1212.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_647" type="car_suv" depart="1214.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_648" type="car_sedan" depart="1216.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_649" type="truck" depart="1217.88" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_650" type="car_sedan" depart="1219.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_651" type="car_compact" depart="1221.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_652" type="car_compact" depart="1223.50" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_653" type="car_compact" depart="1225.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="bike_49" type="bike" depart="1226.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_654" type="car_sedan" depart="1227.25" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_655" type="car_compact" depart="1229.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_656" type="motorcycle" depart="1231.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_657" type="car_sedan" depart="1232.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_658" type="car_sedan" depart="1234.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_659" type="bus" depart="1236.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_660" type="car_compact" depart="1238.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_661" type="truck" depart="1240.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_662" type="bus" depart="1242.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_663" type="motorcycle" depart="1244.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_664" type="car_sedan" depart="1246.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_665" type="truck" depart="1247.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_666" type="car_suv" depart="1249.75" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_50" type="bike" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_667" type="car_compact" depart="1251.62" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_668" type="van" depart="1253.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_669" type="car_sedan" depart="1255.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_670" type="van" depart="1257.25" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_671" type="car_sedan" depart="1259.12" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_672" type="car_compact" depart="1261.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_673" type="car_suv" depart="1262.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_674" type="car_compact" depart="1264.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_675" type="car_suv" depart="1266.62" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_676" type="car_sedan" depart="1268.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_677" type="car_compact" depart="1270.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_678" type="car_compact" depart="1272.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_679" type="van" depart="1274.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_51" type="bike" depart="1276.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_680" type="car_compact" depart="1276.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_681" type="car_sedan" depart="1277.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_682" type="car_sedan" depart="1279.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_683" type="car_sedan" depart="1281.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_684" type="car_compact" depart="1283.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_685" type="van" depart="1285.38" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_686" type="motorcycle" depart="1287.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_687" type="motorcycle" depart="1289.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_688" type="car_sedan" depart="1291.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_689" type="car_sedan" depart="1292.88" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_690" type="car_sedan" depart="1294.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_691" type="car_compact" depart="1296.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_692" type="car_compact" depart="1298.50" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_693" type="car_sedan" depart="1300.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_52" type="bike" depart="1301.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_694" type="car_sedan" depart="1302.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_695" type="car_sedan" depart="1304.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_696" type="van" depart="1306.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_697" type="car_suv" depart="1307.88" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_698" type="car_sedan" depart="1309.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_699" type="car_sedan" depart="1311.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_700" type="motorcycle" depart="1313.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_701" type="car_compact" depart="1315.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_702" type="car_compact" depart="1317.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_703" type="van" depart="1319.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_704" type="car_sedan" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_705" type="car_suv" depart="1322.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_706" type="car_suv" depart="1324.75" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="bike_53" type="bike" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_707" type="car_sedan" depart="1326.62" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_708" type="car_compact" depart="1328.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_709" type="truck" depart="1330.38" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_710" type="car_sedan" depart="1332.25" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_711" type="truck" depart="1334.12" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_712" type="car_compact" depart="1336.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_713" type="car_sedan" depart="1337.88" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_714" type="car_sedan" depart="1339.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_715" type="truck" depart="1341.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_716" type="car_sedan" depart="1343.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_717" type="car_sedan" depart="1345.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_718" type="motorcycle" depart="1347.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_719" type="car_compact" depart="1349.12" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_54" type="bike" depart="1351.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_720" type="car_sedan" depart="1351.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_721" type="van" depart="1352.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_722" type="car_compact" depart="1354.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_723" type="car_sedan" depart="1356.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_724" type="motorcycle" depart="1358.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_725" type="car_compact" depart="1360.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_726" type="car_compact" depart="1362.25" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_727" type="truck" depart="1364.12" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_728" type="motorcycle" depart="1366.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_729" type="car_sedan" depart="1367.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_730" type="car_sedan" depart="1369.75" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_731" type="car_compact" depart="1371.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_732" type="car_compact" depart="1373.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_733" type="car_sedan" depart="1375.38" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="bike_55" type="bike" depart="1376.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_734" type="car_sedan" depart="1377.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_735" type="car_compact" depart="1379.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_736" type="car_suv" depart="1381.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_737" type="car_compact" depart="1382.88" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_738" type="motorcycle" depart="1384.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_739" type="van" depart="1386.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_740" type="car_compact" depart="1388.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_741" type="car_sedan" depart="1390.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_742" type="car_suv" depart="1392.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_743" type="car_sedan" depart="1394.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_744" type="car_sedan" depart="1396.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_745" type="car_compact" depart="1397.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_746" type="car_compact" depart="1399.75" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_56" type="bike" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_747" type="car_compact" depart="1401.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_748" type="car_compact" depart="1403.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_749" type="motorcycle" depart="1405.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_750" type="bus" depart="1407.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_751" type="car_suv" depart="1409.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_752" type="car_compact" depart="1411.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_753" type="van" depart="1412.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_754" type="truck" depart="1414.75" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_755" type="bus" depart="1416.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_756" type="car_sedan" depart="1418.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_757" type="car_sedan" depart="1420.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_758" type="car_sedan" depart="1422.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_759" type="car_sedan" depart="1424.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="bike_57" type="bike" depart="1426.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_760" type="car_sedan" depart="1426.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_761" type="motorcycle" depart="1427.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_762" type="car_compact" depart="1429.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_763" type="truck" depart="1431.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_764" type="car_compact" depart="1433.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_765" type="car_sedan" depart="1435.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_766" type="van" depart="1437.25" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_767" type="car_suv" depart="1439.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_768" type="motorcycle" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_769" type="car_compact" depart="1442.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_770" type="car_suv" depart="1444.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_771" type="car_sedan" depart="1446.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_772" type="car_sedan" depart="1448.50" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_773" type="van" depart="1450.38" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="bike_58" type="bike" depart="1451.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_774" type="car_sedan" depart="1452.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_775" type="bus" depart="1454.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_776" type="van" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_777" type="car_compact" depart="1457.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_778" type="van" depart="1459.75" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_779" type="car_suv" depart="1461.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_780" type="van" depart="1463.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_781" type="car_compact" depart="1465.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_782" type="car_compact" depart="1467.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_783" type="car_compact" depart="1469.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_784" type="car_suv" depart="1471.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_785" type="car_sedan" depart="1472.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_786" type="car_sedan" depart="1474.75" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="bike_59" type="bike" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_787" type="truck" depart="1476.62" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_788" type="car_compact" depart="1478.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_789" type="car_compact" depart="1480.38" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_790" type="car_compact" depart="1482.25" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_791" type="car_compact" depart="1484.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_792" type="van" depart="1486.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_793" type="car_sedan" depart="1487.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_794" type="van" depart="1489.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_795" type="van" depart="1491.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_796" type="motorcycle" depart="1493.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_797" type="van" depart="1495.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_798" type="car_compact" depart="1497.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_799" type="car_compact" depart="1499.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_60" type="bike" depart="1501.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_800" type="car_sedan" depart="1501.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_801" type="car_sedan" depart="1502.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_802" type="car_compact" depart="1504.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_803" type="car_sedan" depart="1506.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_804" type="car_suv" depart="1508.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_805" type="truck" depart="1510.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_806" type="car_sedan" depart="1512.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_807" type="car_compact" depart="1514.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_808" type="car_sedan" depart="1516.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_809" type="car_sedan" depart="1517.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_810" type="car_suv" depart="1519.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_811" type="van" depart="1521.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_812" type="car_compact" depart="1523.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_813" type="truck" depart="1525.38" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="bike_61" type="bike" depart="1526.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_814" type="car_compact" depart="1527.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_815" type="car_compact" depart="1529.12" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_816" type="motorcycle" depart="1531.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_817" type="car_compact" depart="1532.88" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_818" type="car_suv" depart="1534.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_819" type="van" depart="1536.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_820" type="car_compact" depart="1538.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_821" type="car_compact" depart="1540.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_822" type="car_compact" depart="1542.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_823" type="car_sedan" depart="1544.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_824" type="car_suv" depart="1546.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_825" type="car_suv" depart="1547.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_826" type="bus" depart="1549.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="bike_62" type="bike" depart="1551.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_827" type="car_sedan" depart="1551.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_828" type="motorcycle" depart="1553.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_829" type="car_compact" depart="1555.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_830" type="car_suv" depart="1557.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_831" type="van" depart="1559.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_832" type="car_suv" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_833" type="car_sedan" depart="1562.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_834" type="car_suv" depart="1564.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_835" type="car_suv" depart="1566.62" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_836" type="car_compact" depart="1568.50" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_837" type="car_compact" depart="1570.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_838" type="car_suv" depart="1572.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_839" type="car_suv" depart="1574.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_63" type="bike" depart="1576.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_840" type="car_sedan" depart="1576.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_841" type="truck" depart="1577.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_842" type="car_suv" depart="1579.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_843" type="car_sedan" depart="1581.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_844" type="car_suv" depart="1583.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_845" type="car_suv" depart="1585.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_846" type="van" depart="1587.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_847" type="car_sedan" depart="1589.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_848" type="car_compact" depart="1591.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_849" type="car_sedan" depart="1592.88" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_850" type="car_compact" depart="1594.75" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_851" type="car_suv" depart="1596.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_852" type="car_sedan" depart="1598.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_853" type="car_sedan" depart="1600.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="bike_64" type="bike" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_854" type="car_sedan" depart="1602.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_855" type="car_compact" depart="1604.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_856" type="car_suv" depart="1606.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_857" type="motorcycle" depart="1607.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_858" type="car_sedan" depart="1609.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_859" type="car_compact" depart="1611.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_860" type="car_sedan" depart="1613.50" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_861" type="van" depart="1615.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_862" type="car_sedan" depart="1617.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_863" type="car_compact" depart="1619.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_864" type="car_compact" depart="1621.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_865" type="car_suv" depart="1622.88" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_866" type="motorcycle" depart="1624.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="bike_65" type="bike" depart="1626.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_867" type="car_compact" depart="1626.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_868" type="car_sedan" depart="1628.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_869" type="car_suv" depart="1630.38" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_870" type="car_sedan" depart="1632.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_871" type="car_compact" depart="1634.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_872" type="car_suv" depart="1636.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_873" type="car_compact" depart="1637.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_874" type="motorcycle" depart="1639.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_875" type="car_sedan" depart="1641.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_876" type="motorcycle" depart="1643.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_877" type="car_compact" depart="1645.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_878" type="car_sedan" depart="1647.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_879" type="van" depart="1649.12" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="bike_66" type="bike" depart="1651.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_880" type="car_suv" depart="1651.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_881" type="car_suv" depart="1652.88" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_882" type="car_compact" depart="1654.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_883" type="car_sedan" depart="1656.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_884" type="van" depart="1658.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_885" type="car_sedan" depart="1660.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_886" type="car_suv" depart="1662.25" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_887" type="car_compact" depart="1664.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_888" type="car_sedan" depart="1666.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_889" type="van" depart="1667.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_890" type="van" depart="1669.75" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_891" type="car_sedan" depart="1671.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_892" type="car_suv" depart="1673.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_893" type="car_suv" depart="1675.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="bike_67" type="bike" depart="1676.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_894" type="car_sedan" depart="1677.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_895" type="car_sedan" depart="1679.12" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_896" type="car_sedan" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_897" type="car_compact" depart="1682.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_898" type="bus" depart="1684.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_899" type="car_compact" depart="1686.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_900" type="car_sedan" depart="1688.50" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_901" type="car_compact" depart="1690.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_902" type="car_sedan" depart="1692.25" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_903" type="car_compact" depart="1694.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_904" type="car_compact" depart="1696.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_905" type="car_sedan" depart="1697.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_906" type="car_sedan" depart="1699.75" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="bike_68" type="bike" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_907" type="car_sedan" depart="1701.62" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_908" type="motorcycle" depart="1703.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_909" type="car_sedan" depart="1705.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_910" type="car_sedan" depart="1707.25" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_911" type="car_sedan" depart="1709.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_912" type="van" depart="1711.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_913" type="car_sedan" depart="1712.88" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_914" type="car_compact" depart="1714.75" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_915" type="car_compact" depart="1716.62" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_916" type="car_suv" depart="1718.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_917" type="car_compact" depart="1720.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_918" type="bus" depart="1722.25" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_919" type="motorcycle" depart="1724.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_69" type="bike" depart="1726.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_920" type="motorcycle" depart="1726.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_921" type="car_compact" depart="1727.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_922" type="car_compact" depart="1729.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_923" type="car_compact" depart="1731.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_924" type="car_compact" depart="1733.50" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_925" type="van" depart="1735.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_926" type="car_compact" depart="1737.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_927" type="car_compact" depart="1739.12" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_928" type="car_sedan" depart="1741.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_929" type="car_sedan" depart="1742.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_930" type="car_compact" depart="1744.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_931" type="car_suv" depart="1746.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_932" type="truck" depart="1748.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_933" type="motorcycle" depart="1750.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="bike_70" type="bike" depart="1751.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_934" type="car_sedan" depart="1752.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_935" type="bus" depart="1754.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_936" type="car_sedan" depart="1756.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_937" type="car_compact" depart="1757.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_938" type="car_sedan" depart="1759.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_939" type="bus" depart="1761.62" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_940" type="van" depart="1763.50" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_941" type="car_compact" depart="1765.38" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_942" type="car_sedan" depart="1767.25" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_943" type="van" depart="1769.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_944" type="car_compact" depart="1771.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_945" type="truck" depart="1772.88" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_946" type="truck" depart="1774.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="bike_71" type="bike" depart="1776.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_947" type="car_suv" depart="1776.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_948" type="car_compact" depart="1778.50" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_949" type="car_sedan" depart="1780.38" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_950" type="van" depart="1782.25" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_951" type="car_compact" depart="1784.12" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_952" type="motorcycle" depart="1786.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_953" type="car_compact" depart="1787.88" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_954" type="car_suv" depart="1789.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_955" type="car_sedan" depart="1791.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_956" type="car_sedan" depart="1793.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_957" type="car_compact" depart="1795.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_958" type="car_sedan" depart="1797.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_959" type="car_sedan" depart="1799.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_72" type="bike" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_960" type="car_sedan" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_961" type="car_suv" depart="1802.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_962" type="van" depart="1804.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_963" type="car_compact" depart="1806.62" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_964" type="car_sedan" depart="1808.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_965" type="bus" depart="1810.38" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_966" type="car_compact" depart="1812.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_967" type="car_compact" depart="1814.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_968" type="motorcycle" depart="1816.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_969" type="car_compact" depart="1817.88" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_970" type="car_suv" depart="1819.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_971" type="car_suv" depart="1821.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_972" type="truck" depart="1823.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_973" type="car_suv" depart="1825.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="bike_73" type="bike" depart="1826.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_974" type="car_compact" depart="1827.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_975" type="car_compact" depart="1829.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_976" type="motorcycle" depart="1831.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_977" type="car_compact" depart="1832.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_978" type="car_compact" depart="1834.75" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_979" type="car_suv" depart="1836.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_980" type="motorcycle" depart="1838.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_981" type="car_compact" depart="1840.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_982" type="van" depart="1842.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_983" type="car_suv" depart="1844.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_984" type="van" depart="1846.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_985" type="car_compact" depart="1847.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_986" type="car_compact" depart="1849.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="bike_74" type="bike" depart="1851.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_987" type="motorcycle" depart="1851.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_988" type="van" depart="1853.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_989" type="car_suv" depart="1855.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_990" type="car_sedan" depart="1857.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_991" type="car_compact" depart="1859.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_992" type="car_sedan" depart="1861.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_993" type="car_compact" depart="1862.88" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_994" type="car_sedan" depart="1864.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_995" type="car_suv" depart="1866.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_996" type="car_compact" depart="1868.50" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_997" type="van" depart="1870.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_998" type="car_compact" depart="1872.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_999" type="motorcycle" depart="1874.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="bike_75" type="bike" depart="1876.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1000" type="car_sedan" depart="1876.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1001" type="car_sedan" depart="1877.88" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1002" type="van" depart="1879.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1003" type="car_compact" depart="1881.62" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1004" type="motorcycle" depart="1883.50" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1005" type="car_sedan" depart="1885.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1006" type="car_compact" depart="1887.25" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1007" type="van" depart="1889.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1008" type="car_compact" depart="1891.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1009" type="car_sedan" depart="1892.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1010" type="car_compact" depart="1894.75" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1011" type="car_sedan" depart="1896.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1012" type="car_compact" depart="1898.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1013" type="car_compact" depart="1900.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_76" type="bike" depart="1901.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1014" type="car_compact" depart="1902.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1015" type="car_suv" depart="1904.12" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1016" type="van" depart="1906.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1017" type="car_suv" depart="1907.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1018" type="motorcycle" depart="1909.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1019" type="motorcycle" depart="1911.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1020" type="truck" depart="1913.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1021" type="car_compact" depart="1915.38" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1022" type="car_sedan" depart="1917.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1023" type="car_sedan" depart="1919.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1024" type="car_suv" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1025" type="car_compact" depart="1922.88" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1026" type="car_sedan" depart="1924.75" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="bike_77" type="bike" depart="1926.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1027" type="car_compact" depart="1926.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1028" type="car_sedan" depart="1928.50" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1029" type="car_compact" depart="1930.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1030" type="car_suv" depart="1932.25" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1031" type="car_sedan" depart="1934.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1032" type="motorcycle" depart="1936.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_1033" type="car_compact" depart="1937.88" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1034" type="car_compact" depart="1939.75" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1035" type="car_compact" depart="1941.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1036" type="bus" depart="1943.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1037" type="car_suv" depart="1945.38" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1038" type="car_suv" depart="1947.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_1039" type="car_sedan" depart="1949.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="bike_78" type="bike" depart="1951.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1040" type="car_compact" depart="1951.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1041" type="car_sedan" depart="1952.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1042" type="van" depart="1954.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1043" type="car_suv" depart="1956.62" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1044" type="car_suv" depart="1958.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1045" type="car_sedan" depart="1960.38" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1046" type="car_suv" depart="1962.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1047" type="car_suv" depart="1964.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1048" type="car_sedan" depart="1966.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1049" type="car_sedan" depart="1967.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1050" type="car_suv" depart="1969.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1051" type="car_suv" depart="1971.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1052" type="truck" depart="1973.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1053" type="motorcycle" depart="1975.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="bike_79" type="bike" depart="1976.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1054" type="car_compact" depart="1977.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1055" type="truck" depart="1979.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_1056" type="car_suv" depart="1981.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1057" type="car_sedan" depart="1982.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1058" type="car_suv" depart="1984.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1059" type="car_compact" depart="1986.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1060" type="car_sedan" depart="1988.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1061" type="motorcycle" depart="1990.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_1062" type="car_sedan" depart="1992.25" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1063" type="van" depart="1994.12" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1064" type="car_sedan" depart="1996.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1065" type="car_compact" depart="1997.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1066" type="van" depart="1999.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="bike_80" type="bike" depart="2001.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1067" type="car_suv" depart="2001.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1068" type="motorcycle" depart="2003.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1069" type="car_compact" depart="2005.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1070" type="bus" depart="2007.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1071" type="car_sedan" depart="2009.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1072" type="car_compact" depart="2011.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1073" type="car_sedan" depart="2012.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1074" type="car_compact" depart="2014.75" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1075" type="car_sedan" depart="2016.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1076" type="car_sedan" depart="2018.50" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1077" type="car_sedan" depart="2020.38" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1078" type="car_suv" depart="2022.25" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1079" type="car_compact" depart="2024.12" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="bike_81" type="bike" depart="2026.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1080" type="motorcycle" depart="2026.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1081" type="motorcycle" depart="2027.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1082" type="car_sedan" depart="2029.75" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1083" type="car_suv" depart="2031.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1084" type="truck" depart="2033.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1085" type="car_suv" depart="2035.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1086" type="car_sedan" depart="2037.25" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1087" type="car_compact" depart="2039.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1088" type="car_sedan" depart="2041.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1089" type="bus" depart="2042.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1090" type="car_sedan" depart="2044.75" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1091" type="car_sedan" depart="2046.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1092" type="car_sedan" depart="2048.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1093" type="van" depart="2050.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="bike_82" type="bike" depart="2051.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1094" type="car_sedan" depart="2052.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1095" type="motorcycle" depart="2054.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1096" type="motorcycle" depart="2056.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1097" type="bus" depart="2057.88" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1098" type="motorcycle" depart="2059.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1099" type="car_sedan" depart="2061.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1100" type="car_compact" depart="2063.50" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1101" type="car_compact" depart="2065.38" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1102" type="truck" depart="2067.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1103" type="truck" depart="2069.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1104" type="van" depart="2071.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1105" type="car_suv" depart="2072.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1106" type="truck" depart="2074.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_83" type="bike" depart="2076.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1107" type="car_suv" depart="2076.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1108" type="car_compact" depart="2078.50" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1109" type="car_sedan" depart="2080.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1110" type="motorcycle" depart="2082.25" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1111" type="motorcycle" depart="2084.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1112" type="car_suv" depart="2086.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1113" type="car_compact" depart="2087.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1114" type="car_compact" depart="2089.75" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1115" type="car_compact" depart="2091.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1116" type="car_suv" depart="2093.50" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1117" type="van" depart="2095.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1118" type="car_compact" depart="2097.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1119" type="motorcycle" depart="2099.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="bike_84" type="bike" depart="2101.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1120" type="car_compact" depart="2101.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1121" type="car_compact" depart="2102.88" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1122" type="car_sedan" depart="2104.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1123" type="car_compact" depart="2106.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_1124" type="motorcycle" depart="2108.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1125" type="car_compact" depart="2110.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1126" type="motorcycle" depart="2112.25" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1127" type="truck" depart="2114.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1128" type="car_sedan" depart="2116.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1129" type="bus" depart="2117.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1130" type="car_compact" depart="2119.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1131" type="car_suv" depart="2121.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1132" type="car_suv" depart="2123.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1133" type="truck" depart="2125.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="bike_85" type="bike" depart="2126.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1134" type="car_compact" depart="2127.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1135" type="car_compact" depart="2129.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1136" type="van" depart="2131.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1137" type="truck" depart="2132.88" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1138" type="car_sedan" depart="2134.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1139" type="car_compact" depart="2136.62" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1140" type="car_compact" depart="2138.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1141" type="motorcycle" depart="2140.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1142" type="bus" depart="2142.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1143" type="car_compact" depart="2144.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1144" type="car_suv" depart="2146.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1145" type="motorcycle" depart="2147.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1146" type="motorcycle" depart="2149.75" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_86" type="bike" depart="2151.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1147" type="car_compact" depart="2151.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1148" type="car_suv" depart="2153.50" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1149" type="car_sedan" depart="2155.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1150" type="car_sedan" depart="2157.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1151" type="car_sedan" depart="2159.12" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1152" type="car_compact" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1153" type="car_sedan" depart="2162.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1154" type="motorcycle" depart="2164.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1155" type="car_sedan" depart="2166.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1156" type="car_suv" depart="2168.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1157" type="car_compact" depart="2170.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1158" type="car_sedan" depart="2172.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1159" type="car_sedan" depart="2174.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_87" type="bike" depart="2176.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1160" type="bus" depart="2176.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1161" type="car_suv" depart="2177.88" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1162" type="car_compact" depart="2179.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1163" type="car_sedan" depart="2181.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1164" type="car_sedan" depart="2183.50" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1165" type="car_compact" depart="2185.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1166" type="car_suv" depart="2187.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_1167" type="car_suv" depart="2189.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1168" type="car_compact" depart="2191.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1169" type="car_compact" depart="2192.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1170" type="car_sedan" depart="2194.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1171" type="car_suv" depart="2196.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1172" type="car_compact" depart="2198.50" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1173" type="van" depart="2200.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="bike_88" type="bike" depart="2201.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1174" type="bus" depart="2202.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1175" type="car_sedan" depart="2204.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1176" type="car_sedan" depart="2206.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1177" type="car_sedan" depart="2207.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1178" type="car_compact" depart="2209.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1179" type="bus" depart="2211.62" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_1180" type="car_compact" depart="2213.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1181" type="truck" depart="2215.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1182" type="van" depart="2217.25" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1183" type="motorcycle" depart="2219.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1184" type="car_suv" depart="2221.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1185" type="car_sedan" depart="2222.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1186" type="van" depart="2224.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_89" type="bike" depart="2226.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1187" type="car_compact" depart="2226.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1188" type="car_compact" depart="2228.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1189" type="car_sedan" depart="2230.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1190" type="truck" depart="2232.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1191" type="car_suv" depart="2234.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1192" type="motorcycle" depart="2236.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1193" type="car_sedan" depart="2237.88" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1194" type="car_compact" depart="2239.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1195" type="truck" depart="2241.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1196" type="car_compact" depart="2243.50" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1197" type="car_sedan" depart="2245.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1198" type="car_sedan" depart="2247.25" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1199" type="truck" depart="2249.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="bike_90" type="bike" depart="2251.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1200" type="car_sedan" depart="2251.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1201" type="car_suv" depart="2252.88" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1202" type="car_compact" depart="2254.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1203" type="car_suv" depart="2256.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1204" type="car_compact" depart="2258.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1205" type="car_compact" depart="2260.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1206" type="car_compact" depart="2262.25" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1207" type="car_compact" depart="2264.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1208" type="car_sedan" depart="2266.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1209" type="car_suv" depart="2267.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1210" type="van" depart="2269.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1211" type="car_compact" depart="2271.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1212" type="car_suv" depart="2273.50" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1213" type="car_sedan" depart="2275.38" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="bike_91" type="bike" depart="2276.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1214" type="car_sedan" depart="2277.25" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1215" type="car_sedan" depart="2279.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1216" type="car_sedan" depart="2281.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1217" type="car_sedan" depart="2282.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_1218" type="car_compact" depart="2284.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1219" type="car_compact" depart="2286.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1220" type="van" depart="2288.50" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1221" type="car_sedan" depart="2290.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1222" type="car_compact" depart="2292.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1223" type="van" depart="2294.12" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1224" type="motorcycle" depart="2296.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1225" type="car_suv" depart="2297.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1226" type="car_sedan" depart="2299.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="bike_92" type="bike" depart="2301.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1227" type="car_compact" depart="2301.62" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1228" type="car_suv" depart="2303.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1229" type="car_sedan" depart="2305.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1230" type="car_suv" depart="2307.25" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1231" type="car_sedan" depart="2309.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1232" type="van" depart="2311.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1233" type="car_compact" depart="2312.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1234" type="car_sedan" depart="2314.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1235" type="car_compact" depart="2316.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1236" type="motorcycle" depart="2318.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1237" type="car_compact" depart="2320.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1238" type="car_sedan" depart="2322.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1239" type="motorcycle" depart="2324.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="bike_93" type="bike" depart="2326.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1240" type="car_suv" depart="2326.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1241" type="car_compact" depart="2327.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1242" type="car_sedan" depart="2329.75" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1243" type="car_suv" depart="2331.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_1244" type="car_suv" depart="2333.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1245" type="car_compact" depart="2335.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1246" type="car_sedan" depart="2337.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1247" type="car_sedan" depart="2339.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1248" type="car_suv" depart="2341.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1249" type="bus" depart="2342.88" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1250" type="car_suv" depart="2344.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1251" type="bus" depart="2346.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1252" type="car_suv" depart="2348.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1253" type="van" depart="2350.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_94" type="bike" depart="2351.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1254" type="motorcycle" depart="2352.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_1255" type="motorcycle" depart="2354.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_1256" type="car_compact" depart="2356.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1257" type="van" depart="2357.88" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1258" type="car_compact" depart="2359.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1259" type="motorcycle" depart="2361.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1260" type="car_sedan" depart="2363.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1261" type="car_compact" depart="2365.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1262" type="car_compact" depart="2367.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1263" type="car_sedan" depart="2369.12" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1264" type="car_compact" depart="2371.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1265" type="car_sedan" depart="2372.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1266" type="car_sedan" depart="2374.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="bike_95" type="bike" depart="2376.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1267" type="truck" depart="2376.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1268" type="car_suv" depart="2378.50" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1269" type="car_compact" depart="2380.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1270" type="van" depart="2382.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1271" type="car_compact" depart="2384.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1272" type="car_compact" depart="2386.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1273" type="car_sedan" depart="2387.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1274" type="car_sedan" depart="2389.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1275" type="bus" depart="2391.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1276" type="motorcycle" depart="2393.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1277" type="car_sedan" depart="2395.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1278" type="car_suv" depart="2397.25" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_1279" type="car_sedan" depart="2399.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="bike_96" type="bike" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1280" type="motorcycle" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1281" type="car_suv" depart="2402.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1282" type="car_suv" depart="2404.75" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1283" type="car_compact" depart="2406.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_1284" type="car_sedan" depart="2408.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1285" type="car_sedan" depart="2410.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1286" type="motorcycle" depart="2412.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1287" type="car_suv" depart="2414.12" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1288" type="bus" depart="2416.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1289" type="car_compact" depart="2417.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1290" type="car_compact" depart="2419.75" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1291" type="motorcycle" depart="2421.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1292" type="car_suv" depart="2423.50" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1293" type="car_sedan" depart="2425.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="bike_97" type="bike" depart="2426.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1294" type="car_suv" depart="2427.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1295" type="car_sedan" depart="2429.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1296" type="car_suv" depart="2431.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1297" type="car_suv" depart="2432.88" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1298" type="car_sedan" depart="2434.75" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1299" type="car_sedan" depart="2436.62" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1300" type="bus" depart="2438.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1301" type="car_sedan" depart="2440.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1302" type="car_compact" depart="2442.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1303" type="car_compact" depart="2444.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1304" type="car_compact" depart="2446.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1305" type="car_suv" depart="2447.88" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1306" type="car_compact" depart="2449.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="bike_98" type="bike" depart="2451.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1307" type="car_compact" depart="2451.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1308" type="van" depart="2453.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1309" type="car_sedan" depart="2455.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1310" type="car_suv" depart="2457.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1311" type="car_sedan" depart="2459.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1312" type="motorcycle" depart="2461.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1313" type="car_sedan" depart="2462.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1314" type="car_compact" depart="2464.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1315" type="car_compact" depart="2466.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1316" type="car_sedan" depart="2468.50" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1317" type="van" depart="2470.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1318" type="car_sedan" depart="2472.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1319" type="car_suv" depart="2474.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="bike_99" type="bike" depart="2476.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1320" type="truck" depart="2476.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_1321" type="car_sedan" depart="2477.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1322" type="car_compact" depart="2479.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1323" type="car_compact" depart="2481.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1324" type="car_compact" depart="2483.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1325" type="car_suv" depart="2485.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1326" type="car_sedan" depart="2487.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1327" type="bus" depart="2489.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1328" type="motorcycle" depart="2491.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1329" type="van" depart="2492.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1330" type="car_sedan" depart="2494.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1331" type="car_sedan" depart="2496.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1332" type="bus" depart="2498.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1333" type="van" depart="2500.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_100" type="bike" depart="2501.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1334" type="van" depart="2502.25" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1335" type="car_sedan" depart="2504.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_1336" type="car_compact" depart="2506.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1337" type="car_compact" depart="2507.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1338" type="car_suv" depart="2509.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1339" type="motorcycle" depart="2511.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1340" type="car_sedan" depart="2513.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1341" type="car_suv" depart="2515.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1342" type="car_compact" depart="2517.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1343" type="car_compact" depart="2519.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1344" type="car_compact" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1345" type="car_compact" depart="2522.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1346" type="car_sedan" depart="2524.75" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="bike_101" type="bike" depart="2526.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1347" type="car_suv" depart="2526.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1348" type="car_sedan" depart="2528.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1349" type="car_suv" depart="2530.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1350" type="car_sedan" depart="2532.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1351" type="car_sedan" depart="2534.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1352" type="car_suv" depart="2536.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1353" type="car_compact" depart="2537.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1354" type="car_sedan" depart="2539.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1355" type="car_sedan" depart="2541.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1356" type="car_sedan" depart="2543.50" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1357" type="car_suv" depart="2545.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1358" type="car_sedan" depart="2547.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1359" type="car_compact" depart="2549.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_102" type="bike" depart="2551.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1360" type="car_compact" depart="2551.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1361" type="car_compact" depart="2552.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1362" type="car_sedan" depart="2554.75" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1363" type="car_compact" depart="2556.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_1364" type="car_suv" depart="2558.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1365" type="truck" depart="2560.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1366" type="car_compact" depart="2562.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1367" type="car_compact" depart="2564.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1368" type="car_sedan" depart="2566.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1369" type="car_suv" depart="2567.88" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1370" type="car_suv" depart="2569.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1371" type="car_sedan" depart="2571.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_1372" type="car_compact" depart="2573.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1373" type="car_compact" depart="2575.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="bike_103" type="bike" depart="2576.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1374" type="car_compact" depart="2577.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1375" type="car_suv" depart="2579.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1376" type="car_sedan" depart="2581.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1377" type="car_compact" depart="2582.88" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1378" type="car_compact" depart="2584.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1379" type="bus" depart="2586.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1380" type="car_sedan" depart="2588.50" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1381" type="car_compact" depart="2590.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1382" type="car_sedan" depart="2592.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1383" type="car_compact" depart="2594.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1384" type="motorcycle" depart="2596.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1385" type="car_compact" depart="2597.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1386" type="car_suv" depart="2599.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="bike_104" type="bike" depart="2601.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1387" type="car_compact" depart="2601.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1388" type="car_sedan" depart="2603.50" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1389" type="car_compact" depart="2605.38" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1390" type="car_suv" depart="2607.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1391" type="car_sedan" depart="2609.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1392" type="motorcycle" depart="2611.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1393" type="car_sedan" depart="2612.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1394" type="car_compact" depart="2614.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1395" type="car_compact" depart="2616.62" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1396" type="car_compact" depart="2618.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1397" type="car_compact" depart="2620.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1398" type="truck" depart="2622.25" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1399" type="car_compact" depart="2624.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="bike_105" type="bike" depart="2626.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1400" type="car_sedan" depart="2626.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1401" type="car_sedan" depart="2627.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1402" type="van" depart="2629.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1403" type="car_compact" depart="2631.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1404" type="car_compact" depart="2633.50" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1405" type="car_compact" depart="2635.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1406" type="car_compact" depart="2637.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1407" type="bus" depart="2639.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1408" type="car_compact" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1409" type="car_suv" depart="2642.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1410" type="car_sedan" depart="2644.75" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1411" type="car_compact" depart="2646.62" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1412" type="car_sedan" depart="2648.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1413" type="car_suv" depart="2650.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="bike_106" type="bike" depart="2651.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1414" type="car_compact" depart="2652.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1415" type="car_compact" depart="2654.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1416" type="van" depart="2656.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1417" type="motorcycle" depart="2657.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1418" type="motorcycle" depart="2659.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1419" type="car_compact" depart="2661.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1420" type="car_suv" depart="2663.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1421" type="car_compact" depart="2665.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1422" type="car_suv" depart="2667.25" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1423" type="car_suv" depart="2669.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1424" type="van" depart="2671.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1425" type="car_sedan" depart="2672.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1426" type="car_suv" depart="2674.75" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="bike_107" type="bike" depart="2676.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1427" type="car_suv" depart="2676.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1428" type="car_compact" depart="2678.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1429" type="bus" depart="2680.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1430" type="motorcycle" depart="2682.25" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1431" type="car_compact" depart="2684.12" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1432" type="car_suv" depart="2686.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1433" type="motorcycle" depart="2687.88" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1434" type="car_compact" depart="2689.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1435" type="car_suv" depart="2691.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1436" type="motorcycle" depart="2693.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1437" type="car_sedan" depart="2695.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1438" type="car_suv" depart="2697.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1439" type="car_compact" depart="2699.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="bike_108" type="bike" depart="2701.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1440" type="car_sedan" depart="2701.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1441" type="car_compact" depart="2702.88" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1442" type="car_sedan" depart="2704.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1443" type="bus" depart="2706.62" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1444" type="car_suv" depart="2708.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1445" type="car_sedan" depart="2710.38" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1446" type="car_sedan" depart="2712.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1447" type="van" depart="2714.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1448" type="car_compact" depart="2716.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1449" type="bus" depart="2717.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1450" type="car_compact" depart="2719.75" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1451" type="car_sedan" depart="2721.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1452" type="car_suv" depart="2723.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1453" type="car_compact" depart="2725.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_109" type="bike" depart="2726.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1454" type="car_compact" depart="2727.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1455" type="motorcycle" depart="2729.12" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1456" type="car_compact" depart="2731.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_1457" type="car_sedan" depart="2732.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1458" type="van" depart="2734.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1459" type="motorcycle" depart="2736.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1460" type="car_compact" depart="2738.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1461" type="car_suv" depart="2740.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1462" type="van" depart="2742.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1463" type="car_suv" depart="2744.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1464" type="car_sedan" depart="2746.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1465" type="motorcycle" depart="2747.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1466" type="car_sedan" depart="2749.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="bike_110" type="bike" depart="2751.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1467" type="car_compact" depart="2751.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1468" type="car_compact" depart="2753.50" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1469" type="bus" depart="2755.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1470" type="motorcycle" depart="2757.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1471" type="car_compact" depart="2759.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1472" type="car_compact" depart="2761.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1473" type="car_compact" depart="2762.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1474" type="car_sedan" depart="2764.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1475" type="car_compact" depart="2766.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1476" type="van" depart="2768.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1477" type="car_sedan" depart="2770.38" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1478" type="motorcycle" depart="2772.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1479" type="bus" depart="2774.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_111" type="bike" depart="2776.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1480" type="car_compact" depart="2776.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1481" type="car_compact" depart="2777.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1482" type="car_compact" depart="2779.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1483" type="car_sedan" depart="2781.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1484" type="car_sedan" depart="2783.50" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1485" type="car_compact" depart="2785.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1486" type="car_sedan" depart="2787.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1487" type="car_compact" depart="2789.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1488" type="car_compact" depart="2791.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1489" type="bus" depart="2792.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1490" type="car_compact" depart="2794.75" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1491" type="car_sedan" depart="2796.62" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1492" type="car_sedan" depart="2798.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1493" type="car_compact" depart="2800.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="bike_112" type="bike" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1494" type="car_compact" depart="2802.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1495" type="car_compact" depart="2804.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1496" type="car_compact" depart="2806.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1497" type="car_compact" depart="2807.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1498" type="car_sedan" depart="2809.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1499" type="car_sedan" depart="2811.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1500" type="car_compact" depart="2813.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1501" type="car_suv" depart="2815.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1502" type="car_compact" depart="2817.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1503" type="car_suv" depart="2819.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1504" type="car_suv" depart="2821.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1505" type="car_sedan" depart="2822.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1506" type="car_sedan" depart="2824.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="bike_113" type="bike" depart="2826.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1507" type="car_compact" depart="2826.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1508" type="car_suv" depart="2828.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1509" type="car_compact" depart="2830.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1510" type="car_compact" depart="2832.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1511" type="van" depart="2834.12" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1512" type="motorcycle" depart="2836.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1513" type="truck" depart="2837.88" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1514" type="car_compact" depart="2839.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1515" type="car_suv" depart="2841.62" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1516" type="car_compact" depart="2843.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1517" type="car_compact" depart="2845.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1518" type="car_sedan" depart="2847.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1519" type="car_compact" depart="2849.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="bike_114" type="bike" depart="2851.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1520" type="car_suv" depart="2851.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1521" type="motorcycle" depart="2852.88" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1522" type="car_compact" depart="2854.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1523" type="car_suv" depart="2856.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1524" type="car_sedan" depart="2858.50" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1525" type="motorcycle" depart="2860.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1526" type="car_compact" depart="2862.25" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1527" type="car_sedan" depart="2864.12" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1528" type="car_compact" depart="2866.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1529" type="car_compact" depart="2867.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1530" type="car_compact" depart="2869.75" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1531" type="car_compact" depart="2871.62" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1532" type="car_sedan" depart="2873.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1533" type="motorcycle" depart="2875.38" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="bike_115" type="bike" depart="2876.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1534" type="motorcycle" depart="2877.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1535" type="motorcycle" depart="2879.12" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_1536" type="car_compact" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1537" type="car_sedan" depart="2882.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1538" type="car_compact" depart="2884.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1539" type="car_suv" depart="2886.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1540" type="car_compact" depart="2888.50" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1541" type="motorcycle" depart="2890.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1542" type="car_compact" depart="2892.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1543" type="car_compact" depart="2894.12" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1544" type="motorcycle" depart="2896.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_1545" type="car_sedan" depart="2897.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1546" type="van" depart="2899.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_116" type="bike" depart="2901.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1547" type="car_suv" depart="2901.62" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1548" type="car_sedan" depart="2903.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1549" type="car_sedan" depart="2905.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1550" type="car_sedan" depart="2907.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1551" type="car_sedan" depart="2909.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1552" type="car_suv" depart="2911.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1553" type="car_compact" depart="2912.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1554" type="car_sedan" depart="2914.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1555" type="van" depart="2916.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1556" type="truck" depart="2918.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1557" type="car_compact" depart="2920.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1558" type="car_sedan" depart="2922.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1559" type="car_sedan" depart="2924.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="bike_117" type="bike" depart="2926.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1560" type="motorcycle" depart="2926.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1561" type="car_sedan" depart="2927.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1562" type="truck" depart="2929.75" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1563" type="van" depart="2931.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1564" type="car_compact" depart="2933.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1565" type="car_compact" depart="2935.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1566" type="motorcycle" depart="2937.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1567" type="car_compact" depart="2939.12" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1568" type="car_suv" depart="2941.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1569" type="car_sedan" depart="2942.88" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1570" type="van" depart="2944.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1571" type="car_compact" depart="2946.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1572" type="car_sedan" depart="2948.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1573" type="car_sedan" depart="2950.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="bike_118" type="bike" depart="2951.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1574" type="car_sedan" depart="2952.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1575" type="car_sedan" depart="2954.12" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1576" type="car_sedan" depart="2956.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1577" type="car_sedan" depart="2957.88" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1578" type="car_compact" depart="2959.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1579" type="car_sedan" depart="2961.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1580" type="motorcycle" depart="2963.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1581" type="car_compact" depart="2965.38" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1582" type="car_suv" depart="2967.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1583" type="car_suv" depart="2969.12" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1584" type="van" depart="2971.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1585" type="motorcycle" depart="2972.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1586" type="car_compact" depart="2974.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="bike_119" type="bike" depart="2976.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1587" type="car_sedan" depart="2976.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1588" type="car_sedan" depart="2978.50" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1589" type="car_compact" depart="2980.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1590" type="car_sedan" depart="2982.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1591" type="bus" depart="2984.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1592" type="car_suv" depart="2986.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1593" type="car_compact" depart="2987.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1594" type="car_sedan" depart="2989.75" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1595" type="car_compact" depart="2991.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1596" type="car_compact" depart="2993.50" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1597" type="car_sedan" depart="2995.38" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1598" type="car_sedan" depart="2997.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1599" type="car_sedan" depart="2999.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="bike_120" type="bike" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1600" type="car_compact" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1601" type="van" depart="3002.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1602" type="car_compact" depart="3004.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1603" type="car_sedan" depart="3006.62" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1604" type="motorcycle" depart="3008.50" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1605" type="van" depart="3010.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1606" type="car_compact" depart="3012.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1607" type="van" depart="3014.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1608" type="car_suv" depart="3016.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1609" type="car_compact" depart="3017.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1610" type="car_sedan" depart="3019.75" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1611" type="car_suv" depart="3021.62" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1612" type="truck" depart="3023.50" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1613" type="car_sedan" depart="3025.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="bike_121" type="bike" depart="3026.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1614" type="bus" depart="3027.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1615" type="motorcycle" depart="3029.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1616" type="van" depart="3031.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1617" type="car_compact" depart="3032.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1618" type="car_sedan" depart="3034.75" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1619" type="car_compact" depart="3036.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1620" type="car_suv" depart="3038.50" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1621" type="car_suv" depart="3040.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1622" type="car_sedan" depart="3042.25" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1623" type="motorcycle" depart="3044.12" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1624" type="car_sedan" depart="3046.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1625" type="car_compact" depart="3047.88" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1626" type="truck" depart="3049.75" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="bike_122" type="bike" depart="3051.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1627" type="car_suv" depart="3051.62" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1628" type="car_sedan" depart="3053.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1629" type="motorcycle" depart="3055.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1630" type="car_sedan" depart="3057.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1631" type="car_sedan" depart="3059.12" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1632" type="car_suv" depart="3061.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1633" type="car_suv" depart="3062.88" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1634" type="truck" depart="3064.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1635" type="motorcycle" depart="3066.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1636" type="car_suv" depart="3068.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1637" type="car_compact" depart="3070.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_1638" type="car_suv" depart="3072.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1639" type="motorcycle" depart="3074.12" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="bike_123" type="bike" depart="3076.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1640" type="car_sedan" depart="3076.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1641" type="car_suv" depart="3077.88" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1642" type="car_compact" depart="3079.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1643" type="motorcycle" depart="3081.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1644" type="car_suv" depart="3083.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1645" type="car_suv" depart="3085.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1646" type="bus" depart="3087.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1647" type="car_sedan" depart="3089.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1648" type="car_sedan" depart="3091.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_1649" type="car_suv" depart="3092.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1650" type="car_compact" depart="3094.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1651" type="car_sedan" depart="3096.62" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1652" type="car_compact" depart="3098.50" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1653" type="car_suv" depart="3100.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="bike_124" type="bike" depart="3101.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1654" type="car_sedan" depart="3102.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1655" type="car_suv" depart="3104.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1656" type="car_sedan" depart="3106.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1657" type="car_sedan" depart="3107.88" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1658" type="motorcycle" depart="3109.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1659" type="car_sedan" depart="3111.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1660" type="car_sedan" depart="3113.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1661" type="car_sedan" depart="3115.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_1662" type="car_sedan" depart="3117.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1663" type="car_compact" depart="3119.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1664" type="bus" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1665" type="van" depart="3122.88" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1666" type="van" depart="3124.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="bike_125" type="bike" depart="3126.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1667" type="car_sedan" depart="3126.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1668" type="car_sedan" depart="3128.50" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1669" type="car_compact" depart="3130.38" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1670" type="car_compact" depart="3132.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1671" type="bus" depart="3134.12" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1672" type="car_compact" depart="3136.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1673" type="car_compact" depart="3137.88" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1674" type="car_sedan" depart="3139.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1675" type="van" depart="3141.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1676" type="motorcycle" depart="3143.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1677" type="car_sedan" depart="3145.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1678" type="car_compact" depart="3147.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1679" type="car_compact" depart="3149.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="bike_126" type="bike" depart="3151.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1680" type="car_compact" depart="3151.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1681" type="car_sedan" depart="3152.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1682" type="motorcycle" depart="3154.75" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1683" type="car_sedan" depart="3156.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1684" type="car_suv" depart="3158.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1685" type="car_compact" depart="3160.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1686" type="car_sedan" depart="3162.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1687" type="van" depart="3164.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1688" type="bus" depart="3166.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1689" type="bus" depart="3167.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1690" type="car_compact" depart="3169.75" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1691" type="car_suv" depart="3171.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1692" type="car_compact" depart="3173.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1693" type="car_sedan" depart="3175.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="bike_127" type="bike" depart="3176.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1694" type="car_compact" depart="3177.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1695" type="car_compact" depart="3179.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J5_2" />
    </vehicle>
    <vehicle id="veh_1696" type="truck" depart="3181.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1697" type="truck" depart="3182.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1698" type="car_compact" depart="3184.75" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1699" type="motorcycle" depart="3186.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1700" type="car_sedan" depart="3188.50" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1701" type="car_compact" depart="3190.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1702" type="car_compact" depart="3192.25" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1703" type="car_compact" depart="3194.12" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1704" type="car_compact" depart="3196.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1705" type="motorcycle" depart="3197.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1706" type="car_sedan" depart="3199.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="bike_128" type="bike" depart="3201.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1707" type="car_sedan" depart="3201.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1708" type="truck" depart="3203.50" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1709" type="car_compact" depart="3205.38" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </vehicle>
    <vehicle id="veh_1710" type="car_suv" depart="3207.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1711" type="car_compact" depart="3209.12" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1712" type="car_compact" depart="3211.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1713" type="car_suv" depart="3212.88" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1714" type="car_compact" depart="3214.75" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1715" type="car_compact" depart="3216.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1716" type="car_sedan" depart="3218.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1717" type="car_suv" depart="3220.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1718" type="car_sedan" depart="3222.25" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1719" type="motorcycle" depart="3224.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="bike_129" type="bike" depart="3226.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1720" type="car_sedan" depart="3226.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1721" type="car_compact" depart="3227.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1722" type="car_suv" depart="3229.75" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1723" type="car_compact" depart="3231.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1724" type="car_suv" depart="3233.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J5_3" />
    </vehicle>
    <vehicle id="veh_1725" type="car_compact" depart="3235.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1726" type="car_sedan" depart="3237.25" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1727" type="car_suv" depart="3239.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1728" type="car_compact" depart="3241.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1729" type="truck" depart="3242.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1730" type="car_compact" depart="3244.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1731" type="car_sedan" depart="3246.62" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1732" type="car_compact" depart="3248.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1733" type="car_compact" depart="3250.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_130" type="bike" depart="3251.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1734" type="car_compact" depart="3252.25" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1735" type="car_compact" depart="3254.12" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1736" type="motorcycle" depart="3256.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1737" type="car_suv" depart="3257.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1738" type="car_sedan" depart="3259.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1739" type="car_sedan" depart="3261.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1740" type="car_suv" depart="3263.50" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1741" type="car_sedan" depart="3265.38" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1742" type="motorcycle" depart="3267.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1743" type="car_compact" depart="3269.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1744" type="bus" depart="3271.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1745" type="car_compact" depart="3272.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1746" type="car_compact" depart="3274.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="bike_131" type="bike" depart="3276.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1747" type="car_compact" depart="3276.62" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1748" type="motorcycle" depart="3278.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1749" type="car_compact" depart="3280.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1750" type="car_sedan" depart="3282.25" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1751" type="car_compact" depart="3284.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1752" type="van" depart="3286.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1753" type="van" depart="3287.88" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1754" type="car_suv" depart="3289.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1755" type="van" depart="3291.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_1756" type="car_compact" depart="3293.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1757" type="car_sedan" depart="3295.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1758" type="motorcycle" depart="3297.25" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1759" type="car_compact" depart="3299.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_132" type="bike" depart="3301.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1760" type="car_sedan" depart="3301.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1761" type="motorcycle" depart="3302.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </vehicle>
    <vehicle id="veh_1762" type="car_compact" depart="3304.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1763" type="car_sedan" depart="3306.62" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1764" type="car_suv" depart="3308.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1765" type="van" depart="3310.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1766" type="van" depart="3312.25" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1767" type="car_sedan" depart="3314.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1768" type="car_sedan" depart="3316.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_1769" type="car_suv" depart="3317.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1770" type="car_sedan" depart="3319.75" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1771" type="car_compact" depart="3321.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1772" type="car_compact" depart="3323.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1773" type="car_suv" depart="3325.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="bike_133" type="bike" depart="3326.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1774" type="car_suv" depart="3327.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1775" type="car_sedan" depart="3329.12" departLane="best" departSpeed="max">
        <route edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1776" type="car_sedan" depart="3331.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1777" type="car_sedan" depart="3332.88" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1778" type="car_suv" depart="3334.75" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </vehicle>
    <vehicle id="veh_1779" type="car_compact" depart="3336.62" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1780" type="car_compact" depart="3338.50" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1781" type="bus" depart="3340.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1782" type="car_suv" depart="3342.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1783" type="car_compact" depart="3344.12" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_1784" type="car_compact" depart="3346.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1785" type="car_compact" depart="3347.88" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1786" type="car_compact" depart="3349.75" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="bike_134" type="bike" depart="3351.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1787" type="motorcycle" depart="3351.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1788" type="motorcycle" depart="3353.50" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1789" type="car_compact" depart="3355.38" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1790" type="car_suv" depart="3357.25" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1791" type="motorcycle" depart="3359.12" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1792" type="truck" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1793" type="car_sedan" depart="3362.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1794" type="car_sedan" depart="3364.75" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1795" type="car_compact" depart="3366.62" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1796" type="car_sedan" depart="3368.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1797" type="car_compact" depart="3370.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1798" type="car_sedan" depart="3372.25" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1799" type="car_compact" depart="3374.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="bike_135" type="bike" depart="3376.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1800" type="truck" depart="3376.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_1801" type="car_suv" depart="3377.88" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1802" type="car_compact" depart="3379.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1803" type="car_sedan" depart="3381.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1804" type="car_suv" depart="3383.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1805" type="car_suv" depart="3385.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1806" type="car_sedan" depart="3387.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1807" type="car_sedan" depart="3389.12" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1808" type="car_suv" depart="3391.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1809" type="car_sedan" depart="3392.88" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </vehicle>
    <vehicle id="veh_1810" type="car_compact" depart="3394.75" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1811" type="car_sedan" depart="3396.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1812" type="truck" depart="3398.50" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1813" type="car_sedan" depart="3400.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="bike_136" type="bike" depart="3401.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1814" type="car_compact" depart="3402.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1815" type="car_compact" depart="3404.12" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1816" type="car_suv" depart="3406.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1817" type="car_suv" depart="3407.88" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1818" type="car_compact" depart="3409.75" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1819" type="car_sedan" depart="3411.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1820" type="car_sedan" depart="3413.50" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1821" type="car_compact" depart="3415.38" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_1822" type="van" depart="3417.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1823" type="van" depart="3419.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1824" type="van" depart="3421.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </vehicle>
    <vehicle id="veh_1825" type="car_suv" depart="3422.88" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1826" type="car_compact" depart="3424.75" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </vehicle>
    <vehicle id="bike_137" type="bike" depart="3426.00" departLane="best" departSpeed="max">
        <route edges="J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1827" type="car_sedan" depart="3426.62" departLane="best" departSpeed="max">
        <route edges="J5_2_J4_2.L J4_2_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1828" type="car_suv" depart="3428.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1829" type="car_sedan" depart="3430.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_1830" type="car_suv" depart="3432.25" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </vehicle>
    <vehicle id="veh_1831" type="car_suv" depart="3434.12" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1832" type="car_sedan" depart="3436.00" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_1833" type="car_compact" depart="3437.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1834" type="car_compact" depart="3439.75" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1835" type="car_sedan" depart="3441.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1836" type="motorcycle" depart="3443.50" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1837" type="car_compact" depart="3445.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1838" type="car_compact" depart="3447.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1839" type="car_suv" depart="3449.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_138" type="bike" depart="3451.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1840" type="car_compact" depart="3451.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </vehicle>
    <vehicle id="veh_1841" type="car_compact" depart="3452.88" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1842" type="car_sedan" depart="3454.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1843" type="truck" depart="3456.62" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1844" type="car_sedan" depart="3458.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1845" type="car_compact" depart="3460.38" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1846" type="car_sedan" depart="3462.25" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1847" type="car_compact" depart="3464.12" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1848" type="car_sedan" depart="3466.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1849" type="car_compact" depart="3467.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1850" type="car_sedan" depart="3469.75" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1851" type="truck" depart="3471.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1852" type="van" depart="3473.50" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1853" type="car_compact" depart="3475.38" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="bike_139" type="bike" depart="3476.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2" />
    </vehicle>
    <vehicle id="veh_1854" type="car_sedan" depart="3477.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1855" type="car_sedan" depart="3479.12" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1856" type="car_sedan" depart="3481.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1857" type="car_compact" depart="3482.88" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1858" type="truck" depart="3484.75" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1859" type="car_sedan" depart="3486.62" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1860" type="motorcycle" depart="3488.50" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1861" type="car_suv" depart="3490.38" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1862" type="car_suv" depart="3492.25" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </vehicle>
    <vehicle id="veh_1863" type="motorcycle" depart="3494.12" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1864" type="car_suv" depart="3496.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1865" type="van" depart="3497.88" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1866" type="car_sedan" depart="3499.75" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_140" type="bike" depart="3501.00" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1867" type="car_compact" depart="3501.62" departLane="best" departSpeed="max">
        <route edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1868" type="van" depart="3503.50" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1869" type="car_sedan" depart="3505.38" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1870" type="car_compact" depart="3507.25" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1871" type="car_compact" depart="3509.12" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1872" type="car_suv" depart="3511.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2" />
    </vehicle>
    <vehicle id="veh_1873" type="car_sedan" depart="3512.88" departLane="best" departSpeed="max">
        <route edges="J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1874" type="car_sedan" depart="3514.75" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1875" type="car_suv" depart="3516.62" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1876" type="car_compact" depart="3518.50" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1877" type="car_suv" depart="3520.38" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_1878" type="car_sedan" depart="3522.25" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1879" type="bus" depart="3524.12" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="bike_141" type="bike" depart="3526.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1880" type="car_sedan" depart="3526.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1881" type="car_suv" depart="3527.88" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1882" type="car_sedan" depart="3529.75" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </vehicle>
    <vehicle id="veh_1883" type="car_suv" depart="3531.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1884" type="car_compact" depart="3533.50" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1885" type="truck" depart="3535.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1886" type="motorcycle" depart="3537.25" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1887" type="truck" depart="3539.12" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1888" type="car_sedan" depart="3541.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1889" type="car_sedan" depart="3542.88" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_1890" type="car_suv" depart="3544.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </vehicle>
    <vehicle id="veh_1891" type="car_suv" depart="3546.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1892" type="car_compact" depart="3548.50" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1893" type="car_sedan" depart="3550.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </vehicle>
    <vehicle id="bike_142" type="bike" depart="3551.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1894" type="car_sedan" depart="3552.25" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </vehicle>
    <vehicle id="veh_1895" type="car_compact" depart="3554.12" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1896" type="car_sedan" depart="3556.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L" />
    </vehicle>
    <vehicle id="veh_1897" type="car_sedan" depart="3557.88" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_1898" type="car_sedan" depart="3559.75" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1899" type="motorcycle" depart="3561.62" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1900" type="car_suv" depart="3563.50" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1901" type="motorcycle" depart="3565.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_1902" type="car_sedan" depart="3567.25" departLane="best" departSpeed="max">
        <route edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1903" type="car_suv" depart="3569.12" departLane="best" departSpeed="max">
        <route edges="J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1904" type="car_compact" depart="3571.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </vehicle>
    <vehicle id="veh_1905" type="car_compact" depart="3572.88" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_1906" type="car_sedan" depart="3574.75" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </vehicle>
    <vehicle id="bike_143" type="bike" depart="3576.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1907" type="car_compact" depart="3576.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J5_3 J5_3_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1908" type="car_compact" depart="3578.50" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1909" type="bus" depart="3580.38" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1910" type="car_compact" depart="3582.25" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </vehicle>
    <vehicle id="veh_1911" type="motorcycle" depart="3584.12" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1912" type="car_sedan" depart="3586.00" departLane="best" departSpeed="max">
        <route edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1913" type="car_sedan" depart="3587.88" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1914" type="car_suv" depart="3589.75" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </vehicle>
    <vehicle id="veh_1915" type="bus" depart="3591.62" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </vehicle>
    <vehicle id="veh_1916" type="car_sedan" depart="3593.50" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1917" type="car_compact" depart="3595.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_1918" type="motorcycle" depart="3597.25" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1919" type="van" depart="3599.12" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
</routes>
