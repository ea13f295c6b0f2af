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
    <vehicle id="init_11" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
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
    <vehicle id="init_9" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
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
    <vehicle id="bike_0" type="bike" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_0" type="bus" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_1" type="car_suv" depart="5.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_2" type="car_compact" depart="9.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_3" type="car_sedan" depart="13.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_4" type="car_suv" depart="17.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_5" type="car_compact" depart="21.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_6" type="van" depart="25.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_7" type="car_compact" depart="29.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_8" type="car_sedan" depart="33.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_9" type="van" depart="37.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="bike_1" type="bike" depart="41.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_10" type="car_compact" depart="41.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_11" type="car_suv" depart="45.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_12" type="car_sedan" depart="49.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_13" type="car_sedan" depart="53.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_14" type="car_sedan" depart="57.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_15" type="car_compact" depart="61.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_16" type="car_compact" depart="65.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_17" type="bus" depart="69.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_18" type="car_sedan" depart="73.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_19" type="car_suv" depart="77.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_2" type="bike" depart="81.00" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_20" type="car_compact" depart="81.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_21" type="car_sedan" depart="85.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_22" type="car_sedan" depart="89.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_23" type="car_suv" depart="93.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_24" type="motorcycle" depart="97.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_25" type="truck" depart="101.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_26" type="bus" depart="105.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_27" type="car_sedan" depart="109.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_28" type="car_sedan" depart="113.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_29" type="car_compact" depart="117.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="bike_3" type="bike" depart="121.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_30" type="car_compact" depart="121.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_31" type="car_sedan" depart="125.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_32" type="van" depart="129.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_33" type="car_compact" depart="133.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_34" type="motorcycle" depart="137.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_35" type="car_compact" depart="141.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_36" type="car_suv" depart="145.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_37" type="car_sedan" depart="149.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_38" type="car_compact" depart="153.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_39" type="car_compact" depart="157.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="bike_4" type="bike" depart="161.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_40" type="car_sedan" depart="161.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_41" type="motorcycle" depart="165.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_42" type="car_compact" depart="169.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_43" type="car_compact" depart="173.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_44" type="car_compact" depart="177.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_45" type="car_sedan" depart="181.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_46" type="car_compact" depart="185.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_47" type="truck" depart="189.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_48" type="car_compact" depart="193.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_49" type="car_suv" depart="197.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="bike_5" type="bike" depart="201.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_50" type="car_suv" depart="201.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_51" type="car_suv" depart="205.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_52" type="car_suv" depart="209.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_53" type="motorcycle" depart="213.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_54" type="motorcycle" depart="217.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_55" type="car_sedan" depart="221.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_56" type="car_sedan" depart="225.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_57" type="car_suv" depart="229.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_58" type="car_compact" depart="233.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_59" type="motorcycle" depart="237.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="bike_6" type="bike" depart="241.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_60" type="car_compact" depart="241.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_61" type="car_suv" depart="245.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_62" type="car_compact" depart="249.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_63" type="car_compact" depart="253.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_64" type="car_compact" depart="257.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_65" type="car_sedan" depart="261.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_66" type="motorcycle" depart="265.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_67" type="car_compact" depart="269.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_68" type="car_compact" depart="273.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_69" type="motorcycle" depart="277.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="bike_7" type="bike" depart="281.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_70" type="car_sedan" depart="281.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_71" type="car_sedan" depart="285.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_72" type="car_compact" depart="289.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_73" type="car_sedan" depart="293.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_74" type="car_compact" depart="297.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_75" type="car_compact" depart="301.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_76" type="car_compact" depart="305.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_77" type="car_compact" depart="309.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_78" type="car_suv" depart="313.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_79" type="car_sedan" depart="317.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_8" type="bike" depart="321.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_80" type="car_compact" depart="321.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_81" type="car_compact" depart="325.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_82" type="car_suv" depart="329.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_83" type="car_sedan" depart="333.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_84" type="car_suv" depart="337.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_85" type="car_sedan" depart="341.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_86" type="car_sedan" depart="345.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_87" type="truck" depart="349.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_88" type="car_suv" depart="353.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_89" type="car_sedan" depart="357.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="bike_9" type="bike" depart="361.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_90" type="car_sedan" depart="361.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_91" type="motorcycle" depart="365.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_92" type="car_compact" depart="369.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_93" type="car_sedan" depart="373.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_94" type="car_compact" depart="377.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_95" type="bus" depart="381.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_96" type="car_suv" depart="385.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_97" type="motorcycle" depart="389.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_98" type="car_sedan" depart="393.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_99" type="car_sedan" depart="397.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="bike_10" type="bike" depart="401.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_100" type="car_suv" depart="401.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_101" type="car_sedan" depart="405.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_102" type="bus" depart="409.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_103" type="car_sedan" depart="413.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_104" type="motorcycle" depart="417.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_105" type="car_compact" depart="421.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_106" type="car_sedan" depart="425.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_107" type="car_sedan" depart="429.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_108" type="car_suv" depart="433.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_109" type="car_compact" depart="437.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="bike_11" type="bike" depart="441.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_110" type="car_sedan" depart="441.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_111" type="car_suv" depart="445.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_112" type="van" depart="449.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_113" type="car_compact" depart="453.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_114" type="car_suv" depart="457.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_115" type="car_compact" depart="461.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_116" type="car_suv" depart="465.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_117" type="car_compact" depart="469.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_118" type="bus" depart="473.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_119" type="car_sedan" depart="477.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_12" type="bike" depart="481.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_120" type="car_sedan" depart="481.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_121" type="car_compact" depart="485.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_122" type="car_sedan" depart="489.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_123" type="car_suv" depart="493.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_124" type="motorcycle" depart="497.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_125" type="truck" depart="501.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_126" type="car_compact" depart="505.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_127" type="motorcycle" depart="509.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_128" type="car_sedan" depart="513.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_129" type="car_suv" depart="517.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="bike_13" type="bike" depart="521.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_130" type="car_sedan" depart="521.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_131" type="car_suv" depart="525.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_132" type="car_compact" depart="529.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_133" type="car_sedan" depart="533.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_134" type="car_suv" depart="537.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_135" type="car_suv" depart="541.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_136" type="car_sedan" depart="545.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_137" type="car_compact" depart="549.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_138" type="truck" depart="553.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_139" type="car_suv" depart="557.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_14" type="bike" depart="561.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_140" type="truck" depart="561.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_141" type="motorcycle" depart="565.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_142" type="car_sedan" depart="569.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_143" type="car_compact" depart="573.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_144" type="motorcycle" depart="577.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_145" type="bus" depart="581.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_146" type="car_sedan" depart="585.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_147" type="motorcycle" depart="589.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_148" type="car_compact" depart="593.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_149" type="car_sedan" depart="597.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="bike_15" type="bike" depart="601.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_150" type="van" depart="601.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_151" type="car_sedan" depart="605.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_152" type="car_sedan" depart="609.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_153" type="car_compact" depart="613.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_154" type="car_suv" depart="617.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_155" type="motorcycle" depart="621.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_156" type="car_compact" depart="625.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_157" type="car_sedan" depart="629.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_158" type="motorcycle" depart="633.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_159" type="car_sedan" depart="637.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="bike_16" type="bike" depart="641.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_160" type="car_compact" depart="641.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_161" type="truck" depart="645.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_162" type="truck" depart="649.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_163" type="car_sedan" depart="653.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_164" type="motorcycle" depart="657.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_165" type="car_sedan" depart="661.00" departLane="best" departSpeed="max">
        <route edges="RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_166" type="motorcycle" depart="665.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_167" type="van" depart="669.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_168" type="car_sedan" depart="673.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_169" type="truck" depart="677.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="bike_17" type="bike" depart="681.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_170" type="car_sedan" depart="681.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_171" type="car_compact" depart="685.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_172" type="car_compact" depart="689.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_173" type="car_sedan" depart="693.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_174" type="car_sedan" depart="697.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_175" type="car_suv" depart="701.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_176" type="car_sedan" depart="705.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N" />
    </vehicle>
    <vehicle id="veh_177" type="car_sedan" depart="709.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_178" type="van" depart="713.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_179" type="car_compact" depart="717.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="bike_18" type="bike" depart="721.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_180" type="car_sedan" depart="721.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_181" type="car_compact" depart="725.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_182" type="van" depart="729.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_183" type="car_compact" depart="733.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_184" type="car_compact" depart="737.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_185" type="car_compact" depart="741.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_186" type="car_compact" depart="745.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_187" type="car_compact" depart="749.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_188" type="motorcycle" depart="753.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_189" type="car_sedan" depart="757.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="bike_19" type="bike" depart="761.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_190" type="car_compact" depart="761.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_191" type="truck" depart="765.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_192" type="car_sedan" depart="769.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_193" type="car_compact" depart="773.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_194" type="car_compact" depart="777.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_195" type="motorcycle" depart="781.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_196" type="car_compact" depart="785.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_197" type="motorcycle" depart="789.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_198" type="car_sedan" depart="793.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_199" type="van" depart="797.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_20" type="bike" depart="801.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_200" type="car_sedan" depart="801.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_201" type="car_compact" depart="805.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_202" type="car_sedan" depart="809.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_203" type="car_compact" depart="813.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_204" type="van" depart="817.00" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_205" type="van" depart="821.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_206" type="car_suv" depart="825.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_207" type="car_compact" depart="829.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_208" type="car_sedan" depart="833.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_209" type="car_compact" depart="837.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_21" type="bike" depart="841.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_210" type="car_suv" depart="841.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_211" type="car_compact" depart="845.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_212" type="car_sedan" depart="849.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_213" type="van" depart="853.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_214" type="van" depart="857.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_215" type="car_suv" depart="861.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_216" type="car_compact" depart="865.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_217" type="motorcycle" depart="869.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_218" type="car_sedan" depart="873.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_219" type="car_compact" depart="877.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="bike_22" type="bike" depart="881.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_220" type="car_sedan" depart="881.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_221" type="car_compact" depart="885.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_222" type="car_sedan" depart="889.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_223" type="car_compact" depart="893.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_224" type="car_sedan" depart="897.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_225" type="motorcycle" depart="901.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_226" type="motorcycle" depart="905.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_227" type="car_compact" depart="909.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_228" type="motorcycle" depart="913.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_229" type="car_compact" depart="917.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N" />
    </vehicle>
    <vehicle id="bike_23" type="bike" depart="921.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_230" type="car_compact" depart="921.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_231" type="car_sedan" depart="925.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_232" type="car_compact" depart="929.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_233" type="car_sedan" depart="933.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_234" type="car_sedan" depart="937.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_235" type="van" depart="941.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_236" type="truck" depart="945.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_237" type="car_sedan" depart="949.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_238" type="motorcycle" depart="953.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_239" type="car_sedan" depart="957.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="bike_24" type="bike" depart="961.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_240" type="car_compact" depart="961.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_241" type="car_compact" depart="965.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_242" type="car_sedan" depart="969.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_243" type="car_compact" depart="973.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_244" type="car_compact" depart="977.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_245" type="car_compact" depart="981.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_246" type="motorcycle" depart="985.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_247" type="car_compact" depart="989.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_248" type="car_sedan" depart="993.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_249" type="car_compact" depart="997.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_25" type="bike" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_250" type="car_compact" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_251" type="van" depart="1005.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_252" type="car_sedan" depart="1009.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_253" type="car_suv" depart="1013.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_254" type="car_sedan" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_255" type="car_sedan" depart="1021.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_256" type="car_suv" depart="1025.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_257" type="van" depart="1029.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_258" type="car_sedan" depart="1033.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_259" type="car_sedan" depart="1037.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="bike_26" type="bike" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_260" type="car_sedan" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_261" type="bus" depart="1045.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_262" type="car_compact" depart="1049.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_263" type="car_compact" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_264" type="car_compact" depart="1057.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_265" type="car_sedan" depart="1061.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_266" type="car_suv" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_267" type="car_compact" depart="1069.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_268" type="motorcycle" depart="1073.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_269" type="bus" depart="1077.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="bike_27" type="bike" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_270" type="car_suv" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_271" type="car_compact" depart="1085.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_272" type="motorcycle" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_273" type="van" depart="1093.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_274" type="car_compact" depart="1097.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_275" type="car_sedan" depart="1101.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_276" type="motorcycle" depart="1105.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_277" type="van" depart="1109.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_278" type="van" depart="1113.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_279" type="van" depart="1117.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="bike_28" type="bike" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_280" type="car_compact" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_281" type="car_sedan" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_282" type="car_sedan" depart="1129.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_283" type="car_sedan" depart="1133.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_284" type="car_compact" depart="1137.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_285" type="car_sedan" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_286" type="truck" depart="1145.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_287" type="car_suv" depart="1149.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_288" type="motorcycle" depart="1153.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_289" type="car_compact" depart="1157.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="bike_29" type="bike" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_290" type="bus" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_291" type="car_sedan" depart="1165.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_292" type="car_sedan" depart="1169.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_293" type="car_sedan" depart="1173.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_294" type="motorcycle" depart="1177.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_295" type="motorcycle" depart="1181.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_296" type="car_suv" depart="1185.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_297" type="car_sedan" depart="1189.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_298" type="car_sedan" depart="1193.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_299" type="motorcycle" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_30" type="bike" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_300" type="motorcycle" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_301" type="van" depart="1205.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_302" type="car_suv" depart="1209.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_303" type="car_compact" depart="1213.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_304" type="car_sedan" depart="1217.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_305" type="motorcycle" depart="1221.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_306" type="bus" depart="1225.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_307" type="car_sedan" depart="1229.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_308" type="car_compact" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_309" type="truck" depart="1237.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="bike_31" type="bike" depart="1241.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_310" type="car_sedan" depart="1241.00" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_311" type="car_compact" depart="1245.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_312" type="motorcycle" depart="1249.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_313" type="truck" depart="1253.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_314" type="car_compact" depart="1257.00" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_315" type="car_compact" depart="1261.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_316" type="car_compact" depart="1265.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_317" type="car_compact" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_318" type="car_compact" depart="1273.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_319" type="car_sedan" depart="1277.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="bike_32" type="bike" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_320" type="car_suv" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_321" type="car_suv" depart="1285.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_322" type="bus" depart="1289.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_323" type="car_compact" depart="1293.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_324" type="van" depart="1297.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_325" type="bus" depart="1301.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_326" type="car_suv" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_327" type="car_compact" depart="1309.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_328" type="car_suv" depart="1313.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_329" type="car_sedan" depart="1317.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="bike_33" type="bike" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_330" type="truck" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_331" type="car_compact" depart="1325.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_332" type="car_compact" depart="1329.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_333" type="car_sedan" depart="1333.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_334" type="car_compact" depart="1337.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_335" type="car_compact" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_336" type="car_compact" depart="1345.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_337" type="car_compact" depart="1349.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_338" type="truck" depart="1353.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_339" type="car_sedan" depart="1357.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="bike_34" type="bike" depart="1361.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_340" type="motorcycle" depart="1361.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_341" type="motorcycle" depart="1365.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_342" type="car_compact" depart="1369.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_343" type="bus" depart="1373.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_344" type="car_sedan" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_345" type="car_compact" depart="1381.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_346" type="car_sedan" depart="1385.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_347" type="car_sedan" depart="1389.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_348" type="truck" depart="1393.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_349" type="car_compact" depart="1397.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="bike_35" type="bike" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_350" type="car_sedan" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_351" type="car_compact" depart="1405.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_352" type="car_compact" depart="1409.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_353" type="motorcycle" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_354" type="motorcycle" depart="1417.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_355" type="car_suv" depart="1421.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_356" type="truck" depart="1425.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_357" type="motorcycle" depart="1429.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_358" type="car_suv" depart="1433.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_359" type="car_sedan" depart="1437.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="bike_36" type="bike" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_360" type="car_suv" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_361" type="car_compact" depart="1445.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_362" type="car_sedan" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_363" type="bus" depart="1453.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_364" type="van" depart="1457.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_365" type="car_sedan" depart="1461.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_366" type="truck" depart="1465.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_367" type="car_compact" depart="1469.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_368" type="car_sedan" depart="1473.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_369" type="car_compact" depart="1477.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="bike_37" type="bike" depart="1481.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_370" type="car_compact" depart="1481.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_371" type="van" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_372" type="truck" depart="1489.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_373" type="car_compact" depart="1493.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_374" type="car_compact" depart="1497.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_375" type="car_compact" depart="1501.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_376" type="motorcycle" depart="1505.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_377" type="motorcycle" depart="1509.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_378" type="car_suv" depart="1513.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_379" type="car_suv" depart="1517.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="bike_38" type="bike" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_380" type="van" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_381" type="car_sedan" depart="1525.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_382" type="car_compact" depart="1529.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L" />
    </vehicle>
    <vehicle id="veh_383" type="van" depart="1533.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_384" type="truck" depart="1537.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_385" type="car_sedan" depart="1541.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_386" type="car_sedan" depart="1545.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_387" type="car_sedan" depart="1549.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_388" type="car_sedan" depart="1553.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_389" type="car_sedan" depart="1557.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="bike_39" type="bike" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_390" type="car_compact" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="veh_391" type="car_sedan" depart="1565.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_392" type="car_sedan" depart="1569.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_393" type="motorcycle" depart="1573.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_394" type="car_compact" depart="1577.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_395" type="car_compact" depart="1581.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_396" type="car_compact" depart="1585.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_397" type="motorcycle" depart="1589.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_398" type="motorcycle" depart="1593.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_399" type="car_compact" depart="1597.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_40" type="bike" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_400" type="car_suv" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_401" type="car_compact" depart="1605.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_402" type="car_compact" depart="1609.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_403" type="car_compact" depart="1613.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_404" type="truck" depart="1617.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_405" type="car_compact" depart="1621.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_406" type="bus" depart="1625.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_407" type="car_compact" depart="1629.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_408" type="car_compact" depart="1633.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_409" type="car_compact" depart="1637.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="bike_41" type="bike" depart="1641.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_410" type="motorcycle" depart="1641.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_411" type="bus" depart="1645.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_412" type="motorcycle" depart="1649.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_413" type="car_sedan" depart="1653.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_414" type="car_suv" depart="1657.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_415" type="car_sedan" depart="1661.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_416" type="motorcycle" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_417" type="bus" depart="1669.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_418" type="car_suv" depart="1673.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_419" type="car_sedan" depart="1677.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="bike_42" type="bike" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_420" type="motorcycle" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_421" type="car_sedan" depart="1685.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_422" type="motorcycle" depart="1689.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_423" type="car_compact" depart="1693.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_424" type="car_compact" depart="1697.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_425" type="car_compact" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_426" type="van" depart="1705.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_427" type="car_sedan" depart="1709.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_428" type="motorcycle" depart="1713.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_429" type="car_compact" depart="1717.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="bike_43" type="bike" depart="1721.00" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_430" type="car_compact" depart="1721.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_431" type="car_sedan" depart="1725.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_432" type="car_suv" depart="1729.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_433" type="car_sedan" depart="1733.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_434" type="car_sedan" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_435" type="car_compact" depart="1741.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_436" type="van" depart="1745.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_437" type="car_suv" depart="1749.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_438" type="car_sedan" depart="1753.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_439" type="car_sedan" depart="1757.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="bike_44" type="bike" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_440" type="bus" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_441" type="bus" depart="1765.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_442" type="car_sedan" depart="1769.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_443" type="van" depart="1773.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_444" type="car_sedan" depart="1777.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_445" type="car_compact" depart="1781.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_446" type="car_compact" depart="1785.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_447" type="truck" depart="1789.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_448" type="car_sedan" depart="1793.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_449" type="car_suv" depart="1797.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="bike_45" type="bike" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_450" type="car_sedan" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_451" type="truck" depart="1805.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_452" type="car_compact" depart="1809.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_453" type="car_compact" depart="1813.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_454" type="car_sedan" depart="1817.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_455" type="car_suv" depart="1821.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_456" type="car_sedan" depart="1825.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_457" type="car_suv" depart="1829.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_458" type="car_compact" depart="1833.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_459" type="car_sedan" depart="1837.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="bike_46" type="bike" depart="1841.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_460" type="car_suv" depart="1841.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_461" type="car_suv" depart="1845.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_462" type="car_compact" depart="1849.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_463" type="truck" depart="1853.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_464" type="bus" depart="1857.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_465" type="car_compact" depart="1861.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_466" type="car_compact" depart="1865.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_467" type="car_suv" depart="1869.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_468" type="motorcycle" depart="1873.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_469" type="motorcycle" depart="1877.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="bike_47" type="bike" depart="1881.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_470" type="truck" depart="1881.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_471" type="car_suv" depart="1885.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_472" type="motorcycle" depart="1889.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_473" type="car_compact" depart="1893.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_474" type="car_suv" depart="1897.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_475" type="bus" depart="1901.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_476" type="truck" depart="1905.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_477" type="motorcycle" depart="1909.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_478" type="car_sedan" depart="1913.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_479" type="car_sedan" depart="1917.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="bike_48" type="bike" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_480" type="motorcycle" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_481" type="car_compact" depart="1925.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_482" type="car_suv" depart="1929.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_483" type="car_compact" depart="1933.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_484" type="motorcycle" depart="1937.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_485" type="car_compact" depart="1941.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_486" type="truck" depart="1945.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_487" type="car_suv" depart="1949.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_488" type="bus" depart="1953.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_489" type="car_compact" depart="1957.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="bike_49" type="bike" depart="1961.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_490" type="car_sedan" depart="1961.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_491" type="car_sedan" depart="1965.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_492" type="car_suv" depart="1969.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_493" type="bus" depart="1973.00" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_494" type="car_compact" depart="1977.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_495" type="car_compact" depart="1981.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_496" type="car_compact" depart="1985.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_497" type="car_compact" depart="1989.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_498" type="car_suv" depart="1993.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_499" type="van" depart="1997.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_50" type="bike" depart="2001.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_500" type="motorcycle" depart="2001.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_501" type="van" depart="2005.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_502" type="car_sedan" depart="2009.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_503" type="car_suv" depart="2013.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_504" type="car_compact" depart="2017.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_505" type="car_sedan" depart="2021.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_506" type="car_suv" depart="2025.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_507" type="car_compact" depart="2029.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_508" type="car_compact" depart="2033.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_509" type="car_sedan" depart="2037.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="bike_51" type="bike" depart="2041.00" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_510" type="car_compact" depart="2041.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_511" type="car_suv" depart="2045.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_512" type="car_sedan" depart="2049.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_513" type="van" depart="2053.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_514" type="car_sedan" depart="2057.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_515" type="car_compact" depart="2061.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_516" type="car_sedan" depart="2065.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_517" type="car_suv" depart="2069.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_518" type="car_compact" depart="2073.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_519" type="car_compact" depart="2077.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="bike_52" type="bike" depart="2081.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_520" type="van" depart="2081.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_521" type="car_suv" depart="2085.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_522" type="car_compact" depart="2089.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_523" type="car_compact" depart="2093.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_524" type="motorcycle" depart="2097.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_525" type="car_compact" depart="2101.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_526" type="car_suv" depart="2105.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_527" type="car_compact" depart="2109.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_528" type="car_sedan" depart="2113.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_529" type="motorcycle" depart="2117.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="bike_53" type="bike" depart="2121.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_530" type="car_compact" depart="2121.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_531" type="car_sedan" depart="2125.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_532" type="car_sedan" depart="2129.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_533" type="van" depart="2133.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_534" type="car_compact" depart="2137.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_535" type="car_sedan" depart="2141.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_536" type="car_sedan" depart="2145.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_537" type="car_suv" depart="2149.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_538" type="truck" depart="2153.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_539" type="car_compact" depart="2157.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_54" type="bike" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_540" type="car_sedan" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_541" type="car_sedan" depart="2165.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_542" type="car_sedan" depart="2169.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_543" type="car_compact" depart="2173.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_544" type="car_sedan" depart="2177.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_545" type="car_sedan" depart="2181.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_546" type="car_suv" depart="2185.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_547" type="car_compact" depart="2189.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_548" type="van" depart="2193.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_549" type="car_sedan" depart="2197.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="bike_55" type="bike" depart="2201.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_550" type="motorcycle" depart="2201.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_551" type="car_sedan" depart="2205.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_552" type="van" depart="2209.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_553" type="motorcycle" depart="2213.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_554" type="car_sedan" depart="2217.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_555" type="van" depart="2221.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_556" type="car_sedan" depart="2225.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_557" type="car_sedan" depart="2229.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_558" type="car_sedan" depart="2233.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_559" type="car_sedan" depart="2237.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="bike_56" type="bike" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_560" type="car_sedan" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_561" type="car_compact" depart="2245.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_562" type="van" depart="2249.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_563" type="motorcycle" depart="2253.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="veh_564" type="car_sedan" depart="2257.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_565" type="car_sedan" depart="2261.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_566" type="motorcycle" depart="2265.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_567" type="car_sedan" depart="2269.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_568" type="car_compact" depart="2273.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_569" type="van" depart="2277.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="bike_57" type="bike" depart="2281.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_570" type="car_sedan" depart="2281.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_571" type="bus" depart="2285.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_572" type="van" depart="2289.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_573" type="car_compact" depart="2293.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_574" type="car_compact" depart="2297.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_575" type="car_sedan" depart="2301.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_576" type="van" depart="2305.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_577" type="car_compact" depart="2309.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_578" type="car_compact" depart="2313.00" departLane="best" departSpeed="max">
        <route edges="RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_579" type="car_compact" depart="2317.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="bike_58" type="bike" depart="2321.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_580" type="motorcycle" depart="2321.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_581" type="motorcycle" depart="2325.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_582" type="motorcycle" depart="2329.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_583" type="car_suv" depart="2333.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_584" type="motorcycle" depart="2337.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_585" type="motorcycle" depart="2341.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_586" type="motorcycle" depart="2345.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_587" type="van" depart="2349.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_588" type="car_sedan" depart="2353.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_589" type="car_sedan" depart="2357.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="bike_59" type="bike" depart="2361.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_590" type="motorcycle" depart="2361.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_591" type="car_sedan" depart="2365.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_592" type="motorcycle" depart="2369.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_593" type="car_compact" depart="2373.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_594" type="bus" depart="2377.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_595" type="car_compact" depart="2381.00" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_596" type="car_compact" depart="2385.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_597" type="car_compact" depart="2389.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_598" type="motorcycle" depart="2393.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_599" type="car_compact" depart="2397.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_60" type="bike" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_600" type="car_compact" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_601" type="car_sedan" depart="2405.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_602" type="car_sedan" depart="2409.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_603" type="car_compact" depart="2413.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_604" type="car_suv" depart="2417.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_605" type="car_sedan" depart="2421.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_606" type="car_compact" depart="2425.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_607" type="car_sedan" depart="2429.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_608" type="van" depart="2433.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_609" type="motorcycle" depart="2437.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N" />
    </vehicle>
    <vehicle id="bike_61" type="bike" depart="2441.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_610" type="van" depart="2441.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_611" type="car_compact" depart="2445.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E" />
    </vehicle>
    <vehicle id="veh_612" type="car_suv" depart="2449.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_613" type="car_compact" depart="2453.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_614" type="car_compact" depart="2457.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_615" type="bus" depart="2461.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_616" type="car_suv" depart="2465.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_617" type="car_sedan" depart="2469.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_618" type="van" depart="2473.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_619" type="car_suv" depart="2477.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="bike_62" type="bike" depart="2481.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_620" type="truck" depart="2481.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_621" type="car_sedan" depart="2485.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_622" type="car_sedan" depart="2489.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_623" type="motorcycle" depart="2493.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_624" type="bus" depart="2497.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_625" type="car_compact" depart="2501.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_626" type="van" depart="2505.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_627" type="car_sedan" depart="2509.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_628" type="car_compact" depart="2513.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_629" type="truck" depart="2517.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="bike_63" type="bike" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_630" type="car_suv" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_631" type="car_suv" depart="2525.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_632" type="bus" depart="2529.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_633" type="motorcycle" depart="2533.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_634" type="car_compact" depart="2537.00" departLane="best" departSpeed="max">
        <route edges="RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_635" type="car_suv" depart="2541.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4" />
    </vehicle>
    <vehicle id="veh_636" type="car_sedan" depart="2545.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_637" type="car_compact" depart="2549.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_638" type="motorcycle" depart="2553.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_639" type="car_sedan" depart="2557.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="bike_64" type="bike" depart="2561.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_640" type="car_sedan" depart="2561.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_641" type="car_sedan" depart="2565.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_642" type="car_suv" depart="2569.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_643" type="car_suv" depart="2573.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_644" type="car_compact" depart="2577.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_645" type="car_compact" depart="2581.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_646" type="van" depart="2585.00" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_647" type="car_suv" depart="2589.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_648" type="car_sedan" depart="2593.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_649" type="truck" depart="2597.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="bike_65" type="bike" depart="2601.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_650" type="car_sedan" depart="2601.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_651" type="car_compact" depart="2605.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_652" type="car_compact" depart="2609.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_653" type="car_compact" depart="2613.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_654" type="car_sedan" depart="2617.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_655" type="car_compact" depart="2621.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_656" type="motorcycle" depart="2625.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_657" type="car_sedan" depart="2629.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_658" type="car_sedan" depart="2633.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_659" type="bus" depart="2637.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="bike_66" type="bike" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_660" type="car_compact" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_661" type="truck" depart="2645.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_662" type="bus" depart="2649.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_663" type="motorcycle" depart="2653.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_664" type="car_sedan" depart="2657.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_665" type="truck" depart="2661.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_666" type="car_suv" depart="2665.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_667" type="car_compact" depart="2669.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_668" type="van" depart="2673.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_669" type="car_sedan" depart="2677.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J1_1" />
    </vehicle>
    <vehicle id="bike_67" type="bike" depart="2681.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_670" type="van" depart="2681.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_671" type="car_sedan" depart="2685.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_672" type="car_compact" depart="2689.00" departLane="best" departSpeed="max">
        <route edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_673" type="car_suv" depart="2693.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_674" type="car_compact" depart="2697.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_675" type="car_suv" depart="2701.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_676" type="car_sedan" depart="2705.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_677" type="car_compact" depart="2709.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_678" type="car_compact" depart="2713.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_679" type="van" depart="2717.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="bike_68" type="bike" depart="2721.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_680" type="car_compact" depart="2721.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_681" type="car_sedan" depart="2725.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4" />
    </vehicle>
    <vehicle id="veh_682" type="car_sedan" depart="2729.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_683" type="car_sedan" depart="2733.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_684" type="car_compact" depart="2737.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_685" type="van" depart="2741.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_686" type="motorcycle" depart="2745.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_687" type="motorcycle" depart="2749.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_688" type="car_sedan" depart="2753.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_689" type="car_sedan" depart="2757.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="bike_69" type="bike" depart="2761.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_690" type="car_sedan" depart="2761.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_691" type="car_compact" depart="2765.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_692" type="car_compact" depart="2769.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_693" type="car_sedan" depart="2773.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_694" type="car_sedan" depart="2777.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_695" type="car_sedan" depart="2781.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_696" type="van" depart="2785.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_697" type="car_suv" depart="2789.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_698" type="car_sedan" depart="2793.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_699" type="car_sedan" depart="2797.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_70" type="bike" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_700" type="motorcycle" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_701" type="car_compact" depart="2805.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_702" type="car_compact" depart="2809.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_703" type="van" depart="2813.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="veh_704" type="car_sedan" depart="2817.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_705" type="car_suv" depart="2821.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_706" type="car_suv" depart="2825.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_707" type="car_sedan" depart="2829.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_708" type="car_compact" depart="2833.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_709" type="truck" depart="2837.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4" />
    </vehicle>
    <vehicle id="bike_71" type="bike" depart="2841.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_710" type="car_sedan" depart="2841.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_711" type="truck" depart="2845.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_712" type="car_compact" depart="2849.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_713" type="car_sedan" depart="2853.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_714" type="car_sedan" depart="2857.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_715" type="truck" depart="2861.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_716" type="car_sedan" depart="2865.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_717" type="car_sedan" depart="2869.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_718" type="motorcycle" depart="2873.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_719" type="car_compact" depart="2877.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="bike_72" type="bike" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_720" type="car_sedan" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_721" type="van" depart="2885.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_722" type="car_compact" depart="2889.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_723" type="car_sedan" depart="2893.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </vehicle>
    <vehicle id="veh_724" type="motorcycle" depart="2897.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_725" type="car_compact" depart="2901.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N" />
    </vehicle>
    <vehicle id="veh_726" type="car_compact" depart="2905.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </vehicle>
    <vehicle id="veh_727" type="truck" depart="2909.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_728" type="motorcycle" depart="2913.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_729" type="car_sedan" depart="2917.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="bike_73" type="bike" depart="2921.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_730" type="car_sedan" depart="2921.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_731" type="car_compact" depart="2925.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_732" type="car_compact" depart="2929.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_733" type="car_sedan" depart="2933.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_734" type="car_sedan" depart="2937.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_735" type="car_compact" depart="2941.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_736" type="car_suv" depart="2945.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_737" type="car_compact" depart="2949.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_738" type="motorcycle" depart="2953.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_739" type="van" depart="2957.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="bike_74" type="bike" depart="2961.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_740" type="car_compact" depart="2961.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_741" type="car_sedan" depart="2965.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_742" type="car_suv" depart="2969.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_743" type="car_sedan" depart="2973.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_744" type="car_sedan" depart="2977.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_745" type="car_compact" depart="2981.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_746" type="car_compact" depart="2985.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_747" type="car_compact" depart="2989.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_748" type="car_compact" depart="2993.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_749" type="motorcycle" depart="2997.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </vehicle>
    <vehicle id="bike_75" type="bike" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_750" type="bus" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_751" type="car_suv" depart="3005.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_752" type="car_compact" depart="3009.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_753" type="van" depart="3013.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_754" type="truck" depart="3017.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_755" type="bus" depart="3021.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_756" type="car_sedan" depart="3025.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_757" type="car_sedan" depart="3029.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_758" type="car_sedan" depart="3033.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_759" type="car_sedan" depart="3037.00" departLane="best" departSpeed="max">
        <route edges="RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_76" type="bike" depart="3041.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_760" type="car_sedan" depart="3041.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_761" type="motorcycle" depart="3045.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_762" type="car_compact" depart="3049.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_763" type="truck" depart="3053.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_764" type="car_compact" depart="3057.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_765" type="car_sedan" depart="3061.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_766" type="van" depart="3065.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="veh_767" type="car_suv" depart="3069.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </vehicle>
    <vehicle id="veh_768" type="motorcycle" depart="3073.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_769" type="car_compact" depart="3077.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="bike_77" type="bike" depart="3081.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_770" type="car_suv" depart="3081.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2" />
    </vehicle>
    <vehicle id="veh_771" type="car_sedan" depart="3085.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2" />
    </vehicle>
    <vehicle id="veh_772" type="car_sedan" depart="3089.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_773" type="van" depart="3093.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_774" type="car_sedan" depart="3097.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_775" type="bus" depart="3101.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_776" type="van" depart="3105.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_777" type="car_compact" depart="3109.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_778" type="van" depart="3113.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_779" type="car_suv" depart="3117.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1" />
    </vehicle>
    <vehicle id="bike_78" type="bike" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_780" type="van" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_781" type="car_compact" depart="3125.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_782" type="car_compact" depart="3129.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_783" type="car_compact" depart="3133.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_784" type="car_suv" depart="3137.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_785" type="car_sedan" depart="3141.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </vehicle>
    <vehicle id="veh_786" type="car_sedan" depart="3145.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_787" type="truck" depart="3149.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_788" type="car_compact" depart="3153.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_789" type="car_compact" depart="3157.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="bike_79" type="bike" depart="3161.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_790" type="car_compact" depart="3161.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1" />
    </vehicle>
    <vehicle id="veh_791" type="car_compact" depart="3165.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_792" type="van" depart="3169.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_793" type="car_sedan" depart="3173.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_794" type="van" depart="3177.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_795" type="van" depart="3181.00" departLane="best" departSpeed="max">
        <route edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_796" type="motorcycle" depart="3185.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_797" type="van" depart="3189.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_798" type="car_compact" depart="3193.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_799" type="car_compact" depart="3197.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="bike_80" type="bike" depart="3201.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_800" type="car_sedan" depart="3201.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_801" type="car_sedan" depart="3205.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_802" type="car_compact" depart="3209.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_803" type="car_sedan" depart="3213.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_804" type="car_suv" depart="3217.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_805" type="truck" depart="3221.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </vehicle>
    <vehicle id="veh_806" type="car_sedan" depart="3225.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_807" type="car_compact" depart="3229.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_808" type="car_sedan" depart="3233.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1" />
    </vehicle>
    <vehicle id="veh_809" type="car_sedan" depart="3237.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </vehicle>
    <vehicle id="bike_81" type="bike" depart="3241.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3" />
    </vehicle>
    <vehicle id="veh_810" type="car_suv" depart="3241.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </vehicle>
    <vehicle id="veh_811" type="van" depart="3245.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_812" type="car_compact" depart="3249.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </vehicle>
    <vehicle id="veh_813" type="truck" depart="3253.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4" />
    </vehicle>
    <vehicle id="veh_814" type="car_compact" depart="3257.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_815" type="car_compact" depart="3261.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J1_4" />
    </vehicle>
    <vehicle id="veh_816" type="motorcycle" depart="3265.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_817" type="car_compact" depart="3269.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_818" type="car_suv" depart="3273.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_819" type="van" depart="3277.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="bike_82" type="bike" depart="3281.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_820" type="car_compact" depart="3281.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_821" type="car_compact" depart="3285.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
    <vehicle id="veh_822" type="car_compact" depart="3289.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_823" type="car_sedan" depart="3293.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_824" type="car_suv" depart="3297.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_825" type="car_suv" depart="3301.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_826" type="bus" depart="3305.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_827" type="car_sedan" depart="3309.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </vehicle>
    <vehicle id="veh_828" type="motorcycle" depart="3313.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J1_3 J1_3_J1_4" />
    </vehicle>
    <vehicle id="veh_829" type="car_compact" depart="3317.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="bike_83" type="bike" depart="3321.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_830" type="car_suv" depart="3321.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_831" type="van" depart="3325.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_832" type="car_suv" depart="3329.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_833" type="car_sedan" depart="3333.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L" />
    </vehicle>
    <vehicle id="veh_834" type="car_suv" depart="3337.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </vehicle>
    <vehicle id="veh_835" type="car_suv" depart="3341.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </vehicle>
    <vehicle id="veh_836" type="car_compact" depart="3345.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_837" type="car_compact" depart="3349.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_838" type="car_suv" depart="3353.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_839" type="car_suv" depart="3357.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="bike_84" type="bike" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L" />
    </vehicle>
    <vehicle id="veh_840" type="car_sedan" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_841" type="truck" depart="3365.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_842" type="car_suv" depart="3369.00" departLane="best" departSpeed="max">
        <route edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_843" type="car_sedan" depart="3373.00" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_844" type="car_suv" depart="3377.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_845" type="car_suv" depart="3381.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_846" type="van" depart="3385.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_847" type="car_sedan" depart="3389.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </vehicle>
    <vehicle id="veh_848" type="car_compact" depart="3393.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_849" type="car_sedan" depart="3397.00" departLane="best" departSpeed="max">
        <route edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="bike_85" type="bike" depart="3401.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </vehicle>
    <vehicle id="veh_850" type="car_compact" depart="3401.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </vehicle>
    <vehicle id="veh_851" type="car_suv" depart="3405.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_852" type="car_sedan" depart="3409.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_853" type="car_sedan" depart="3413.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_854" type="car_sedan" depart="3417.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_855" type="car_compact" depart="3421.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_856" type="car_suv" depart="3425.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3" />
    </vehicle>
    <vehicle id="veh_857" type="motorcycle" depart="3429.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_858" type="car_sedan" depart="3433.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </vehicle>
    <vehicle id="veh_859" type="car_compact" depart="3437.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_86" type="bike" depart="3441.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3" />
    </vehicle>
    <vehicle id="veh_860" type="car_sedan" depart="3441.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_861" type="van" depart="3445.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_862" type="car_sedan" depart="3449.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_863" type="car_compact" depart="3453.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_864" type="car_compact" depart="3457.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0 J1_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_865" type="car_suv" depart="3461.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_866" type="motorcycle" depart="3465.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_867" type="car_compact" depart="3469.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_868" type="car_sedan" depart="3473.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_869" type="car_suv" depart="3477.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </vehicle>
    <vehicle id="bike_87" type="bike" depart="3481.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_870" type="car_sedan" depart="3481.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_871" type="car_compact" depart="3485.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </vehicle>
    <vehicle id="veh_872" type="car_suv" depart="3489.00" departLane="best" departSpeed="max">
        <route edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_873" type="car_compact" depart="3493.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_874" type="motorcycle" depart="3497.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </vehicle>
    <vehicle id="veh_875" type="car_sedan" depart="3501.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </vehicle>
    <vehicle id="veh_876" type="motorcycle" depart="3505.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S" />
    </vehicle>
    <vehicle id="veh_877" type="car_compact" depart="3509.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3 J3_3_J3_2 J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_878" type="car_sedan" depart="3513.00" departLane="best" departSpeed="max">
        <route edges="J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3 J4_3_J3_4 J3_4_J2_4" />
    </vehicle>
    <vehicle id="veh_879" type="van" depart="3517.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="bike_88" type="bike" depart="3521.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_880" type="car_suv" depart="3521.00" departLane="best" departSpeed="max">
        <route edges="RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </vehicle>
    <vehicle id="veh_881" type="car_suv" depart="3525.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_882" type="car_compact" depart="3529.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_883" type="car_sedan" depart="3533.00" departLane="best" departSpeed="max">
        <route edges="RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </vehicle>
    <vehicle id="veh_884" type="van" depart="3537.00" departLane="best" departSpeed="max">
        <route edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1 J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J1_4_J0_3" />
    </vehicle>
    <vehicle id="veh_885" type="car_sedan" depart="3541.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_886" type="car_suv" depart="3545.00" departLane="best" departSpeed="max">
        <route edges="RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0" />
    </vehicle>
    <vehicle id="veh_887" type="car_compact" depart="3549.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_888" type="car_sedan" depart="3553.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_889" type="van" depart="3557.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="bike_89" type="bike" depart="3561.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_890" type="van" depart="3561.00" departLane="best" departSpeed="max">
        <route edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_891" type="car_sedan" depart="3565.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_2 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_1_J3_0 J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J3_4_J4_3" />
    </vehicle>
    <vehicle id="veh_892" type="car_suv" depart="3569.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_893" type="car_suv" depart="3573.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2.L J3_2_J3_1 J3_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </vehicle>
    <vehicle id="veh_894" type="car_sedan" depart="3577.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </vehicle>
    <vehicle id="veh_895" type="car_sedan" depart="3581.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3 J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_896" type="car_sedan" depart="3585.00" departLane="best" departSpeed="max">
        <route edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_1 J1_1_J2_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_897" type="car_compact" depart="3589.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_898" type="bus" depart="3593.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3 J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_899" type="car_compact" depart="3597.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </vehicle>
</routes>
