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
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="init_1" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_10" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="init_100" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="init_101" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="init_102" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="init_103" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="init_104" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="init_105" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="init_106" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="init_107" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="init_108" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="init_109" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="init_11" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="init_110" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="init_111" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="init_112" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="init_113" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="init_114" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="init_115" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="init_12" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="init_13" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="init_14" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="init_15" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="init_16" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="init_17" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="init_18" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="init_19" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_2" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="init_20" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="init_21" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="init_22" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="init_23" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_24" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="init_25" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="init_26" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="init_27" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_28" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="init_29" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="init_3" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="init_30" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="init_31" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="init_32" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="init_33" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="init_34" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="init_35" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="init_36" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_37" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="init_38" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="init_39" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="init_4" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="init_40" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="init_41" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="init_42" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="init_43" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="init_44" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="init_45" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="init_46" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="init_47" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="init_48" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="init_49" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="init_5" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="init_50" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="init_51" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="init_52" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="init_53" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="init_54" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="init_55" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="init_56" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="init_57" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="init_58" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="init_59" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="init_6" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="init_60" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="init_61" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_62" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="init_63" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="init_64" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="init_65" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="init_66" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="init_67" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="init_68" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="init_69" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="init_7" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="init_70" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="init_71" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="init_72" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="init_73" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="init_74" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="init_75" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="init_76" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="init_77" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="init_78" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="init_79" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="init_8" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="init_80" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="init_81" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="init_82" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="init_83" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="init_84" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="init_85" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="init_86" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="init_87" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="init_88" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="init_89" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="init_9" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="init_90" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="init_91" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="init_92" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_93" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="init_94" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="init_95" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="init_96" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="init_97" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="init_98" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="init_99" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="initbike_0" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="initbike_1" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="initbike_2" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="initbike_3" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="initbike_4" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="initbike_5" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="initbike_6" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="initbike_7" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="bike_0" type="bike" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_0" type="bus" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1" type="car_suv" depart="3.76" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_2" type="car_compact" depart="6.52" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_3" type="car_sedan" depart="9.28" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_4" type="car_suv" depart="12.03" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_5" type="car_compact" depart="14.79" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_6" type="van" depart="17.55" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_7" type="car_compact" depart="20.31" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_8" type="car_sedan" depart="23.07" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_9" type="van" depart="25.83" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="bike_1" type="bike" depart="28.59" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_10" type="car_compact" depart="28.59" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_11" type="car_suv" depart="31.34" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_12" type="car_sedan" depart="34.10" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_13" type="car_sedan" depart="36.86" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_14" type="car_sedan" depart="39.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_15" type="car_compact" depart="42.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_16" type="car_compact" depart="45.14" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_17" type="bus" depart="47.90" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_18" type="car_sedan" depart="50.66" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_19" type="car_suv" depart="53.41" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_2" type="bike" depart="56.17" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_20" type="car_compact" depart="56.17" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_21" type="car_sedan" depart="58.93" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_22" type="car_sedan" depart="61.69" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_23" type="car_suv" depart="64.45" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_24" type="motorcycle" depart="67.21" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_25" type="truck" depart="69.97" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_26" type="bus" depart="72.72" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_27" type="car_sedan" depart="75.48" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_28" type="car_sedan" depart="78.24" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_29" type="car_compact" depart="81.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="bike_3" type="bike" depart="83.76" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_30" type="car_compact" depart="83.76" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_31" type="car_sedan" depart="86.52" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_32" type="van" depart="89.28" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_33" type="car_compact" depart="92.03" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_34" type="motorcycle" depart="94.79" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_35" type="car_compact" depart="97.55" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_36" type="car_suv" depart="100.31" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_37" type="car_sedan" depart="103.07" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_38" type="car_compact" depart="105.83" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_39" type="car_compact" depart="108.59" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="bike_4" type="bike" depart="111.34" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_40" type="car_sedan" depart="111.34" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_41" type="motorcycle" depart="114.10" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_42" type="car_compact" depart="116.86" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_43" type="car_compact" depart="119.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_44" type="car_compact" depart="122.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_45" type="car_sedan" depart="125.14" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_46" type="car_compact" depart="127.90" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_47" type="truck" depart="130.66" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_48" type="car_compact" depart="133.41" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_49" type="car_suv" depart="136.17" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="bike_5" type="bike" depart="138.93" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_50" type="car_suv" depart="138.93" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_51" type="car_suv" depart="141.69" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_52" type="car_suv" depart="144.45" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_53" type="motorcycle" depart="147.21" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_54" type="motorcycle" depart="149.97" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_55" type="car_sedan" depart="152.72" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_56" type="car_sedan" depart="155.48" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_57" type="car_suv" depart="158.24" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_58" type="car_compact" depart="161.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_59" type="motorcycle" depart="163.76" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="bike_6" type="bike" depart="166.52" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_60" type="car_compact" depart="166.52" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_61" type="car_suv" depart="169.28" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_62" type="car_compact" depart="172.03" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_63" type="car_compact" depart="174.79" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_64" type="car_compact" depart="177.55" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_65" type="car_sedan" depart="180.31" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_66" type="motorcycle" depart="183.07" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_67" type="car_compact" depart="185.83" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_68" type="car_compact" depart="188.59" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_69" type="motorcycle" depart="191.34" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="bike_7" type="bike" depart="194.10" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_70" type="car_sedan" depart="194.10" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_71" type="car_sedan" depart="196.86" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_72" type="car_compact" depart="199.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_73" type="car_sedan" depart="202.38" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_74" type="car_compact" depart="205.14" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_75" type="car_compact" depart="207.90" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_76" type="car_compact" depart="210.66" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_77" type="car_compact" depart="213.41" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_78" type="car_suv" depart="216.17" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_79" type="car_sedan" depart="218.93" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_8" type="bike" depart="221.69" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_80" type="car_compact" depart="221.69" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_81" type="car_compact" depart="224.45" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_82" type="car_suv" depart="227.21" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_83" type="car_sedan" depart="229.97" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_84" type="car_suv" depart="232.72" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_85" type="car_sedan" depart="235.48" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_86" type="car_sedan" depart="238.24" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_87" type="truck" depart="241.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_88" type="car_suv" depart="243.76" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_89" type="car_sedan" depart="246.52" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="bike_9" type="bike" depart="249.28" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_90" type="car_sedan" depart="249.28" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_91" type="motorcycle" depart="252.03" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_92" type="car_compact" depart="254.79" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_93" type="car_sedan" depart="257.55" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_94" type="car_compact" depart="260.31" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_95" type="bus" depart="263.07" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_96" type="car_suv" depart="265.83" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_97" type="motorcycle" depart="268.59" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_98" type="car_sedan" depart="271.34" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_99" type="car_sedan" depart="274.10" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="bike_10" type="bike" depart="276.86" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_100" type="car_suv" depart="276.86" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_101" type="car_sedan" depart="279.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_102" type="bus" depart="282.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_103" type="car_sedan" depart="285.14" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_104" type="motorcycle" depart="287.90" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_105" type="car_compact" depart="290.66" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_106" type="car_sedan" depart="293.41" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_107" type="car_sedan" depart="296.17" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_108" type="car_suv" depart="298.93" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_109" type="car_compact" depart="301.69" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="bike_11" type="bike" depart="304.45" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_110" type="car_sedan" depart="304.45" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_111" type="car_suv" depart="307.21" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_112" type="van" depart="309.97" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_113" type="car_compact" depart="312.72" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_114" type="car_suv" depart="315.48" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_115" type="car_compact" depart="318.24" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_116" type="car_suv" depart="321.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_117" type="car_compact" depart="323.76" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_118" type="bus" depart="326.52" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_119" type="car_sedan" depart="329.28" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_12" type="bike" depart="332.03" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_120" type="car_sedan" depart="332.03" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_121" type="car_compact" depart="334.79" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_122" type="car_sedan" depart="337.55" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_123" type="car_suv" depart="340.31" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_124" type="motorcycle" depart="343.07" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_125" type="truck" depart="345.83" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_126" type="car_compact" depart="348.59" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_127" type="motorcycle" depart="351.34" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_128" type="car_sedan" depart="354.10" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_129" type="car_suv" depart="356.86" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="bike_13" type="bike" depart="359.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_130" type="car_sedan" depart="359.62" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_131" type="car_suv" depart="362.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_132" type="car_compact" depart="365.14" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_133" type="car_sedan" depart="367.90" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_134" type="car_suv" depart="370.66" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_135" type="car_suv" depart="373.41" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_136" type="car_sedan" depart="376.17" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_137" type="car_compact" depart="378.93" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_138" type="truck" depart="381.69" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_139" type="car_suv" depart="384.45" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_14" type="bike" depart="387.21" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_140" type="truck" depart="387.21" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_141" type="motorcycle" depart="389.97" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_142" type="car_sedan" depart="392.72" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_143" type="car_compact" depart="395.48" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_144" type="motorcycle" depart="398.24" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_145" type="bus" depart="401.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_146" type="car_sedan" depart="403.76" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_147" type="motorcycle" depart="406.52" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_148" type="car_compact" depart="409.28" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_149" type="car_sedan" depart="412.03" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="bike_15" type="bike" depart="414.79" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_150" type="van" depart="414.79" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_151" type="car_sedan" depart="417.55" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_152" type="car_sedan" depart="420.31" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_153" type="car_compact" depart="423.07" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_154" type="car_suv" depart="425.83" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_155" type="motorcycle" depart="428.59" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_156" type="car_compact" depart="431.34" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_157" type="car_sedan" depart="434.10" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_158" type="motorcycle" depart="436.86" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_159" type="car_sedan" depart="439.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="bike_16" type="bike" depart="442.38" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_160" type="car_compact" depart="442.38" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_161" type="truck" depart="445.14" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_162" type="truck" depart="447.90" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_163" type="car_sedan" depart="450.66" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_164" type="motorcycle" depart="453.41" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_165" type="car_sedan" depart="456.17" departLane="best" departSpeed="max">
        <route edges="RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_166" type="motorcycle" depart="458.93" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_167" type="van" depart="461.69" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_168" type="car_sedan" depart="464.45" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_169" type="truck" depart="467.21" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="bike_17" type="bike" depart="469.97" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_170" type="car_sedan" depart="469.97" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_171" type="car_compact" depart="472.72" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_172" type="car_compact" depart="475.48" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_173" type="car_sedan" depart="478.24" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_174" type="car_sedan" depart="481.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_175" type="car_suv" depart="483.76" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_176" type="car_sedan" depart="486.52" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N" />
    </vehicle>
    <vehicle id="veh_177" type="car_sedan" depart="489.28" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_178" type="van" depart="492.03" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_179" type="car_compact" depart="494.79" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="bike_18" type="bike" depart="497.55" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_180" type="car_sedan" depart="497.55" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_181" type="car_compact" depart="500.31" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_182" type="van" depart="503.07" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_183" type="car_compact" depart="505.83" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_184" type="car_compact" depart="508.59" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_185" type="car_compact" depart="511.34" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_186" type="car_compact" depart="514.10" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_187" type="car_compact" depart="516.86" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_188" type="motorcycle" depart="519.62" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_189" type="car_sedan" depart="522.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="bike_19" type="bike" depart="525.14" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_190" type="car_compact" depart="525.14" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_191" type="truck" depart="527.90" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_192" type="car_sedan" depart="530.66" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_193" type="car_compact" depart="533.41" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_194" type="car_compact" depart="536.17" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_195" type="motorcycle" depart="538.93" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_196" type="car_compact" depart="541.69" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_197" type="motorcycle" depart="544.45" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_198" type="car_sedan" depart="547.21" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_199" type="van" depart="549.97" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_20" type="bike" depart="552.72" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_200" type="car_sedan" depart="552.72" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_201" type="car_compact" depart="555.48" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_202" type="car_sedan" depart="558.24" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_203" type="car_compact" depart="561.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_204" type="van" depart="563.76" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_205" type="van" depart="566.52" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_206" type="car_suv" depart="569.28" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_207" type="car_compact" depart="572.03" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_208" type="car_sedan" depart="574.79" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_209" type="car_compact" depart="577.55" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_21" type="bike" depart="580.31" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_210" type="car_suv" depart="580.31" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_211" type="car_compact" depart="583.07" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_212" type="car_sedan" depart="585.83" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_213" type="van" depart="588.59" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_214" type="van" depart="591.34" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_215" type="car_suv" depart="594.10" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_216" type="car_compact" depart="596.86" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_217" type="motorcycle" depart="599.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_218" type="car_sedan" depart="602.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_219" type="car_compact" depart="605.14" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="bike_22" type="bike" depart="607.90" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_220" type="car_sedan" depart="607.90" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_221" type="car_compact" depart="610.66" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_222" type="car_sedan" depart="613.41" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_223" type="car_compact" depart="616.17" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_224" type="car_sedan" depart="618.93" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_225" type="motorcycle" depart="621.69" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_226" type="motorcycle" depart="624.45" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_227" type="car_compact" depart="627.21" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_228" type="motorcycle" depart="629.97" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_229" type="car_compact" depart="632.72" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N" />
    </vehicle>
    <vehicle id="bike_23" type="bike" depart="635.48" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_230" type="car_compact" depart="635.48" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_231" type="car_sedan" depart="638.24" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_232" type="car_compact" depart="641.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_233" type="car_sedan" depart="643.76" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_234" type="car_sedan" depart="646.52" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_235" type="van" depart="649.28" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_236" type="truck" depart="652.03" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_237" type="car_sedan" depart="654.79" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_238" type="motorcycle" depart="657.55" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_239" type="car_sedan" depart="660.31" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="bike_24" type="bike" depart="663.07" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_240" type="car_compact" depart="663.07" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_241" type="car_compact" depart="665.83" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_242" type="car_sedan" depart="668.59" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_243" type="car_compact" depart="671.34" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_244" type="car_compact" depart="674.10" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_245" type="car_compact" depart="676.86" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_246" type="motorcycle" depart="679.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_247" type="car_compact" depart="682.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_248" type="car_sedan" depart="685.14" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_249" type="car_compact" depart="687.90" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_25" type="bike" depart="690.66" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_250" type="car_compact" depart="690.66" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_251" type="van" depart="693.41" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_252" type="car_sedan" depart="696.17" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_253" type="car_suv" depart="698.93" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_254" type="car_sedan" depart="701.69" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_255" type="car_sedan" depart="704.45" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_256" type="car_suv" depart="707.21" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_257" type="van" depart="709.97" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_258" type="car_sedan" depart="712.72" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_259" type="car_sedan" depart="715.48" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="bike_26" type="bike" depart="718.24" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_260" type="car_sedan" depart="718.24" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_261" type="bus" depart="721.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_262" type="car_compact" depart="723.76" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_263" type="car_compact" depart="726.52" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_264" type="car_compact" depart="729.28" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_265" type="car_sedan" depart="732.03" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_266" type="car_suv" depart="734.79" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_267" type="car_compact" depart="737.55" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_268" type="motorcycle" depart="740.31" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_269" type="bus" depart="743.07" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="bike_27" type="bike" depart="745.83" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_270" type="car_suv" depart="745.83" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_271" type="car_compact" depart="748.59" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_272" type="motorcycle" depart="751.34" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_273" type="van" depart="754.10" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_274" type="car_compact" depart="756.86" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_275" type="car_sedan" depart="759.62" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_276" type="motorcycle" depart="762.38" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_277" type="van" depart="765.14" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_278" type="van" depart="767.90" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_279" type="van" depart="770.66" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="bike_28" type="bike" depart="773.41" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_280" type="car_compact" depart="773.41" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_281" type="car_sedan" depart="776.17" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_282" type="car_sedan" depart="778.93" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_283" type="car_sedan" depart="781.69" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_284" type="car_compact" depart="784.45" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_285" type="car_sedan" depart="787.21" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_286" type="truck" depart="789.97" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_287" type="car_suv" depart="792.72" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_288" type="motorcycle" depart="795.48" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_289" type="car_compact" depart="798.24" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="bike_29" type="bike" depart="801.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_290" type="bus" depart="801.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_291" type="car_sedan" depart="803.76" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_292" type="car_sedan" depart="806.52" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_293" type="car_sedan" depart="809.28" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_294" type="motorcycle" depart="812.03" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_295" type="motorcycle" depart="814.79" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_296" type="car_suv" depart="817.55" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_297" type="car_sedan" depart="820.31" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_298" type="car_sedan" depart="823.07" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_299" type="motorcycle" depart="825.83" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_30" type="bike" depart="828.59" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_300" type="motorcycle" depart="828.59" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_301" type="van" depart="831.34" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_302" type="car_suv" depart="834.10" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_303" type="car_compact" depart="836.86" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_304" type="car_sedan" depart="839.62" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_305" type="motorcycle" depart="842.38" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_306" type="bus" depart="845.14" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_307" type="car_sedan" depart="847.90" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_308" type="car_compact" depart="850.66" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_309" type="truck" depart="853.41" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="bike_31" type="bike" depart="856.17" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_310" type="car_sedan" depart="856.17" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_311" type="car_compact" depart="858.93" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_312" type="motorcycle" depart="861.69" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_313" type="truck" depart="864.45" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_314" type="car_compact" depart="867.21" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_315" type="car_compact" depart="869.97" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_316" type="car_compact" depart="872.72" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_317" type="car_compact" depart="875.48" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_318" type="car_compact" depart="878.24" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_319" type="car_sedan" depart="881.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="bike_32" type="bike" depart="883.76" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_320" type="car_suv" depart="883.76" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_321" type="car_suv" depart="886.52" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_322" type="bus" depart="889.28" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_323" type="car_compact" depart="892.03" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_324" type="van" depart="894.79" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_325" type="bus" depart="897.55" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_326" type="car_suv" depart="900.31" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_327" type="car_compact" depart="903.07" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_328" type="car_suv" depart="905.83" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_329" type="car_sedan" depart="908.59" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="bike_33" type="bike" depart="911.34" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_330" type="truck" depart="911.34" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_331" type="car_compact" depart="914.10" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_332" type="car_compact" depart="916.86" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_333" type="car_sedan" depart="919.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_334" type="car_compact" depart="922.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_335" type="car_compact" depart="925.14" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_336" type="car_compact" depart="927.90" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_337" type="car_compact" depart="930.66" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_338" type="truck" depart="933.41" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_339" type="car_sedan" depart="936.17" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="bike_34" type="bike" depart="938.93" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_340" type="motorcycle" depart="938.93" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_341" type="motorcycle" depart="941.69" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_342" type="car_compact" depart="944.45" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_343" type="bus" depart="947.21" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_344" type="car_sedan" depart="949.97" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_345" type="car_compact" depart="952.72" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_346" type="car_sedan" depart="955.48" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_347" type="car_sedan" depart="958.24" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_348" type="truck" depart="961.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_349" type="car_compact" depart="963.76" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="bike_35" type="bike" depart="966.52" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_350" type="car_sedan" depart="966.52" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_351" type="car_compact" depart="969.28" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_352" type="car_compact" depart="972.03" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_353" type="motorcycle" depart="974.79" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_354" type="motorcycle" depart="977.55" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_355" type="car_suv" depart="980.31" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_356" type="truck" depart="983.07" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_357" type="motorcycle" depart="985.83" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_358" type="car_suv" depart="988.59" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_359" type="car_sedan" depart="991.34" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="bike_36" type="bike" depart="994.10" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_360" type="car_suv" depart="994.10" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_361" type="car_compact" depart="996.86" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_362" type="car_sedan" depart="999.62" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_363" type="bus" depart="1002.38" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_364" type="van" depart="1005.14" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_365" type="car_sedan" depart="1007.90" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_366" type="truck" depart="1010.66" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_367" type="car_compact" depart="1013.41" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_368" type="car_sedan" depart="1016.17" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_369" type="car_compact" depart="1018.93" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="bike_37" type="bike" depart="1021.69" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_370" type="car_compact" depart="1021.69" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_371" type="van" depart="1024.45" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_372" type="truck" depart="1027.21" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_373" type="car_compact" depart="1029.97" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_374" type="car_compact" depart="1032.72" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_375" type="car_compact" depart="1035.48" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_376" type="motorcycle" depart="1038.24" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_377" type="motorcycle" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_378" type="car_suv" depart="1043.76" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_379" type="car_suv" depart="1046.52" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="bike_38" type="bike" depart="1049.28" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_380" type="van" depart="1049.28" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_381" type="car_sedan" depart="1052.03" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_382" type="car_compact" depart="1054.79" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_383" type="van" depart="1057.55" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_384" type="truck" depart="1060.31" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_385" type="car_sedan" depart="1063.07" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_386" type="car_sedan" depart="1065.83" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_387" type="car_sedan" depart="1068.59" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_388" type="car_sedan" depart="1071.34" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_389" type="car_sedan" depart="1074.10" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="bike_39" type="bike" depart="1076.86" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_390" type="car_compact" depart="1076.86" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_391" type="car_sedan" depart="1079.62" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_392" type="car_sedan" depart="1082.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_393" type="motorcycle" depart="1085.14" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_394" type="car_compact" depart="1087.90" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_395" type="car_compact" depart="1090.66" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_396" type="car_compact" depart="1093.41" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_397" type="motorcycle" depart="1096.17" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_398" type="motorcycle" depart="1098.93" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_399" type="car_compact" depart="1101.69" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_40" type="bike" depart="1104.45" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_400" type="car_suv" depart="1104.45" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_401" type="car_compact" depart="1107.21" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_402" type="car_compact" depart="1109.97" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_403" type="car_compact" depart="1112.72" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_404" type="truck" depart="1115.48" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_405" type="car_compact" depart="1118.24" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_406" type="bus" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_407" type="car_compact" depart="1123.76" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_408" type="car_compact" depart="1126.52" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_409" type="car_compact" depart="1129.28" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="bike_41" type="bike" depart="1132.03" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_410" type="motorcycle" depart="1132.03" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_411" type="bus" depart="1134.79" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_412" type="motorcycle" depart="1137.55" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_413" type="car_sedan" depart="1140.31" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_414" type="car_suv" depart="1143.07" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_415" type="car_sedan" depart="1145.83" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_416" type="motorcycle" depart="1148.59" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_417" type="bus" depart="1151.34" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_418" type="car_suv" depart="1154.10" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_419" type="car_sedan" depart="1156.86" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="bike_42" type="bike" depart="1159.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_420" type="motorcycle" depart="1159.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_421" type="car_sedan" depart="1162.38" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_422" type="motorcycle" depart="1165.14" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_423" type="car_compact" depart="1167.90" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_424" type="car_compact" depart="1170.66" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_425" type="car_compact" depart="1173.41" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_426" type="van" depart="1176.17" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_427" type="car_sedan" depart="1178.93" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_428" type="motorcycle" depart="1181.69" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_429" type="car_compact" depart="1184.45" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="bike_43" type="bike" depart="1187.21" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_430" type="car_compact" depart="1187.21" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_431" type="car_sedan" depart="1189.97" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_432" type="car_suv" depart="1192.72" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_433" type="car_sedan" depart="1195.48" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_434" type="car_sedan" depart="1198.24" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_435" type="car_compact" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_436" type="van" depart="1203.76" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_437" type="car_suv" depart="1206.52" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_438" type="car_sedan" depart="1209.28" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_439" type="car_sedan" depart="1212.03" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="bike_44" type="bike" depart="1214.79" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_440" type="bus" depart="1214.79" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_441" type="bus" depart="1217.55" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_442" type="car_sedan" depart="1220.31" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_443" type="van" depart="1223.07" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_444" type="car_sedan" depart="1225.83" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_445" type="car_compact" depart="1228.59" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_446" type="car_compact" depart="1231.34" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_447" type="truck" depart="1234.10" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_448" type="car_sedan" depart="1236.86" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_449" type="car_suv" depart="1239.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="bike_45" type="bike" depart="1242.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_450" type="car_sedan" depart="1242.38" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_451" type="truck" depart="1245.14" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_452" type="car_compact" depart="1247.90" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_453" type="car_compact" depart="1250.66" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_454" type="car_sedan" depart="1253.41" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_455" type="car_suv" depart="1256.17" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_456" type="car_sedan" depart="1258.93" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_457" type="car_suv" depart="1261.69" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_458" type="car_compact" depart="1264.45" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_459" type="car_sedan" depart="1267.21" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="bike_46" type="bike" depart="1269.97" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_460" type="car_suv" depart="1269.97" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_461" type="car_suv" depart="1272.72" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_462" type="car_compact" depart="1275.48" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_463" type="truck" depart="1278.24" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_464" type="bus" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_465" type="car_compact" depart="1283.76" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_466" type="car_compact" depart="1286.52" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_467" type="car_suv" depart="1289.28" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_468" type="motorcycle" depart="1292.03" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_469" type="motorcycle" depart="1294.79" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="bike_47" type="bike" depart="1297.55" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_470" type="truck" depart="1297.55" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_471" type="car_suv" depart="1300.31" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_472" type="motorcycle" depart="1303.07" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_473" type="car_compact" depart="1305.83" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_474" type="car_suv" depart="1308.59" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_475" type="bus" depart="1311.34" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_476" type="truck" depart="1314.10" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_477" type="motorcycle" depart="1316.86" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_478" type="car_sedan" depart="1319.62" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_479" type="car_sedan" depart="1322.38" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="bike_48" type="bike" depart="1325.14" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_480" type="motorcycle" depart="1325.14" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_481" type="car_compact" depart="1327.90" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_482" type="car_suv" depart="1330.66" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_483" type="car_compact" depart="1333.41" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_484" type="motorcycle" depart="1336.17" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_485" type="car_compact" depart="1338.93" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_486" type="truck" depart="1341.69" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_487" type="car_suv" depart="1344.45" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_488" type="bus" depart="1347.21" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_489" type="car_compact" depart="1349.97" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="bike_49" type="bike" depart="1352.72" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_490" type="car_sedan" depart="1352.72" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_491" type="car_sedan" depart="1355.48" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_492" type="car_suv" depart="1358.24" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_493" type="bus" depart="1361.00" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_494" type="car_compact" depart="1363.76" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_495" type="car_compact" depart="1366.52" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_496" type="car_compact" depart="1369.28" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_497" type="car_compact" depart="1372.03" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_498" type="car_suv" depart="1374.79" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_499" type="van" depart="1377.55" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_50" type="bike" depart="1380.31" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_500" type="motorcycle" depart="1380.31" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_501" type="van" depart="1383.07" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_502" type="car_sedan" depart="1385.83" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_503" type="car_suv" depart="1388.59" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_504" type="car_compact" depart="1391.34" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_505" type="car_sedan" depart="1394.10" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_506" type="car_suv" depart="1396.86" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_507" type="car_compact" depart="1399.62" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_508" type="car_compact" depart="1402.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_509" type="car_sedan" depart="1405.14" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="bike_51" type="bike" depart="1407.90" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_510" type="car_compact" depart="1407.90" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_511" type="car_suv" depart="1410.66" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_512" type="car_sedan" depart="1413.41" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_513" type="van" depart="1416.17" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_514" type="car_sedan" depart="1418.93" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_515" type="car_compact" depart="1421.69" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_516" type="car_sedan" depart="1424.45" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_517" type="car_suv" depart="1427.21" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_518" type="car_compact" depart="1429.97" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_519" type="car_compact" depart="1432.72" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="bike_52" type="bike" depart="1435.48" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_520" type="van" depart="1435.48" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_521" type="car_suv" depart="1438.24" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_522" type="car_compact" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_523" type="car_compact" depart="1443.76" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_524" type="motorcycle" depart="1446.52" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_525" type="car_compact" depart="1449.28" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_526" type="car_suv" depart="1452.03" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_527" type="car_compact" depart="1454.79" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_528" type="car_sedan" depart="1457.55" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_529" type="motorcycle" depart="1460.31" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="bike_53" type="bike" depart="1463.07" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_530" type="car_compact" depart="1463.07" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_531" type="car_sedan" depart="1465.83" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_532" type="car_sedan" depart="1468.59" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_533" type="van" depart="1471.34" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_534" type="car_compact" depart="1474.10" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_535" type="car_sedan" depart="1476.86" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_536" type="car_sedan" depart="1479.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_537" type="car_suv" depart="1482.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_538" type="truck" depart="1485.14" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_539" type="car_compact" depart="1487.90" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_54" type="bike" depart="1490.66" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_540" type="car_sedan" depart="1490.66" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_541" type="car_sedan" depart="1493.41" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_542" type="car_sedan" depart="1496.17" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_543" type="car_compact" depart="1498.93" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_544" type="car_sedan" depart="1501.69" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_545" type="car_sedan" depart="1504.45" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_546" type="car_suv" depart="1507.21" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_547" type="car_compact" depart="1509.97" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_548" type="van" depart="1512.72" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_549" type="car_sedan" depart="1515.48" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="bike_55" type="bike" depart="1518.24" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_550" type="motorcycle" depart="1518.24" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_551" type="car_sedan" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_552" type="van" depart="1523.76" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_553" type="motorcycle" depart="1526.52" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_554" type="car_sedan" depart="1529.28" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_555" type="van" depart="1532.03" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_556" type="car_sedan" depart="1534.79" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_557" type="car_sedan" depart="1537.55" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_558" type="car_sedan" depart="1540.31" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_559" type="car_sedan" depart="1543.07" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="bike_56" type="bike" depart="1545.83" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_560" type="car_sedan" depart="1545.83" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_561" type="car_compact" depart="1548.59" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_562" type="van" depart="1551.35" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_563" type="motorcycle" depart="1554.10" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_564" type="car_sedan" depart="1556.86" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_565" type="car_sedan" depart="1559.62" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_566" type="motorcycle" depart="1562.38" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_567" type="car_sedan" depart="1565.14" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_568" type="car_compact" depart="1567.90" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_569" type="van" depart="1570.66" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="bike_57" type="bike" depart="1573.41" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_570" type="car_sedan" depart="1573.41" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_571" type="bus" depart="1576.17" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_572" type="van" depart="1578.93" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_573" type="car_compact" depart="1581.69" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_574" type="car_compact" depart="1584.45" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_575" type="car_sedan" depart="1587.21" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_576" type="van" depart="1589.97" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_577" type="car_compact" depart="1592.72" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_578" type="car_compact" depart="1595.48" departLane="best" departSpeed="max">
        <route edges="RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_579" type="car_compact" depart="1598.24" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="bike_58" type="bike" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_580" type="motorcycle" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_581" type="motorcycle" depart="1603.76" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_582" type="motorcycle" depart="1606.52" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_583" type="car_suv" depart="1609.28" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_584" type="motorcycle" depart="1612.03" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_585" type="motorcycle" depart="1614.79" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_586" type="motorcycle" depart="1617.55" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_587" type="van" depart="1620.31" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_588" type="car_sedan" depart="1623.07" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_589" type="car_sedan" depart="1625.83" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="bike_59" type="bike" depart="1628.59" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_590" type="motorcycle" depart="1628.59" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_591" type="car_sedan" depart="1631.35" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_592" type="motorcycle" depart="1634.10" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_593" type="car_compact" depart="1636.86" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_594" type="bus" depart="1639.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_595" type="car_compact" depart="1642.38" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_596" type="car_compact" depart="1645.14" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_597" type="car_compact" depart="1647.90" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_598" type="motorcycle" depart="1650.66" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_599" type="car_compact" depart="1653.41" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_60" type="bike" depart="1656.17" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_600" type="car_compact" depart="1656.17" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_601" type="car_sedan" depart="1658.93" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_602" type="car_sedan" depart="1661.69" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_603" type="car_compact" depart="1664.45" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_604" type="car_suv" depart="1667.21" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_605" type="car_sedan" depart="1669.97" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_606" type="car_compact" depart="1672.72" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_607" type="car_sedan" depart="1675.48" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_608" type="van" depart="1678.24" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_609" type="motorcycle" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="bike_61" type="bike" depart="1683.76" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_610" type="van" depart="1683.76" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_611" type="car_compact" depart="1686.52" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_612" type="car_suv" depart="1689.28" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_613" type="car_compact" depart="1692.03" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_614" type="car_compact" depart="1694.79" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_615" type="bus" depart="1697.55" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_616" type="car_suv" depart="1700.31" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_617" type="car_sedan" depart="1703.07" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_618" type="van" depart="1705.83" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_619" type="car_suv" depart="1708.59" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="bike_62" type="bike" depart="1711.34" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_620" type="truck" depart="1711.35" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_621" type="car_sedan" depart="1714.10" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_622" type="car_sedan" depart="1716.86" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_623" type="motorcycle" depart="1719.62" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_624" type="bus" depart="1722.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_625" type="car_compact" depart="1725.14" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_626" type="van" depart="1727.90" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_627" type="car_sedan" depart="1730.66" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_628" type="car_compact" depart="1733.41" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_629" type="truck" depart="1736.17" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="bike_63" type="bike" depart="1738.93" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_630" type="car_suv" depart="1738.93" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_631" type="car_suv" depart="1741.69" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_632" type="bus" depart="1744.45" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_633" type="motorcycle" depart="1747.21" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_634" type="car_compact" depart="1749.97" departLane="best" departSpeed="max">
        <route edges="RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_635" type="car_suv" depart="1752.72" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_636" type="car_sedan" depart="1755.48" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_637" type="car_compact" depart="1758.24" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_638" type="motorcycle" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_639" type="car_sedan" depart="1763.76" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="bike_64" type="bike" depart="1766.52" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_640" type="car_sedan" depart="1766.52" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_641" type="car_sedan" depart="1769.28" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_642" type="car_suv" depart="1772.03" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_643" type="car_suv" depart="1774.79" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_644" type="car_compact" depart="1777.55" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_645" type="car_compact" depart="1780.31" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_646" type="van" depart="1783.07" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_647" type="car_suv" depart="1785.83" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_648" type="car_sedan" depart="1788.59" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_649" type="truck" depart="1791.35" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="bike_65" type="bike" depart="1794.10" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_650" type="car_sedan" depart="1794.10" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_651" type="car_compact" depart="1796.86" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_652" type="car_compact" depart="1799.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_653" type="car_compact" depart="1802.38" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_654" type="car_sedan" depart="1805.14" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_655" type="car_compact" depart="1807.90" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_656" type="motorcycle" depart="1810.66" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_657" type="car_sedan" depart="1813.41" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_658" type="car_sedan" depart="1816.17" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_659" type="bus" depart="1818.93" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="bike_66" type="bike" depart="1821.69" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_660" type="car_compact" depart="1821.69" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_661" type="truck" depart="1824.45" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_662" type="bus" depart="1827.21" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_663" type="motorcycle" depart="1829.97" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_664" type="car_sedan" depart="1832.72" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_665" type="truck" depart="1835.48" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_666" type="car_suv" depart="1838.24" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_667" type="car_compact" depart="1841.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_668" type="van" depart="1843.76" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_669" type="car_sedan" depart="1846.52" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="bike_67" type="bike" depart="1849.28" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_670" type="van" depart="1849.28" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_671" type="car_sedan" depart="1852.03" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_672" type="car_compact" depart="1854.79" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_673" type="car_suv" depart="1857.55" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_674" type="car_compact" depart="1860.31" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_675" type="car_suv" depart="1863.07" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_676" type="car_sedan" depart="1865.83" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_677" type="car_compact" depart="1868.59" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_678" type="car_compact" depart="1871.35" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_679" type="van" depart="1874.10" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_68" type="bike" depart="1876.86" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_680" type="car_compact" depart="1876.86" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_681" type="car_sedan" depart="1879.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_682" type="car_sedan" depart="1882.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_683" type="car_sedan" depart="1885.14" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_684" type="car_compact" depart="1887.90" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_685" type="van" depart="1890.66" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_686" type="motorcycle" depart="1893.41" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_687" type="motorcycle" depart="1896.17" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_688" type="car_sedan" depart="1898.93" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_689" type="car_sedan" depart="1901.69" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_69" type="bike" depart="1904.45" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_690" type="car_sedan" depart="1904.45" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_691" type="car_compact" depart="1907.21" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_692" type="car_compact" depart="1909.97" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_693" type="car_sedan" depart="1912.72" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_694" type="car_sedan" depart="1915.48" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_695" type="car_sedan" depart="1918.24" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_696" type="van" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_697" type="car_suv" depart="1923.76" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_698" type="car_sedan" depart="1926.52" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_699" type="car_sedan" depart="1929.28" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_70" type="bike" depart="1932.03" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_700" type="motorcycle" depart="1932.03" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_701" type="car_compact" depart="1934.79" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_702" type="car_compact" depart="1937.55" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_703" type="van" depart="1940.31" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_704" type="car_sedan" depart="1943.07" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_705" type="car_suv" depart="1945.83" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_706" type="car_suv" depart="1948.59" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_707" type="car_sedan" depart="1951.35" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_708" type="car_compact" depart="1954.10" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_709" type="truck" depart="1956.86" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="bike_71" type="bike" depart="1959.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_710" type="car_sedan" depart="1959.62" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_711" type="truck" depart="1962.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_712" type="car_compact" depart="1965.14" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_713" type="car_sedan" depart="1967.90" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_714" type="car_sedan" depart="1970.66" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_715" type="truck" depart="1973.41" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_716" type="car_sedan" depart="1976.17" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_717" type="car_sedan" depart="1978.93" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_718" type="motorcycle" depart="1981.69" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_719" type="car_compact" depart="1984.45" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="bike_72" type="bike" depart="1987.21" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_720" type="car_sedan" depart="1987.21" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_721" type="van" depart="1989.97" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_722" type="car_compact" depart="1992.72" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_723" type="car_sedan" depart="1995.48" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_724" type="motorcycle" depart="1998.24" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_725" type="car_compact" depart="2001.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_726" type="car_compact" depart="2003.76" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_727" type="truck" depart="2006.52" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_728" type="motorcycle" depart="2009.28" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_729" type="car_sedan" depart="2012.03" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="bike_73" type="bike" depart="2014.79" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_730" type="car_sedan" depart="2014.79" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_731" type="car_compact" depart="2017.55" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_732" type="car_compact" depart="2020.31" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_733" type="car_sedan" depart="2023.07" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_734" type="car_sedan" depart="2025.83" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_735" type="car_compact" depart="2028.59" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_736" type="car_suv" depart="2031.35" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_737" type="car_compact" depart="2034.10" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_738" type="motorcycle" depart="2036.86" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_739" type="van" depart="2039.62" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="bike_74" type="bike" depart="2042.38" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_740" type="car_compact" depart="2042.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_741" type="car_sedan" depart="2045.14" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_742" type="car_suv" depart="2047.90" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_743" type="car_sedan" depart="2050.66" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_744" type="car_sedan" depart="2053.41" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_745" type="car_compact" depart="2056.17" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_746" type="car_compact" depart="2058.93" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_747" type="car_compact" depart="2061.69" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_748" type="car_compact" depart="2064.45" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_749" type="motorcycle" depart="2067.21" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="bike_75" type="bike" depart="2069.97" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_750" type="bus" depart="2069.97" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_751" type="car_suv" depart="2072.72" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_752" type="car_compact" depart="2075.48" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_753" type="van" depart="2078.24" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_754" type="truck" depart="2081.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_755" type="bus" depart="2083.76" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_756" type="car_sedan" depart="2086.52" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_757" type="car_sedan" depart="2089.28" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_758" type="car_sedan" depart="2092.03" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_759" type="car_sedan" depart="2094.79" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_76" type="bike" depart="2097.55" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_760" type="car_sedan" depart="2097.55" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_761" type="motorcycle" depart="2100.31" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_762" type="car_compact" depart="2103.07" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_763" type="truck" depart="2105.83" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_764" type="car_compact" depart="2108.59" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_765" type="car_sedan" depart="2111.35" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_766" type="van" depart="2114.10" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_767" type="car_suv" depart="2116.86" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_768" type="motorcycle" depart="2119.62" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_769" type="car_compact" depart="2122.38" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="bike_77" type="bike" depart="2125.14" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_770" type="car_suv" depart="2125.14" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_771" type="car_sedan" depart="2127.90" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_772" type="car_sedan" depart="2130.66" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_773" type="van" depart="2133.41" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_774" type="car_sedan" depart="2136.17" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_775" type="bus" depart="2138.93" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_776" type="van" depart="2141.69" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_777" type="car_compact" depart="2144.45" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_778" type="van" depart="2147.21" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_779" type="car_suv" depart="2149.97" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="bike_78" type="bike" depart="2152.72" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_780" type="van" depart="2152.72" departLane="best" departSpeed="max">
        <route edges="RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_781" type="car_compact" depart="2155.48" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_782" type="car_compact" depart="2158.24" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_783" type="car_compact" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_784" type="car_suv" depart="2163.76" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_785" type="car_sedan" depart="2166.52" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_786" type="car_sedan" depart="2169.28" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_787" type="truck" depart="2172.03" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_788" type="car_compact" depart="2174.79" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_789" type="car_compact" depart="2177.55" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="bike_79" type="bike" depart="2180.31" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_790" type="car_compact" depart="2180.31" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_791" type="car_compact" depart="2183.07" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_792" type="van" depart="2185.83" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_793" type="car_sedan" depart="2188.59" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_794" type="van" depart="2191.35" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_795" type="van" depart="2194.10" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_796" type="motorcycle" depart="2196.86" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_797" type="van" depart="2199.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_798" type="car_compact" depart="2202.38" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_799" type="car_compact" depart="2205.14" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="bike_80" type="bike" depart="2207.90" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_800" type="car_sedan" depart="2207.90" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_801" type="car_sedan" depart="2210.66" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_802" type="car_compact" depart="2213.41" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_803" type="car_sedan" depart="2216.17" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_804" type="car_suv" depart="2218.93" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_805" type="truck" depart="2221.69" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_806" type="car_sedan" depart="2224.45" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_807" type="car_compact" depart="2227.21" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_808" type="car_sedan" depart="2229.97" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_809" type="car_sedan" depart="2232.72" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="bike_81" type="bike" depart="2235.48" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_810" type="car_suv" depart="2235.48" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_811" type="van" depart="2238.24" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_812" type="car_compact" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_813" type="truck" depart="2243.76" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_814" type="car_compact" depart="2246.52" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_815" type="car_compact" depart="2249.28" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_816" type="motorcycle" depart="2252.03" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_817" type="car_compact" depart="2254.79" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_818" type="car_suv" depart="2257.55" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_819" type="van" depart="2260.31" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="bike_82" type="bike" depart="2263.07" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_820" type="car_compact" depart="2263.07" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_821" type="car_compact" depart="2265.83" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_822" type="car_compact" depart="2268.59" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_823" type="car_sedan" depart="2271.35" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_824" type="car_suv" depart="2274.10" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_825" type="car_suv" depart="2276.86" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_826" type="bus" depart="2279.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_827" type="car_sedan" depart="2282.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_828" type="motorcycle" depart="2285.14" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_829" type="car_compact" depart="2287.90" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="bike_83" type="bike" depart="2290.66" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_830" type="car_suv" depart="2290.66" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_831" type="van" depart="2293.41" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_832" type="car_suv" depart="2296.17" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_833" type="car_sedan" depart="2298.93" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_834" type="car_suv" depart="2301.69" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_835" type="car_suv" depart="2304.45" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_836" type="car_compact" depart="2307.21" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_837" type="car_compact" depart="2309.97" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_838" type="car_suv" depart="2312.72" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_839" type="car_suv" depart="2315.48" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="bike_84" type="bike" depart="2318.24" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_840" type="car_sedan" depart="2318.24" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_841" type="truck" depart="2321.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_842" type="car_suv" depart="2323.76" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_843" type="car_sedan" depart="2326.52" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_844" type="car_suv" depart="2329.28" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_845" type="car_suv" depart="2332.03" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_846" type="van" depart="2334.79" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_847" type="car_sedan" depart="2337.55" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_848" type="car_compact" depart="2340.31" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_849" type="car_sedan" depart="2343.07" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="bike_85" type="bike" depart="2345.83" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_850" type="car_compact" depart="2345.83" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_851" type="car_suv" depart="2348.59" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_852" type="car_sedan" depart="2351.35" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_853" type="car_sedan" depart="2354.10" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_854" type="car_sedan" depart="2356.86" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_855" type="car_compact" depart="2359.62" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_856" type="car_suv" depart="2362.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_857" type="motorcycle" depart="2365.14" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_858" type="car_sedan" depart="2367.90" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_859" type="car_compact" depart="2370.66" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_86" type="bike" depart="2373.41" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_860" type="car_sedan" depart="2373.41" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_861" type="van" depart="2376.17" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_862" type="car_sedan" depart="2378.93" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_863" type="car_compact" depart="2381.69" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_864" type="car_compact" depart="2384.45" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_865" type="car_suv" depart="2387.21" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_866" type="motorcycle" depart="2389.97" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_867" type="car_compact" depart="2392.72" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_868" type="car_sedan" depart="2395.48" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_869" type="car_suv" depart="2398.24" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="bike_87" type="bike" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_870" type="car_sedan" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_871" type="car_compact" depart="2403.76" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_872" type="car_suv" depart="2406.52" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_873" type="car_compact" depart="2409.28" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_874" type="motorcycle" depart="2412.03" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_875" type="car_sedan" depart="2414.79" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_876" type="motorcycle" depart="2417.55" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_877" type="car_compact" depart="2420.31" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_878" type="car_sedan" depart="2423.07" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_879" type="van" depart="2425.83" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="bike_88" type="bike" depart="2428.59" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_880" type="car_suv" depart="2428.59" departLane="best" departSpeed="max">
        <route edges="RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_881" type="car_suv" depart="2431.35" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_882" type="car_compact" depart="2434.10" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_883" type="car_sedan" depart="2436.86" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_884" type="van" depart="2439.62" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_885" type="car_sedan" depart="2442.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_886" type="car_suv" depart="2445.14" departLane="best" departSpeed="max">
        <route edges="RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_887" type="car_compact" depart="2447.90" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_888" type="car_sedan" depart="2450.66" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_889" type="van" depart="2453.41" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="bike_89" type="bike" depart="2456.17" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_890" type="van" depart="2456.17" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_891" type="car_sedan" depart="2458.93" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_892" type="car_suv" depart="2461.69" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_893" type="car_suv" depart="2464.45" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_894" type="car_sedan" depart="2467.21" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_895" type="car_sedan" depart="2469.97" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_896" type="car_sedan" depart="2472.72" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_897" type="car_compact" depart="2475.48" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_898" type="bus" depart="2478.24" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_899" type="car_compact" depart="2481.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="bike_90" type="bike" depart="2483.76" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_900" type="car_sedan" depart="2483.76" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_901" type="car_compact" depart="2486.52" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_902" type="car_sedan" depart="2489.28" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_903" type="car_compact" depart="2492.03" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_904" type="car_compact" depart="2494.79" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_905" type="car_sedan" depart="2497.55" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_906" type="car_sedan" depart="2500.31" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_907" type="car_sedan" depart="2503.07" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_908" type="motorcycle" depart="2505.83" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_909" type="car_sedan" depart="2508.59" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="bike_91" type="bike" depart="2511.34" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_910" type="car_sedan" depart="2511.35" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_911" type="car_sedan" depart="2514.10" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_912" type="van" depart="2516.86" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_913" type="car_sedan" depart="2519.62" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_914" type="car_compact" depart="2522.38" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_915" type="car_compact" depart="2525.14" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_916" type="car_suv" depart="2527.90" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_917" type="car_compact" depart="2530.66" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_918" type="bus" depart="2533.41" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_919" type="motorcycle" depart="2536.17" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="bike_92" type="bike" depart="2538.93" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_920" type="motorcycle" depart="2538.93" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_921" type="car_compact" depart="2541.69" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_922" type="car_compact" depart="2544.45" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_923" type="car_compact" depart="2547.21" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_924" type="car_compact" depart="2549.97" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_925" type="van" depart="2552.72" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_926" type="car_compact" depart="2555.48" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_927" type="car_compact" depart="2558.24" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_928" type="car_sedan" depart="2561.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_929" type="car_sedan" depart="2563.76" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="bike_93" type="bike" depart="2566.52" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_930" type="car_compact" depart="2566.52" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_931" type="car_suv" depart="2569.28" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_932" type="truck" depart="2572.03" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_933" type="motorcycle" depart="2574.79" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_934" type="car_sedan" depart="2577.55" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_935" type="bus" depart="2580.31" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_936" type="car_sedan" depart="2583.07" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_937" type="car_compact" depart="2585.83" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_938" type="car_sedan" depart="2588.59" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_939" type="bus" depart="2591.35" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="bike_94" type="bike" depart="2594.10" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_940" type="van" depart="2594.10" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_941" type="car_compact" depart="2596.86" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_942" type="car_sedan" depart="2599.62" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_943" type="van" depart="2602.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_944" type="car_compact" depart="2605.14" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_945" type="truck" depart="2607.90" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_946" type="truck" depart="2610.66" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_947" type="car_suv" depart="2613.41" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_948" type="car_compact" depart="2616.17" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_949" type="car_sedan" depart="2618.93" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="bike_95" type="bike" depart="2621.69" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_950" type="van" depart="2621.69" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_951" type="car_compact" depart="2624.45" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_952" type="motorcycle" depart="2627.21" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_953" type="car_compact" depart="2629.97" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_954" type="car_suv" depart="2632.72" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_955" type="car_sedan" depart="2635.48" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_956" type="car_sedan" depart="2638.24" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_957" type="car_compact" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_958" type="car_sedan" depart="2643.76" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_959" type="car_sedan" depart="2646.52" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="bike_96" type="bike" depart="2649.28" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_960" type="car_sedan" depart="2649.28" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_961" type="car_suv" depart="2652.03" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_962" type="van" depart="2654.79" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_963" type="car_compact" depart="2657.55" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_964" type="car_sedan" depart="2660.31" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_965" type="bus" depart="2663.07" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_966" type="car_compact" depart="2665.83" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_967" type="car_compact" depart="2668.59" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_968" type="motorcycle" depart="2671.35" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_969" type="car_compact" depart="2674.10" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="bike_97" type="bike" depart="2676.86" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_970" type="car_suv" depart="2676.86" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_971" type="car_suv" depart="2679.62" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_972" type="truck" depart="2682.38" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_973" type="car_suv" depart="2685.14" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_974" type="car_compact" depart="2687.90" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_975" type="car_compact" depart="2690.66" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_976" type="motorcycle" depart="2693.41" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_977" type="car_compact" depart="2696.17" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_978" type="car_compact" depart="2698.93" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_979" type="car_suv" depart="2701.69" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="bike_98" type="bike" depart="2704.45" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_980" type="motorcycle" depart="2704.45" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_981" type="car_compact" depart="2707.21" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_982" type="van" depart="2709.97" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_983" type="car_suv" depart="2712.72" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_984" type="van" depart="2715.48" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_985" type="car_compact" depart="2718.24" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_986" type="car_compact" depart="2721.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_987" type="motorcycle" depart="2723.76" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_988" type="van" depart="2726.52" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_989" type="car_suv" depart="2729.28" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_99" type="bike" depart="2732.03" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_990" type="car_sedan" depart="2732.03" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_991" type="car_compact" depart="2734.79" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_992" type="car_sedan" depart="2737.55" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_993" type="car_compact" depart="2740.31" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_994" type="car_sedan" depart="2743.07" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_995" type="car_suv" depart="2745.83" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_996" type="car_compact" depart="2748.59" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_997" type="van" depart="2751.35" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_998" type="car_compact" depart="2754.10" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_999" type="motorcycle" depart="2756.86" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="bike_100" type="bike" depart="2759.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1000" type="car_sedan" depart="2759.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_1001" type="car_sedan" depart="2762.38" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_1002" type="van" depart="2765.14" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1003" type="car_compact" depart="2767.90" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1004" type="motorcycle" depart="2770.66" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1005" type="car_sedan" depart="2773.41" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1006" type="car_compact" depart="2776.17" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1007" type="van" depart="2778.93" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1008" type="car_compact" depart="2781.69" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1009" type="car_sedan" depart="2784.45" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="bike_101" type="bike" depart="2787.21" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1010" type="car_compact" depart="2787.21" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1011" type="car_sedan" depart="2789.97" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1012" type="car_compact" depart="2792.72" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_1013" type="car_compact" depart="2795.48" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1014" type="car_compact" depart="2798.24" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1015" type="car_suv" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1016" type="van" depart="2803.76" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1017" type="car_suv" depart="2806.52" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1018" type="motorcycle" depart="2809.28" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1019" type="motorcycle" depart="2812.03" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="bike_102" type="bike" depart="2814.79" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1020" type="truck" depart="2814.79" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_1021" type="car_compact" depart="2817.55" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_1022" type="car_sedan" depart="2820.31" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1023" type="car_sedan" depart="2823.07" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_1024" type="car_suv" depart="2825.83" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1025" type="car_compact" depart="2828.59" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_1026" type="car_sedan" depart="2831.35" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1027" type="car_compact" depart="2834.10" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1028" type="car_sedan" depart="2836.86" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_1029" type="car_compact" depart="2839.62" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="bike_103" type="bike" depart="2842.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1030" type="car_suv" depart="2842.38" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1031" type="car_sedan" depart="2845.14" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_1032" type="motorcycle" depart="2847.90" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1033" type="car_compact" depart="2850.66" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1034" type="car_compact" depart="2853.41" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_1035" type="car_compact" depart="2856.17" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_1036" type="bus" depart="2858.93" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_1037" type="car_suv" depart="2861.69" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1038" type="car_suv" depart="2864.45" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_1039" type="car_sedan" depart="2867.21" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="bike_104" type="bike" depart="2869.97" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1040" type="car_compact" depart="2869.97" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1041" type="car_sedan" depart="2872.72" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_1042" type="van" depart="2875.48" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1043" type="car_suv" depart="2878.24" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1044" type="car_suv" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1045" type="car_sedan" depart="2883.76" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_1046" type="car_suv" depart="2886.52" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_1047" type="car_suv" depart="2889.28" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1048" type="car_sedan" depart="2892.03" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_1049" type="car_sedan" depart="2894.79" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="bike_105" type="bike" depart="2897.55" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1050" type="car_suv" depart="2897.55" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1051" type="car_suv" depart="2900.31" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1052" type="truck" depart="2903.07" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1053" type="motorcycle" depart="2905.83" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_1054" type="car_compact" depart="2908.59" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_1055" type="truck" depart="2911.35" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_1056" type="car_suv" depart="2914.10" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_1057" type="car_sedan" depart="2916.86" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_1058" type="car_suv" depart="2919.62" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1059" type="car_compact" depart="2922.38" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="bike_106" type="bike" depart="2925.14" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1060" type="car_sedan" depart="2925.14" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1061" type="motorcycle" depart="2927.90" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1062" type="car_sedan" depart="2930.66" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1063" type="van" depart="2933.41" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1064" type="car_sedan" depart="2936.17" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1065" type="car_compact" depart="2938.93" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1066" type="van" depart="2941.69" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_1067" type="car_suv" depart="2944.45" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1068" type="motorcycle" depart="2947.21" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_1069" type="car_compact" depart="2949.97" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="bike_107" type="bike" depart="2952.72" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1070" type="bus" depart="2952.72" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1071" type="car_sedan" depart="2955.48" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_1072" type="car_compact" depart="2958.24" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_1073" type="car_sedan" depart="2961.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1074" type="car_compact" depart="2963.76" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_1075" type="car_sedan" depart="2966.52" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1076" type="car_sedan" depart="2969.28" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1077" type="car_sedan" depart="2972.03" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_1078" type="car_suv" depart="2974.79" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1079" type="car_compact" depart="2977.55" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="bike_108" type="bike" depart="2980.31" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1080" type="motorcycle" depart="2980.31" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1081" type="motorcycle" depart="2983.07" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1082" type="car_sedan" depart="2985.83" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_1083" type="car_suv" depart="2988.59" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1084" type="truck" depart="2991.35" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1085" type="car_suv" depart="2994.10" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_1086" type="car_sedan" depart="2996.86" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_1087" type="car_compact" depart="2999.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1088" type="car_sedan" depart="3002.38" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_1089" type="bus" depart="3005.14" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_109" type="bike" depart="3007.90" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1090" type="car_sedan" depart="3007.90" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1091" type="car_sedan" depart="3010.66" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1092" type="car_sedan" depart="3013.41" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_1093" type="van" depart="3016.17" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1094" type="car_sedan" depart="3018.93" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1095" type="motorcycle" depart="3021.69" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1096" type="motorcycle" depart="3024.45" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1097" type="bus" depart="3027.21" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_1098" type="motorcycle" depart="3029.97" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1099" type="car_sedan" depart="3032.72" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="bike_110" type="bike" depart="3035.48" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_1100" type="car_compact" depart="3035.48" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1101" type="car_compact" depart="3038.24" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_1102" type="truck" depart="3041.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1103" type="truck" depart="3043.76" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1104" type="van" depart="3046.52" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1105" type="car_suv" depart="3049.28" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_1106" type="truck" depart="3052.03" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_1107" type="car_suv" depart="3054.79" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1108" type="car_compact" depart="3057.55" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_1109" type="car_sedan" depart="3060.31" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="bike_111" type="bike" depart="3063.07" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1110" type="motorcycle" depart="3063.07" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_1111" type="motorcycle" depart="3065.83" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1112" type="car_suv" depart="3068.59" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_1113" type="car_compact" depart="3071.35" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1114" type="car_compact" depart="3074.10" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1115" type="car_compact" depart="3076.86" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_1116" type="car_suv" depart="3079.62" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1117" type="van" depart="3082.38" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1118" type="car_compact" depart="3085.14" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_1119" type="motorcycle" depart="3087.90" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_112" type="bike" depart="3090.66" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1120" type="car_compact" depart="3090.66" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_1121" type="car_compact" depart="3093.41" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_1122" type="car_sedan" depart="3096.17" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_1123" type="car_compact" depart="3098.93" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1124" type="motorcycle" depart="3101.69" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1125" type="car_compact" depart="3104.45" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_1126" type="motorcycle" depart="3107.21" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_1127" type="truck" depart="3109.97" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_1128" type="car_sedan" depart="3112.72" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_1129" type="bus" depart="3115.48" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="bike_113" type="bike" depart="3118.24" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_1130" type="car_compact" depart="3118.24" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1131" type="car_suv" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1132" type="car_suv" depart="3123.76" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_1133" type="truck" depart="3126.52" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1134" type="car_compact" depart="3129.28" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1135" type="car_compact" depart="3132.03" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1136" type="van" depart="3134.79" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1137" type="truck" depart="3137.55" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1138" type="car_sedan" depart="3140.31" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1139" type="car_compact" depart="3143.07" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="bike_114" type="bike" depart="3145.83" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1140" type="car_compact" depart="3145.83" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_1141" type="motorcycle" depart="3148.59" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_1142" type="bus" depart="3151.35" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_1143" type="car_compact" depart="3154.10" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1144" type="car_suv" depart="3156.86" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1145" type="motorcycle" depart="3159.62" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_1146" type="motorcycle" depart="3162.38" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_1147" type="car_compact" depart="3165.14" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1148" type="car_suv" depart="3167.90" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1149" type="car_sedan" depart="3170.66" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="bike_115" type="bike" depart="3173.41" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1150" type="car_sedan" depart="3173.41" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_1151" type="car_sedan" depart="3176.17" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_1152" type="car_compact" depart="3178.93" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1153" type="car_sedan" depart="3181.69" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1154" type="motorcycle" depart="3184.45" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1155" type="car_sedan" depart="3187.21" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_1156" type="car_suv" depart="3189.97" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1157" type="car_compact" depart="3192.72" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_1158" type="car_sedan" depart="3195.48" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1159" type="car_sedan" depart="3198.24" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="bike_116" type="bike" depart="3201.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1160" type="bus" depart="3201.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1161" type="car_suv" depart="3203.76" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_1162" type="car_compact" depart="3206.52" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_1163" type="car_sedan" depart="3209.28" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1164" type="car_sedan" depart="3212.03" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1165" type="car_compact" depart="3214.79" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_1166" type="car_suv" depart="3217.55" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1167" type="car_suv" depart="3220.31" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1168" type="car_compact" depart="3223.07" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1169" type="car_compact" depart="3225.83" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_117" type="bike" depart="3228.59" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1170" type="car_sedan" depart="3228.59" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1171" type="car_suv" depart="3231.35" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_1172" type="car_compact" depart="3234.10" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1173" type="van" depart="3236.86" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1174" type="bus" depart="3239.62" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1175" type="car_sedan" depart="3242.38" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_1176" type="car_sedan" depart="3245.14" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1177" type="car_sedan" depart="3247.90" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1178" type="car_compact" depart="3250.66" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_1179" type="bus" depart="3253.41" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="bike_118" type="bike" depart="3256.17" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1180" type="car_compact" depart="3256.17" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_1181" type="truck" depart="3258.93" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1182" type="van" depart="3261.69" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_1183" type="motorcycle" depart="3264.45" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1184" type="car_suv" depart="3267.21" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_1185" type="car_sedan" depart="3269.97" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1186" type="van" depart="3272.72" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1187" type="car_compact" depart="3275.48" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1188" type="car_compact" depart="3278.24" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1189" type="car_sedan" depart="3281.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_119" type="bike" depart="3283.76" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1190" type="truck" depart="3283.76" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1191" type="car_suv" depart="3286.52" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1192" type="motorcycle" depart="3289.28" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1193" type="car_sedan" depart="3292.03" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1194" type="car_compact" depart="3294.79" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1195" type="truck" depart="3297.55" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1196" type="car_compact" depart="3300.31" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1197" type="car_sedan" depart="3303.07" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_1198" type="car_sedan" depart="3305.83" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_1199" type="truck" depart="3308.59" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="bike_120" type="bike" depart="3311.34" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1200" type="car_sedan" depart="3311.35" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1201" type="car_suv" depart="3314.10" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_1202" type="car_compact" depart="3316.86" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_1203" type="car_suv" depart="3319.62" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1204" type="car_compact" depart="3322.38" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_1205" type="car_compact" depart="3325.14" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_1206" type="car_compact" depart="3327.90" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_1207" type="car_compact" depart="3330.66" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_1208" type="car_sedan" depart="3333.41" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_1209" type="car_suv" depart="3336.17" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="bike_121" type="bike" depart="3338.93" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_1210" type="van" depart="3338.93" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_1211" type="car_compact" depart="3341.69" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_1212" type="car_suv" depart="3344.45" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1213" type="car_sedan" depart="3347.21" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1214" type="car_sedan" depart="3349.97" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_1215" type="car_sedan" depart="3352.72" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_1216" type="car_sedan" depart="3355.48" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_1217" type="car_sedan" depart="3358.24" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1218" type="car_compact" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_1219" type="car_compact" depart="3363.76" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="bike_122" type="bike" depart="3366.52" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1220" type="van" depart="3366.52" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_1221" type="car_sedan" depart="3369.28" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1222" type="car_compact" depart="3372.03" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1223" type="van" depart="3374.79" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1224" type="motorcycle" depart="3377.55" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_1225" type="car_suv" depart="3380.31" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1226" type="car_sedan" depart="3383.07" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1227" type="car_compact" depart="3385.83" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1228" type="car_suv" depart="3388.59" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_1229" type="car_sedan" depart="3391.35" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="bike_123" type="bike" depart="3394.10" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1230" type="car_suv" depart="3394.10" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_1231" type="car_sedan" depart="3396.86" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_1232" type="van" depart="3399.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1233" type="car_compact" depart="3402.38" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1234" type="car_sedan" depart="3405.14" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1235" type="car_compact" depart="3407.90" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1236" type="motorcycle" depart="3410.66" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1237" type="car_compact" depart="3413.41" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_1238" type="car_sedan" depart="3416.17" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1239" type="motorcycle" depart="3418.93" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_124" type="bike" depart="3421.69" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_1240" type="car_suv" depart="3421.69" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1241" type="car_compact" depart="3424.45" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1242" type="car_sedan" depart="3427.21" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_1243" type="car_suv" depart="3429.97" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_1244" type="car_suv" depart="3432.72" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_1245" type="car_compact" depart="3435.48" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1246" type="car_sedan" depart="3438.24" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_1247" type="car_sedan" depart="3441.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_1248" type="car_suv" depart="3443.76" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_1249" type="bus" depart="3446.52" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="bike_125" type="bike" depart="3449.28" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_1250" type="car_suv" depart="3449.28" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_1251" type="bus" depart="3452.03" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1252" type="car_suv" depart="3454.79" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1253" type="van" depart="3457.55" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1254" type="motorcycle" depart="3460.31" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_1255" type="motorcycle" depart="3463.07" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_1256" type="car_compact" depart="3465.83" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_1257" type="van" depart="3468.59" departLane="best" departSpeed="max">
        <route edges="RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1258" type="car_compact" depart="3471.35" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1259" type="motorcycle" depart="3474.10" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="bike_126" type="bike" depart="3476.86" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1260" type="car_sedan" depart="3476.86" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_1261" type="car_compact" depart="3479.62" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_1262" type="car_compact" depart="3482.38" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_1263" type="car_sedan" depart="3485.14" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_1264" type="car_compact" depart="3487.90" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_1265" type="car_sedan" depart="3490.66" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_1266" type="car_sedan" depart="3493.41" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_1267" type="truck" depart="3496.17" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_1268" type="car_suv" depart="3498.93" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_1269" type="car_compact" depart="3501.69" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="bike_127" type="bike" depart="3504.45" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_1270" type="van" depart="3504.45" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_1271" type="car_compact" depart="3507.21" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1272" type="car_compact" depart="3509.97" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_1273" type="car_sedan" depart="3512.72" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_1274" type="car_sedan" depart="3515.48" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_1275" type="bus" depart="3518.24" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_1276" type="motorcycle" depart="3521.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_1277" type="car_sedan" depart="3523.76" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_1278" type="car_suv" depart="3526.52" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1279" type="car_sedan" depart="3529.28" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="bike_128" type="bike" depart="3532.03" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_1280" type="motorcycle" depart="3532.03" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_1281" type="car_suv" depart="3534.79" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_1282" type="car_suv" depart="3537.55" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_1283" type="car_compact" depart="3540.31" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_1284" type="car_sedan" depart="3543.07" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_1285" type="car_sedan" depart="3545.83" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_1286" type="motorcycle" depart="3548.59" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_1287" type="car_suv" depart="3551.35" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_1288" type="bus" depart="3554.10" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_1289" type="car_compact" depart="3556.86" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_129" type="bike" depart="3559.62" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_1290" type="car_compact" depart="3559.62" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_1291" type="motorcycle" depart="3562.38" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_1292" type="car_suv" depart="3565.14" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1293" type="car_sedan" depart="3567.90" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_1294" type="car_suv" depart="3570.66" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_1295" type="car_sedan" depart="3573.41" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1296" type="car_suv" depart="3576.17" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_1297" type="car_suv" depart="3578.93" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_1298" type="car_sedan" depart="3581.69" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1299" type="car_sedan" depart="3584.45" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_130" type="bike" depart="3587.21" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_1300" type="bus" depart="3587.21" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_1301" type="car_sedan" depart="3589.97" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_1302" type="car_compact" depart="3592.72" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_1303" type="car_compact" depart="3595.48" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_1304" type="car_compact" depart="3598.24" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
</routes>
