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
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="init_1" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="init_10" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="init_100" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_101" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="init_102" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="init_103" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="init_104" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="init_105" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="init_106" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="init_107" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_108" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="init_109" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="init_11" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="init_12" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="init_13" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="init_14" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_15" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="init_16" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="init_17" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="init_18" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="init_19" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="init_2" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="init_20" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_21" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="init_22" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="init_23" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in" />
    </vehicle>
    <vehicle id="init_24" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="init_25" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="init_26" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="init_27" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="init_28" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="init_29" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="init_3" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="init_30" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="init_31" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="init_32" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="init_33" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="init_34" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="init_35" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="init_36" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="init_37" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="init_38" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="init_39" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="init_4" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="init_40" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="init_41" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="init_42" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="init_43" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="init_44" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="init_45" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="init_46" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="init_47" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_48" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="init_49" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="init_5" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="init_50" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_51" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="init_52" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="init_53" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="init_54" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="init_55" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="init_56" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_57" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="init_58" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="init_59" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="init_6" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="init_60" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="init_61" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="init_62" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_63" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="init_64" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="init_65" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="init_66" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="init_67" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="init_68" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="init_69" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="init_7" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="init_70" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="init_71" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="init_72" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="init_73" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="init_74" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="init_75" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="init_76" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="init_77" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="init_78" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="init_79" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="init_8" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="init_80" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="init_81" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_82" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="init_83" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="init_84" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="init_85" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_86" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="init_87" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="init_88" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_89" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="init_9" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="init_90" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="init_91" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_92" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="init_93" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_94" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="init_95" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="init_96" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="init_97" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="init_98" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1" />
    </vehicle>
    <vehicle id="init_99" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="initbike_0" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="initbike_1" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="initbike_2" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="initbike_3" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="bike_0" type="bike" depart="1.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_0" type="bus" depart="1.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1" type="car_suv" depart="4.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_2" type="car_compact" depart="8.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_3" type="car_sedan" depart="11.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_4" type="car_suv" depart="15.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_5" type="car_compact" depart="18.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_6" type="van" depart="22.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_7" type="car_compact" depart="25.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_8" type="car_sedan" depart="29.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_9" type="van" depart="32.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_10" type="car_compact" depart="36.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_11" type="car_suv" depart="39.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_12" type="car_sedan" depart="43.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_13" type="car_sedan" depart="46.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_14" type="car_sedan" depart="50.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_15" type="car_compact" depart="53.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_16" type="car_compact" depart="57.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_17" type="bus" depart="60.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="bike_1" type="bike" depart="61.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_18" type="car_sedan" depart="64.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_19" type="car_suv" depart="67.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_20" type="car_compact" depart="71.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_21" type="car_sedan" depart="74.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_22" type="car_sedan" depart="78.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_23" type="car_suv" depart="81.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_24" type="motorcycle" depart="85.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_25" type="truck" depart="88.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_26" type="bus" depart="92.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_27" type="car_sedan" depart="95.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_28" type="car_sedan" depart="99.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_29" type="car_compact" depart="102.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_30" type="car_compact" depart="106.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_31" type="car_sedan" depart="109.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_32" type="van" depart="113.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_33" type="car_compact" depart="116.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_34" type="motorcycle" depart="120.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="bike_2" type="bike" depart="121.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_35" type="car_compact" depart="123.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_36" type="car_suv" depart="127.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_37" type="car_sedan" depart="130.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_38" type="car_compact" depart="134.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_39" type="car_compact" depart="137.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_40" type="car_sedan" depart="141.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_41" type="motorcycle" depart="144.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_42" type="car_compact" depart="148.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_43" type="car_compact" depart="151.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_44" type="car_compact" depart="155.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_45" type="car_sedan" depart="158.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_46" type="car_compact" depart="162.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_47" type="truck" depart="165.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_48" type="car_compact" depart="169.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_49" type="car_suv" depart="172.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_50" type="car_suv" depart="176.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_51" type="car_suv" depart="179.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="bike_3" type="bike" depart="181.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_52" type="car_suv" depart="183.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_53" type="motorcycle" depart="186.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_54" type="motorcycle" depart="190.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_55" type="car_sedan" depart="193.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_56" type="car_sedan" depart="197.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_57" type="car_suv" depart="200.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_58" type="car_compact" depart="204.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_59" type="motorcycle" depart="207.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_60" type="car_compact" depart="211.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_61" type="car_suv" depart="214.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_62" type="car_compact" depart="218.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_63" type="car_compact" depart="221.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_64" type="car_compact" depart="225.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_65" type="car_sedan" depart="228.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_66" type="motorcycle" depart="232.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_67" type="car_compact" depart="235.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_68" type="car_compact" depart="239.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="bike_4" type="bike" depart="241.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_69" type="motorcycle" depart="242.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_70" type="car_sedan" depart="246.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_71" type="car_sedan" depart="249.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_72" type="car_compact" depart="253.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_73" type="car_sedan" depart="256.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_74" type="car_compact" depart="260.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_75" type="car_compact" depart="263.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_76" type="car_compact" depart="267.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_77" type="car_compact" depart="270.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_78" type="car_suv" depart="274.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_79" type="car_sedan" depart="277.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_80" type="car_compact" depart="281.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_81" type="car_compact" depart="284.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_82" type="car_suv" depart="288.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_83" type="car_sedan" depart="291.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_84" type="car_suv" depart="295.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_85" type="car_sedan" depart="298.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="bike_5" type="bike" depart="301.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_86" type="car_sedan" depart="302.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_87" type="truck" depart="305.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_88" type="car_suv" depart="309.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_89" type="car_sedan" depart="312.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_90" type="car_sedan" depart="316.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_91" type="motorcycle" depart="319.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_92" type="car_compact" depart="323.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_93" type="car_sedan" depart="326.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_94" type="car_compact" depart="330.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_95" type="bus" depart="333.50" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_96" type="car_suv" depart="337.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_97" type="motorcycle" depart="340.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_98" type="car_sedan" depart="344.00" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_99" type="car_sedan" depart="347.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_100" type="car_suv" depart="351.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_101" type="car_sedan" depart="354.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_102" type="bus" depart="358.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="bike_6" type="bike" depart="361.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_103" type="car_sedan" depart="361.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_104" type="motorcycle" depart="365.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_105" type="car_compact" depart="368.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_106" type="car_sedan" depart="372.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_107" type="car_sedan" depart="375.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_108" type="car_suv" depart="379.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_109" type="car_compact" depart="382.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_110" type="car_sedan" depart="386.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_111" type="car_suv" depart="389.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_112" type="van" depart="393.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_113" type="car_compact" depart="396.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_114" type="car_suv" depart="400.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_115" type="car_compact" depart="403.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_116" type="car_suv" depart="407.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_117" type="car_compact" depart="410.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_118" type="bus" depart="414.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_119" type="car_sedan" depart="417.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="bike_7" type="bike" depart="421.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_120" type="car_sedan" depart="421.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_121" type="car_compact" depart="424.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_122" type="car_sedan" depart="428.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_123" type="car_suv" depart="431.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_124" type="motorcycle" depart="435.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_125" type="truck" depart="438.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_126" type="car_compact" depart="442.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_127" type="motorcycle" depart="445.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_128" type="car_sedan" depart="449.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_129" type="car_suv" depart="452.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_130" type="car_sedan" depart="456.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_131" type="car_suv" depart="459.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_132" type="car_compact" depart="463.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_133" type="car_sedan" depart="466.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_134" type="car_suv" depart="470.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_135" type="car_suv" depart="473.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_136" type="car_sedan" depart="477.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_137" type="car_compact" depart="480.50" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="bike_8" type="bike" depart="481.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_138" type="truck" depart="484.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_139" type="car_suv" depart="487.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_140" type="truck" depart="491.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_141" type="motorcycle" depart="494.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_142" type="car_sedan" depart="498.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_143" type="car_compact" depart="501.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_144" type="motorcycle" depart="505.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_145" type="bus" depart="508.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_146" type="car_sedan" depart="512.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_147" type="motorcycle" depart="515.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_148" type="car_compact" depart="519.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_149" type="car_sedan" depart="522.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_150" type="van" depart="526.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_151" type="car_sedan" depart="529.50" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_152" type="car_sedan" depart="533.00" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_153" type="car_compact" depart="536.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_154" type="car_suv" depart="540.00" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="bike_9" type="bike" depart="541.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_155" type="motorcycle" depart="543.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_156" type="car_compact" depart="547.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_157" type="car_sedan" depart="550.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_158" type="motorcycle" depart="554.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_159" type="car_sedan" depart="557.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_160" type="car_compact" depart="561.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_161" type="truck" depart="564.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_162" type="truck" depart="568.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_163" type="car_sedan" depart="571.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_164" type="motorcycle" depart="575.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_165" type="car_sedan" depart="578.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_166" type="motorcycle" depart="582.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_167" type="van" depart="585.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_168" type="car_sedan" depart="589.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_169" type="truck" depart="592.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_170" type="car_sedan" depart="596.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_171" type="car_compact" depart="599.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="bike_10" type="bike" depart="601.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_172" type="car_compact" depart="603.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_173" type="car_sedan" depart="606.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_174" type="car_sedan" depart="610.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_175" type="car_suv" depart="613.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_176" type="car_sedan" depart="617.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_177" type="car_sedan" depart="620.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_178" type="van" depart="624.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_179" type="car_compact" depart="627.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_180" type="car_sedan" depart="631.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_181" type="car_compact" depart="634.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_182" type="van" depart="638.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_183" type="car_compact" depart="641.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_184" type="car_compact" depart="645.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_185" type="car_compact" depart="648.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_186" type="car_compact" depart="652.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_187" type="car_compact" depart="655.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_188" type="motorcycle" depart="659.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="bike_11" type="bike" depart="661.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_189" type="car_sedan" depart="662.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_190" type="car_compact" depart="666.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_191" type="truck" depart="669.50" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_192" type="car_sedan" depart="673.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_193" type="car_compact" depart="676.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_194" type="car_compact" depart="680.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_195" type="motorcycle" depart="683.50" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_196" type="car_compact" depart="687.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_197" type="motorcycle" depart="690.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_198" type="car_sedan" depart="694.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_199" type="van" depart="697.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_200" type="car_sedan" depart="701.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_201" type="car_compact" depart="704.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_202" type="car_sedan" depart="708.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_203" type="car_compact" depart="711.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_204" type="van" depart="715.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_205" type="van" depart="718.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="bike_12" type="bike" depart="721.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_206" type="car_suv" depart="722.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_207" type="car_compact" depart="725.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_208" type="car_sedan" depart="729.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_209" type="car_compact" depart="732.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_210" type="car_suv" depart="736.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_211" type="car_compact" depart="739.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_212" type="car_sedan" depart="743.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_213" type="van" depart="746.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_214" type="van" depart="750.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_215" type="car_suv" depart="753.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_216" type="car_compact" depart="757.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_217" type="motorcycle" depart="760.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_218" type="car_sedan" depart="764.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_219" type="car_compact" depart="767.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_220" type="car_sedan" depart="771.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_221" type="car_compact" depart="774.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_222" type="car_sedan" depart="778.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="bike_13" type="bike" depart="781.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_223" type="car_compact" depart="781.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_224" type="car_sedan" depart="785.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_225" type="motorcycle" depart="788.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_226" type="motorcycle" depart="792.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_227" type="car_compact" depart="795.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_228" type="motorcycle" depart="799.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_229" type="car_compact" depart="802.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_230" type="car_compact" depart="806.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_231" type="car_sedan" depart="809.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_232" type="car_compact" depart="813.00" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_233" type="car_sedan" depart="816.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_234" type="car_sedan" depart="820.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_235" type="van" depart="823.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_236" type="truck" depart="827.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_237" type="car_sedan" depart="830.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_238" type="motorcycle" depart="834.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_239" type="car_sedan" depart="837.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="bike_14" type="bike" depart="841.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_240" type="car_compact" depart="841.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_241" type="car_compact" depart="844.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_242" type="car_sedan" depart="848.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_243" type="car_compact" depart="851.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_244" type="car_compact" depart="855.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_245" type="car_compact" depart="858.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_246" type="motorcycle" depart="862.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_247" type="car_compact" depart="865.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_248" type="car_sedan" depart="869.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_249" type="car_compact" depart="872.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_250" type="car_compact" depart="876.00" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_251" type="van" depart="879.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_252" type="car_sedan" depart="883.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_253" type="car_suv" depart="886.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_254" type="car_sedan" depart="890.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_255" type="car_sedan" depart="893.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_256" type="car_suv" depart="897.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_257" type="van" depart="900.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="bike_15" type="bike" depart="901.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_258" type="car_sedan" depart="904.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_259" type="car_sedan" depart="907.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_260" type="car_sedan" depart="911.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_261" type="bus" depart="914.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_262" type="car_compact" depart="918.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_263" type="car_compact" depart="921.50" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_264" type="car_compact" depart="925.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_265" type="car_sedan" depart="928.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_266" type="car_suv" depart="932.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_267" type="car_compact" depart="935.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_268" type="motorcycle" depart="939.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_269" type="bus" depart="942.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_270" type="car_suv" depart="946.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_271" type="car_compact" depart="949.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_272" type="motorcycle" depart="953.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_273" type="van" depart="956.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_274" type="car_compact" depart="960.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="bike_16" type="bike" depart="961.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_275" type="car_sedan" depart="963.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_276" type="motorcycle" depart="967.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_277" type="van" depart="970.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_278" type="van" depart="974.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_279" type="van" depart="977.50" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_280" type="car_compact" depart="981.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_281" type="car_sedan" depart="984.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_282" type="car_sedan" depart="988.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_283" type="car_sedan" depart="991.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_284" type="car_compact" depart="995.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_285" type="car_sedan" depart="998.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_286" type="truck" depart="1002.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_287" type="car_suv" depart="1005.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_288" type="motorcycle" depart="1009.00" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_289" type="car_compact" depart="1012.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_290" type="bus" depart="1016.00" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_291" type="car_sedan" depart="1019.50" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="bike_17" type="bike" depart="1021.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_292" type="car_sedan" depart="1023.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_293" type="car_sedan" depart="1026.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_294" type="motorcycle" depart="1030.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_295" type="motorcycle" depart="1033.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_296" type="car_suv" depart="1037.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_297" type="car_sedan" depart="1040.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_298" type="car_sedan" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_299" type="motorcycle" depart="1047.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_300" type="motorcycle" depart="1051.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_301" type="van" depart="1054.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_302" type="car_suv" depart="1058.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_303" type="car_compact" depart="1061.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_304" type="car_sedan" depart="1065.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_305" type="motorcycle" depart="1068.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_306" type="bus" depart="1072.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_307" type="car_sedan" depart="1075.50" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_308" type="car_compact" depart="1079.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="bike_18" type="bike" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_309" type="truck" depart="1082.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_310" type="car_sedan" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_311" type="car_compact" depart="1089.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_312" type="motorcycle" depart="1093.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_313" type="truck" depart="1096.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_314" type="car_compact" depart="1100.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_315" type="car_compact" depart="1103.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_316" type="car_compact" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_317" type="car_compact" depart="1110.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_318" type="car_compact" depart="1114.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_319" type="car_sedan" depart="1117.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_320" type="car_suv" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_321" type="car_suv" depart="1124.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_322" type="bus" depart="1128.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_323" type="car_compact" depart="1131.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_324" type="van" depart="1135.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_325" type="bus" depart="1138.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="bike_19" type="bike" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_326" type="car_suv" depart="1142.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_327" type="car_compact" depart="1145.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_328" type="car_suv" depart="1149.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_329" type="car_sedan" depart="1152.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_330" type="truck" depart="1156.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_331" type="car_compact" depart="1159.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_332" type="car_compact" depart="1163.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_333" type="car_sedan" depart="1166.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_334" type="car_compact" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_335" type="car_compact" depart="1173.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_336" type="car_compact" depart="1177.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_337" type="car_compact" depart="1180.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_338" type="truck" depart="1184.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_339" type="car_sedan" depart="1187.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_340" type="motorcycle" depart="1191.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_341" type="motorcycle" depart="1194.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_342" type="car_compact" depart="1198.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="bike_20" type="bike" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_343" type="bus" depart="1201.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_344" type="car_sedan" depart="1205.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_345" type="car_compact" depart="1208.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_346" type="car_sedan" depart="1212.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_347" type="car_sedan" depart="1215.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_348" type="truck" depart="1219.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_349" type="car_compact" depart="1222.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_350" type="car_sedan" depart="1226.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_351" type="car_compact" depart="1229.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_352" type="car_compact" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_353" type="motorcycle" depart="1236.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_354" type="motorcycle" depart="1240.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_355" type="car_suv" depart="1243.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_356" type="truck" depart="1247.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_357" type="motorcycle" depart="1250.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_358" type="car_suv" depart="1254.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_359" type="car_sedan" depart="1257.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="bike_21" type="bike" depart="1261.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_360" type="car_suv" depart="1261.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_361" type="car_compact" depart="1264.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_362" type="car_sedan" depart="1268.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_363" type="bus" depart="1271.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_364" type="van" depart="1275.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_365" type="car_sedan" depart="1278.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_366" type="truck" depart="1282.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_367" type="car_compact" depart="1285.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_368" type="car_sedan" depart="1289.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_369" type="car_compact" depart="1292.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_370" type="car_compact" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_371" type="van" depart="1299.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_372" type="truck" depart="1303.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_373" type="car_compact" depart="1306.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_374" type="car_compact" depart="1310.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_375" type="car_compact" depart="1313.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_376" type="motorcycle" depart="1317.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_377" type="motorcycle" depart="1320.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="bike_22" type="bike" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_378" type="car_suv" depart="1324.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_379" type="car_suv" depart="1327.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_380" type="van" depart="1331.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_381" type="car_sedan" depart="1334.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_382" type="car_compact" depart="1338.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_383" type="van" depart="1341.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_384" type="truck" depart="1345.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_385" type="car_sedan" depart="1348.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_386" type="car_sedan" depart="1352.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_387" type="car_sedan" depart="1355.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_388" type="car_sedan" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_389" type="car_sedan" depart="1362.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_390" type="car_compact" depart="1366.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_391" type="car_sedan" depart="1369.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_392" type="car_sedan" depart="1373.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_393" type="motorcycle" depart="1376.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_394" type="car_compact" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="bike_23" type="bike" depart="1381.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_395" type="car_compact" depart="1383.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_396" type="car_compact" depart="1387.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_397" type="motorcycle" depart="1390.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_398" type="motorcycle" depart="1394.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_399" type="car_compact" depart="1397.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_400" type="car_suv" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_401" type="car_compact" depart="1404.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_402" type="car_compact" depart="1408.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_403" type="car_compact" depart="1411.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_404" type="truck" depart="1415.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_405" type="car_compact" depart="1418.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_406" type="bus" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_407" type="car_compact" depart="1425.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_408" type="car_compact" depart="1429.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_409" type="car_compact" depart="1432.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_410" type="motorcycle" depart="1436.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_411" type="bus" depart="1439.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="bike_24" type="bike" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_412" type="motorcycle" depart="1443.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_413" type="car_sedan" depart="1446.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_414" type="car_suv" depart="1450.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_415" type="car_sedan" depart="1453.50" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_416" type="motorcycle" depart="1457.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_417" type="bus" depart="1460.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_418" type="car_suv" depart="1464.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_419" type="car_sedan" depart="1467.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_420" type="motorcycle" depart="1471.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_421" type="car_sedan" depart="1474.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_422" type="motorcycle" depart="1478.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_423" type="car_compact" depart="1481.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_424" type="car_compact" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_425" type="car_compact" depart="1488.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_426" type="van" depart="1492.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_427" type="car_sedan" depart="1495.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_428" type="motorcycle" depart="1499.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="bike_25" type="bike" depart="1501.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_429" type="car_compact" depart="1502.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_430" type="car_compact" depart="1506.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_431" type="car_sedan" depart="1509.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_432" type="car_suv" depart="1513.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_433" type="car_sedan" depart="1516.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_434" type="car_sedan" depart="1520.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_435" type="car_compact" depart="1523.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_436" type="van" depart="1527.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_437" type="car_suv" depart="1530.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_438" type="car_sedan" depart="1534.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_439" type="car_sedan" depart="1537.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_440" type="bus" depart="1541.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_441" type="bus" depart="1544.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_442" type="car_sedan" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_443" type="van" depart="1551.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_444" type="car_sedan" depart="1555.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_445" type="car_compact" depart="1558.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="bike_26" type="bike" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_446" type="car_compact" depart="1562.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_447" type="truck" depart="1565.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_448" type="car_sedan" depart="1569.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_449" type="car_suv" depart="1572.50" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_450" type="car_sedan" depart="1576.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_451" type="truck" depart="1579.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_452" type="car_compact" depart="1583.00" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_453" type="car_compact" depart="1586.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_454" type="car_sedan" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_455" type="car_suv" depart="1593.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_456" type="car_sedan" depart="1597.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_457" type="car_suv" depart="1600.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_458" type="car_compact" depart="1604.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_459" type="car_sedan" depart="1607.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_460" type="car_suv" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_461" type="car_suv" depart="1614.50" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_462" type="car_compact" depart="1618.00" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="bike_27" type="bike" depart="1621.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_463" type="truck" depart="1621.50" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_464" type="bus" depart="1625.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_465" type="car_compact" depart="1628.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_466" type="car_compact" depart="1632.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_467" type="car_suv" depart="1635.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_468" type="motorcycle" depart="1639.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_469" type="motorcycle" depart="1642.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_470" type="truck" depart="1646.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_471" type="car_suv" depart="1649.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_472" type="motorcycle" depart="1653.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_473" type="car_compact" depart="1656.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_474" type="car_suv" depart="1660.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_475" type="bus" depart="1663.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_476" type="truck" depart="1667.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_477" type="motorcycle" depart="1670.50" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_478" type="car_sedan" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_479" type="car_sedan" depart="1677.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="bike_28" type="bike" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_480" type="motorcycle" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_481" type="car_compact" depart="1684.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_482" type="car_suv" depart="1688.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_483" type="car_compact" depart="1691.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_484" type="motorcycle" depart="1695.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_485" type="car_compact" depart="1698.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_486" type="truck" depart="1702.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_487" type="car_suv" depart="1705.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_488" type="bus" depart="1709.00" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_489" type="car_compact" depart="1712.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_490" type="car_sedan" depart="1716.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_491" type="car_sedan" depart="1719.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_492" type="car_suv" depart="1723.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_493" type="bus" depart="1726.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_494" type="car_compact" depart="1730.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_495" type="car_compact" depart="1733.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_496" type="car_compact" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_497" type="car_compact" depart="1740.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="bike_29" type="bike" depart="1741.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_498" type="car_suv" depart="1744.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_499" type="van" depart="1747.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_500" type="motorcycle" depart="1751.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_501" type="van" depart="1754.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_502" type="car_sedan" depart="1758.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_503" type="car_suv" depart="1761.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_504" type="car_compact" depart="1765.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_505" type="car_sedan" depart="1768.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_506" type="car_suv" depart="1772.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_507" type="car_compact" depart="1775.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_508" type="car_compact" depart="1779.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_509" type="car_sedan" depart="1782.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_510" type="car_compact" depart="1786.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_511" type="car_suv" depart="1789.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_512" type="car_sedan" depart="1793.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_513" type="van" depart="1796.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_514" type="car_sedan" depart="1800.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="bike_30" type="bike" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_515" type="car_compact" depart="1803.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_516" type="car_sedan" depart="1807.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_517" type="car_suv" depart="1810.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_518" type="car_compact" depart="1814.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_519" type="car_compact" depart="1817.50" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_520" type="van" depart="1821.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_521" type="car_suv" depart="1824.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_522" type="car_compact" depart="1828.00" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_523" type="car_compact" depart="1831.50" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_524" type="motorcycle" depart="1835.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_525" type="car_compact" depart="1838.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_526" type="car_suv" depart="1842.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_527" type="car_compact" depart="1845.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_528" type="car_sedan" depart="1849.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_529" type="motorcycle" depart="1852.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_530" type="car_compact" depart="1856.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_531" type="car_sedan" depart="1859.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="bike_31" type="bike" depart="1861.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_532" type="car_sedan" depart="1863.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_533" type="van" depart="1866.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_534" type="car_compact" depart="1870.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_535" type="car_sedan" depart="1873.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_536" type="car_sedan" depart="1877.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_537" type="car_suv" depart="1880.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_538" type="truck" depart="1884.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_539" type="car_compact" depart="1887.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_540" type="car_sedan" depart="1891.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_541" type="car_sedan" depart="1894.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_542" type="car_sedan" depart="1898.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_543" type="car_compact" depart="1901.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_544" type="car_sedan" depart="1905.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_545" type="car_sedan" depart="1908.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_546" type="car_suv" depart="1912.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_547" type="car_compact" depart="1915.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_548" type="van" depart="1919.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="bike_32" type="bike" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_549" type="car_sedan" depart="1922.50" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_550" type="motorcycle" depart="1926.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_551" type="car_sedan" depart="1929.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_552" type="van" depart="1933.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_553" type="motorcycle" depart="1936.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_554" type="car_sedan" depart="1940.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_555" type="van" depart="1943.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_556" type="car_sedan" depart="1947.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_557" type="car_sedan" depart="1950.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_558" type="car_sedan" depart="1954.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_559" type="car_sedan" depart="1957.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_560" type="car_sedan" depart="1961.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_561" type="car_compact" depart="1964.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_562" type="van" depart="1968.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_563" type="motorcycle" depart="1971.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_564" type="car_sedan" depart="1975.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_565" type="car_sedan" depart="1978.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="bike_33" type="bike" depart="1981.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_566" type="motorcycle" depart="1982.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_567" type="car_sedan" depart="1985.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_568" type="car_compact" depart="1989.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_569" type="van" depart="1992.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_570" type="car_sedan" depart="1996.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_571" type="bus" depart="1999.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_572" type="van" depart="2003.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_573" type="car_compact" depart="2006.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_574" type="car_compact" depart="2010.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_575" type="car_sedan" depart="2013.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_576" type="van" depart="2017.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_577" type="car_compact" depart="2020.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_578" type="car_compact" depart="2024.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_579" type="car_compact" depart="2027.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_580" type="motorcycle" depart="2031.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_581" type="motorcycle" depart="2034.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_582" type="motorcycle" depart="2038.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="bike_34" type="bike" depart="2041.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_583" type="car_suv" depart="2041.50" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_584" type="motorcycle" depart="2045.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_585" type="motorcycle" depart="2048.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_586" type="motorcycle" depart="2052.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_587" type="van" depart="2055.50" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_588" type="car_sedan" depart="2059.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_589" type="car_sedan" depart="2062.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_590" type="motorcycle" depart="2066.00" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_591" type="car_sedan" depart="2069.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_592" type="motorcycle" depart="2073.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_593" type="car_compact" depart="2076.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_594" type="bus" depart="2080.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_595" type="car_compact" depart="2083.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_596" type="car_compact" depart="2087.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_597" type="car_compact" depart="2090.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_598" type="motorcycle" depart="2094.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_599" type="car_compact" depart="2097.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="bike_35" type="bike" depart="2101.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_600" type="car_compact" depart="2101.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_601" type="car_sedan" depart="2104.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_602" type="car_sedan" depart="2108.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_603" type="car_compact" depart="2111.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_604" type="car_suv" depart="2115.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_605" type="car_sedan" depart="2118.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_606" type="car_compact" depart="2122.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_607" type="car_sedan" depart="2125.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_608" type="van" depart="2129.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_609" type="motorcycle" depart="2132.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_610" type="van" depart="2136.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_611" type="car_compact" depart="2139.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_612" type="car_suv" depart="2143.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_613" type="car_compact" depart="2146.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_614" type="car_compact" depart="2150.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_615" type="bus" depart="2153.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_616" type="car_suv" depart="2157.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_617" type="car_sedan" depart="2160.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="bike_36" type="bike" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_618" type="van" depart="2164.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_619" type="car_suv" depart="2167.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_620" type="truck" depart="2171.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_621" type="car_sedan" depart="2174.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_622" type="car_sedan" depart="2178.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_623" type="motorcycle" depart="2181.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_624" type="bus" depart="2185.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_625" type="car_compact" depart="2188.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_626" type="van" depart="2192.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_627" type="car_sedan" depart="2195.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_628" type="car_compact" depart="2199.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_629" type="truck" depart="2202.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_630" type="car_suv" depart="2206.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_631" type="car_suv" depart="2209.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_632" type="bus" depart="2213.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_633" type="motorcycle" depart="2216.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_634" type="car_compact" depart="2220.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="bike_37" type="bike" depart="2221.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_635" type="car_suv" depart="2223.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_636" type="car_sedan" depart="2227.00" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_637" type="car_compact" depart="2230.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_638" type="motorcycle" depart="2234.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_639" type="car_sedan" depart="2237.50" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_640" type="car_sedan" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_641" type="car_sedan" depart="2244.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_642" type="car_suv" depart="2248.00" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_643" type="car_suv" depart="2251.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_644" type="car_compact" depart="2255.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_645" type="car_compact" depart="2258.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_646" type="van" depart="2262.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_647" type="car_suv" depart="2265.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_648" type="car_sedan" depart="2269.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_649" type="truck" depart="2272.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_650" type="car_sedan" depart="2276.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_651" type="car_compact" depart="2279.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="bike_38" type="bike" depart="2281.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_652" type="car_compact" depart="2283.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_653" type="car_compact" depart="2286.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_654" type="car_sedan" depart="2290.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_655" type="car_compact" depart="2293.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_656" type="motorcycle" depart="2297.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_657" type="car_sedan" depart="2300.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_658" type="car_sedan" depart="2304.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_659" type="bus" depart="2307.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_660" type="car_compact" depart="2311.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_661" type="truck" depart="2314.50" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_662" type="bus" depart="2318.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_663" type="motorcycle" depart="2321.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_664" type="car_sedan" depart="2325.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_665" type="truck" depart="2328.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_666" type="car_suv" depart="2332.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_667" type="car_compact" depart="2335.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_668" type="van" depart="2339.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="bike_39" type="bike" depart="2341.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_669" type="car_sedan" depart="2342.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_670" type="van" depart="2346.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_671" type="car_sedan" depart="2349.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_672" type="car_compact" depart="2353.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_673" type="car_suv" depart="2356.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_674" type="car_compact" depart="2360.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_675" type="car_suv" depart="2363.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_676" type="car_sedan" depart="2367.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_677" type="car_compact" depart="2370.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_678" type="car_compact" depart="2374.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_679" type="van" depart="2377.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_680" type="car_compact" depart="2381.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_681" type="car_sedan" depart="2384.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_682" type="car_sedan" depart="2388.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_683" type="car_sedan" depart="2391.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_684" type="car_compact" depart="2395.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_685" type="van" depart="2398.50" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_40" type="bike" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_686" type="motorcycle" depart="2402.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_687" type="motorcycle" depart="2405.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_688" type="car_sedan" depart="2409.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_689" type="car_sedan" depart="2412.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_690" type="car_sedan" depart="2416.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_691" type="car_compact" depart="2419.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_692" type="car_compact" depart="2423.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_693" type="car_sedan" depart="2426.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_694" type="car_sedan" depart="2430.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_695" type="car_sedan" depart="2433.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_696" type="van" depart="2437.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_697" type="car_suv" depart="2440.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_698" type="car_sedan" depart="2444.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_699" type="car_sedan" depart="2447.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_700" type="motorcycle" depart="2451.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_701" type="car_compact" depart="2454.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_702" type="car_compact" depart="2458.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="bike_41" type="bike" depart="2461.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_703" type="van" depart="2461.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_704" type="car_sedan" depart="2465.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_705" type="car_suv" depart="2468.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_706" type="car_suv" depart="2472.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_707" type="car_sedan" depart="2475.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_708" type="car_compact" depart="2479.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_709" type="truck" depart="2482.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_710" type="car_sedan" depart="2486.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_711" type="truck" depart="2489.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_712" type="car_compact" depart="2493.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_713" type="car_sedan" depart="2496.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_714" type="car_sedan" depart="2500.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_715" type="truck" depart="2503.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_716" type="car_sedan" depart="2507.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_717" type="car_sedan" depart="2510.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_718" type="motorcycle" depart="2514.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_719" type="car_compact" depart="2517.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="bike_42" type="bike" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_720" type="car_sedan" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_721" type="van" depart="2524.50" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_722" type="car_compact" depart="2528.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_723" type="car_sedan" depart="2531.50" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_724" type="motorcycle" depart="2535.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_725" type="car_compact" depart="2538.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_726" type="car_compact" depart="2542.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_727" type="truck" depart="2545.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_728" type="motorcycle" depart="2549.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_729" type="car_sedan" depart="2552.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_730" type="car_sedan" depart="2556.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_731" type="car_compact" depart="2559.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_732" type="car_compact" depart="2563.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_733" type="car_sedan" depart="2566.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_734" type="car_sedan" depart="2570.00" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_735" type="car_compact" depart="2573.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_736" type="car_suv" depart="2577.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_737" type="car_compact" depart="2580.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_43" type="bike" depart="2581.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_738" type="motorcycle" depart="2584.00" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_739" type="van" depart="2587.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_740" type="car_compact" depart="2591.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_741" type="car_sedan" depart="2594.50" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_742" type="car_suv" depart="2598.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_743" type="car_sedan" depart="2601.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_744" type="car_sedan" depart="2605.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_745" type="car_compact" depart="2608.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_746" type="car_compact" depart="2612.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_747" type="car_compact" depart="2615.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_748" type="car_compact" depart="2619.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_749" type="motorcycle" depart="2622.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_750" type="bus" depart="2626.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_751" type="car_suv" depart="2629.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_752" type="car_compact" depart="2633.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_753" type="van" depart="2636.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_754" type="truck" depart="2640.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="bike_44" type="bike" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_755" type="bus" depart="2643.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_756" type="car_sedan" depart="2647.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_757" type="car_sedan" depart="2650.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_758" type="car_sedan" depart="2654.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_759" type="car_sedan" depart="2657.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_760" type="car_sedan" depart="2661.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_761" type="motorcycle" depart="2664.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_762" type="car_compact" depart="2668.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_763" type="truck" depart="2671.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_764" type="car_compact" depart="2675.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_765" type="car_sedan" depart="2678.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_766" type="van" depart="2682.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_767" type="car_suv" depart="2685.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_768" type="motorcycle" depart="2689.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_769" type="car_compact" depart="2692.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_770" type="car_suv" depart="2696.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_771" type="car_sedan" depart="2699.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="bike_45" type="bike" depart="2701.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_772" type="car_sedan" depart="2703.00" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_773" type="van" depart="2706.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_774" type="car_sedan" depart="2710.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_775" type="bus" depart="2713.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_776" type="van" depart="2717.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_777" type="car_compact" depart="2720.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_778" type="van" depart="2724.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_779" type="car_suv" depart="2727.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_780" type="van" depart="2731.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_781" type="car_compact" depart="2734.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_782" type="car_compact" depart="2738.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_783" type="car_compact" depart="2741.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_784" type="car_suv" depart="2745.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_785" type="car_sedan" depart="2748.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_786" type="car_sedan" depart="2752.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_787" type="truck" depart="2755.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_788" type="car_compact" depart="2759.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="bike_46" type="bike" depart="2761.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_789" type="car_compact" depart="2762.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_790" type="car_compact" depart="2766.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_791" type="car_compact" depart="2769.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_792" type="van" depart="2773.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_793" type="car_sedan" depart="2776.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_794" type="van" depart="2780.00" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_795" type="van" depart="2783.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_796" type="motorcycle" depart="2787.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_797" type="van" depart="2790.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_798" type="car_compact" depart="2794.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_799" type="car_compact" depart="2797.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_800" type="car_sedan" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_801" type="car_sedan" depart="2804.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_802" type="car_compact" depart="2808.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_803" type="car_sedan" depart="2811.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_804" type="car_suv" depart="2815.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_805" type="truck" depart="2818.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="bike_47" type="bike" depart="2821.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_806" type="car_sedan" depart="2822.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_807" type="car_compact" depart="2825.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_808" type="car_sedan" depart="2829.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_809" type="car_sedan" depart="2832.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_810" type="car_suv" depart="2836.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_811" type="van" depart="2839.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_812" type="car_compact" depart="2843.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_813" type="truck" depart="2846.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_814" type="car_compact" depart="2850.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_815" type="car_compact" depart="2853.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_816" type="motorcycle" depart="2857.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_817" type="car_compact" depart="2860.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_818" type="car_suv" depart="2864.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_819" type="van" depart="2867.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_820" type="car_compact" depart="2871.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_821" type="car_compact" depart="2874.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_822" type="car_compact" depart="2878.00" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="bike_48" type="bike" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_823" type="car_sedan" depart="2881.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_824" type="car_suv" depart="2885.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_825" type="car_suv" depart="2888.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_826" type="bus" depart="2892.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_827" type="car_sedan" depart="2895.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_828" type="motorcycle" depart="2899.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_829" type="car_compact" depart="2902.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_830" type="car_suv" depart="2906.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_831" type="van" depart="2909.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_832" type="car_suv" depart="2913.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_833" type="car_sedan" depart="2916.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_834" type="car_suv" depart="2920.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_835" type="car_suv" depart="2923.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_836" type="car_compact" depart="2927.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_837" type="car_compact" depart="2930.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_838" type="car_suv" depart="2934.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_839" type="car_suv" depart="2937.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_49" type="bike" depart="2941.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_840" type="car_sedan" depart="2941.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_841" type="truck" depart="2944.50" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_842" type="car_suv" depart="2948.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_843" type="car_sedan" depart="2951.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_844" type="car_suv" depart="2955.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_845" type="car_suv" depart="2958.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_846" type="van" depart="2962.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_847" type="car_sedan" depart="2965.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_848" type="car_compact" depart="2969.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_849" type="car_sedan" depart="2972.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_850" type="car_compact" depart="2976.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_851" type="car_suv" depart="2979.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_852" type="car_sedan" depart="2983.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_853" type="car_sedan" depart="2986.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_854" type="car_sedan" depart="2990.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_855" type="car_compact" depart="2993.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_856" type="car_suv" depart="2997.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_857" type="motorcycle" depart="3000.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="bike_50" type="bike" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_858" type="car_sedan" depart="3004.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_859" type="car_compact" depart="3007.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_860" type="car_sedan" depart="3011.00" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_861" type="van" depart="3014.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_862" type="car_sedan" depart="3018.00" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_863" type="car_compact" depart="3021.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_864" type="car_compact" depart="3025.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_865" type="car_suv" depart="3028.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_866" type="motorcycle" depart="3032.00" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_867" type="car_compact" depart="3035.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_868" type="car_sedan" depart="3039.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_869" type="car_suv" depart="3042.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_870" type="car_sedan" depart="3046.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_871" type="car_compact" depart="3049.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_872" type="car_suv" depart="3053.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_873" type="car_compact" depart="3056.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_874" type="motorcycle" depart="3060.00" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="bike_51" type="bike" depart="3061.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_875" type="car_sedan" depart="3063.50" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_876" type="motorcycle" depart="3067.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_877" type="car_compact" depart="3070.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_878" type="car_sedan" depart="3074.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_879" type="van" depart="3077.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_880" type="car_suv" depart="3081.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_881" type="car_suv" depart="3084.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_882" type="car_compact" depart="3088.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_883" type="car_sedan" depart="3091.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_884" type="van" depart="3095.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_885" type="car_sedan" depart="3098.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_886" type="car_suv" depart="3102.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_887" type="car_compact" depart="3105.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_888" type="car_sedan" depart="3109.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_889" type="van" depart="3112.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_890" type="van" depart="3116.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_891" type="car_sedan" depart="3119.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="bike_52" type="bike" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_892" type="car_suv" depart="3123.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_893" type="car_suv" depart="3126.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_894" type="car_sedan" depart="3130.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_895" type="car_sedan" depart="3133.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_896" type="car_sedan" depart="3137.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_897" type="car_compact" depart="3140.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_898" type="bus" depart="3144.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_899" type="car_compact" depart="3147.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_900" type="car_sedan" depart="3151.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_901" type="car_compact" depart="3154.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_902" type="car_sedan" depart="3158.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_903" type="car_compact" depart="3161.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_904" type="car_compact" depart="3165.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_905" type="car_sedan" depart="3168.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_906" type="car_sedan" depart="3172.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_907" type="car_sedan" depart="3175.50" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_908" type="motorcycle" depart="3179.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="bike_53" type="bike" depart="3181.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_909" type="car_sedan" depart="3182.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_910" type="car_sedan" depart="3186.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_911" type="car_sedan" depart="3189.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_912" type="van" depart="3193.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_913" type="car_sedan" depart="3196.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_914" type="car_compact" depart="3200.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_915" type="car_compact" depart="3203.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_916" type="car_suv" depart="3207.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_917" type="car_compact" depart="3210.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_918" type="bus" depart="3214.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_919" type="motorcycle" depart="3217.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_920" type="motorcycle" depart="3221.00" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_921" type="car_compact" depart="3224.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_922" type="car_compact" depart="3228.00" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_923" type="car_compact" depart="3231.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_924" type="car_compact" depart="3235.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_925" type="van" depart="3238.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="bike_54" type="bike" depart="3241.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_926" type="car_compact" depart="3242.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_927" type="car_compact" depart="3245.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_928" type="car_sedan" depart="3249.00" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_929" type="car_sedan" depart="3252.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_930" type="car_compact" depart="3256.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_931" type="car_suv" depart="3259.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_932" type="truck" depart="3263.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_933" type="motorcycle" depart="3266.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_934" type="car_sedan" depart="3270.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_935" type="bus" depart="3273.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_936" type="car_sedan" depart="3277.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_937" type="car_compact" depart="3280.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_938" type="car_sedan" depart="3284.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_939" type="bus" depart="3287.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_940" type="van" depart="3291.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_941" type="car_compact" depart="3294.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_942" type="car_sedan" depart="3298.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="bike_55" type="bike" depart="3301.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_943" type="van" depart="3301.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_944" type="car_compact" depart="3305.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_945" type="truck" depart="3308.50" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_946" type="truck" depart="3312.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_947" type="car_suv" depart="3315.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_948" type="car_compact" depart="3319.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_949" type="car_sedan" depart="3322.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_950" type="van" depart="3326.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_951" type="car_compact" depart="3329.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_952" type="motorcycle" depart="3333.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_953" type="car_compact" depart="3336.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_954" type="car_suv" depart="3340.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_955" type="car_sedan" depart="3343.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_956" type="car_sedan" depart="3347.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_957" type="car_compact" depart="3350.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_958" type="car_sedan" depart="3354.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_959" type="car_sedan" depart="3357.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="bike_56" type="bike" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_960" type="car_sedan" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_961" type="car_suv" depart="3364.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_962" type="van" depart="3368.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_963" type="car_compact" depart="3371.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_964" type="car_sedan" depart="3375.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_965" type="bus" depart="3378.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_966" type="car_compact" depart="3382.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_967" type="car_compact" depart="3385.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_968" type="motorcycle" depart="3389.00" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_969" type="car_compact" depart="3392.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_970" type="car_suv" depart="3396.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_971" type="car_suv" depart="3399.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_972" type="truck" depart="3403.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_973" type="car_suv" depart="3406.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_974" type="car_compact" depart="3410.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_975" type="car_compact" depart="3413.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_976" type="motorcycle" depart="3417.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_977" type="car_compact" depart="3420.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="bike_57" type="bike" depart="3421.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_978" type="car_compact" depart="3424.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_979" type="car_suv" depart="3427.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_980" type="motorcycle" depart="3431.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_981" type="car_compact" depart="3434.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_982" type="van" depart="3438.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_983" type="car_suv" depart="3441.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_984" type="van" depart="3445.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_985" type="car_compact" depart="3448.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_986" type="car_compact" depart="3452.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_987" type="motorcycle" depart="3455.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_988" type="van" depart="3459.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_989" type="car_suv" depart="3462.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_990" type="car_sedan" depart="3466.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_991" type="car_compact" depart="3469.50" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_992" type="car_sedan" depart="3473.00" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_993" type="car_compact" depart="3476.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_994" type="car_sedan" depart="3480.00" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="bike_58" type="bike" depart="3481.00" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_995" type="car_suv" depart="3483.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_996" type="car_compact" depart="3487.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_997" type="van" depart="3490.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_998" type="car_compact" depart="3494.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_999" type="motorcycle" depart="3497.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1000" type="car_sedan" depart="3501.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1001" type="car_sedan" depart="3504.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1002" type="van" depart="3508.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1003" type="car_compact" depart="3511.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1004" type="motorcycle" depart="3515.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1005" type="car_sedan" depart="3518.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1006" type="car_compact" depart="3522.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1007" type="van" depart="3525.50" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1008" type="car_compact" depart="3529.00" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1009" type="car_sedan" depart="3532.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1010" type="car_compact" depart="3536.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1011" type="car_sedan" depart="3539.50" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_59" type="bike" depart="3541.00" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1012" type="car_compact" depart="3543.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1013" type="car_compact" depart="3546.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1014" type="car_compact" depart="3550.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1015" type="car_suv" depart="3553.50" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1016" type="van" depart="3557.00" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1017" type="car_suv" depart="3560.50" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_1018" type="motorcycle" depart="3564.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1019" type="motorcycle" depart="3567.50" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1020" type="truck" depart="3571.00" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1021" type="car_compact" depart="3574.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1022" type="car_sedan" depart="3578.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1023" type="car_sedan" depart="3581.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1024" type="car_suv" depart="3585.00" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1025" type="car_compact" depart="3588.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1026" type="car_sedan" depart="3592.00" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1027" type="car_compact" depart="3595.50" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1028" type="car_sedan" depart="3599.00" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
</routes>
