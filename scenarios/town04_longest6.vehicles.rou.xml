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
    <vehicle id="init_110" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_111" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="init_112" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="init_113" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="init_114" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="init_115" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="init_116" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="init_117" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="init_118" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="init_119" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="init_12" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="init_120" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="init_121" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="init_122" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="init_123" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="init_124" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="init_125" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="init_126" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="init_127" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="init_128" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="init_129" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="init_13" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="init_130" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="init_131" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="init_132" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="init_133" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="init_134" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="init_135" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="init_136" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="init_137" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="init_138" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="init_139" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="init_14" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_140" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_141" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="init_142" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="init_143" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="init_144" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="init_145" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="init_146" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="init_147" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="init_148" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="init_149" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="init_15" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="init_150" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="init_151" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="init_152" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_153" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="init_154" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="init_155" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="init_156" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="init_157" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="init_158" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="init_159" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="init_16" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="init_160" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="init_161" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="init_162" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="init_163" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="init_164" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="init_165" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="init_166" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="init_167" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="init_168" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_169" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="init_17" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="init_170" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="init_171" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="init_172" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="init_173" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="init_174" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="init_175" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="init_176" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="init_177" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="init_178" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="init_179" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="init_18" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="init_180" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_181" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="init_182" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="init_183" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="init_184" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="init_185" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="init_186" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="init_187" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="init_188" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="init_189" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="init_19" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="init_190" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_191" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="init_192" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="init_193" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="init_194" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="init_195" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="init_196" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="init_197" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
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
    <vehicle id="initbike_4" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0" />
    </vehicle>
    <vehicle id="bike_0" type="bike" depart="1.00" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_0" type="bus" depart="1.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1" type="car_suv" depart="2.96" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_2" type="car_compact" depart="4.91" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_3" type="car_sedan" depart="6.87" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_4" type="car_suv" depart="8.82" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_5" type="car_compact" depart="10.78" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_6" type="van" depart="12.73" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_7" type="car_compact" depart="14.69" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_8" type="car_sedan" depart="16.64" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_9" type="van" depart="18.60" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_10" type="car_compact" depart="20.55" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_11" type="car_suv" depart="22.51" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_12" type="car_sedan" depart="24.46" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_13" type="car_sedan" depart="26.42" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_14" type="car_sedan" depart="28.37" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_15" type="car_compact" depart="30.33" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_16" type="car_compact" depart="32.28" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_17" type="bus" depart="34.24" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="bike_1" type="bike" depart="34.52" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_18" type="car_sedan" depart="36.20" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_19" type="car_suv" depart="38.15" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_20" type="car_compact" depart="40.11" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_21" type="car_sedan" depart="42.06" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_22" type="car_sedan" depart="44.02" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_23" type="car_suv" depart="45.97" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_24" type="motorcycle" depart="47.93" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_25" type="truck" depart="49.88" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_26" type="bus" depart="51.84" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_27" type="car_sedan" depart="53.79" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_28" type="car_sedan" depart="55.75" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_29" type="car_compact" depart="57.70" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_30" type="car_compact" depart="59.66" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_31" type="car_sedan" depart="61.61" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_32" type="van" depart="63.57" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_33" type="car_compact" depart="65.53" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_34" type="motorcycle" depart="67.48" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="bike_2" type="bike" depart="68.04" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_35" type="car_compact" depart="69.44" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_36" type="car_suv" depart="71.39" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_37" type="car_sedan" depart="73.35" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_38" type="car_compact" depart="75.30" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_39" type="car_compact" depart="77.26" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_40" type="car_sedan" depart="79.21" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_41" type="motorcycle" depart="81.17" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_42" type="car_compact" depart="83.12" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_43" type="car_compact" depart="85.08" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_44" type="car_compact" depart="87.03" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_45" type="car_sedan" depart="88.99" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_46" type="car_compact" depart="90.94" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_47" type="truck" depart="92.90" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_48" type="car_compact" depart="94.85" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_49" type="car_suv" depart="96.81" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_50" type="car_suv" depart="98.77" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_51" type="car_suv" depart="100.72" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="bike_3" type="bike" depart="101.56" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_52" type="car_suv" depart="102.68" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_53" type="motorcycle" depart="104.63" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_54" type="motorcycle" depart="106.59" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_55" type="car_sedan" depart="108.54" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_56" type="car_sedan" depart="110.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_57" type="car_suv" depart="112.45" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_58" type="car_compact" depart="114.41" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_59" type="motorcycle" depart="116.36" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_60" type="car_compact" depart="118.32" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_61" type="car_suv" depart="120.27" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_62" type="car_compact" depart="122.23" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_63" type="car_compact" depart="124.18" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_64" type="car_compact" depart="126.14" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_65" type="car_sedan" depart="128.09" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_66" type="motorcycle" depart="130.05" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_67" type="car_compact" depart="132.01" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_68" type="car_compact" depart="133.96" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="bike_4" type="bike" depart="135.08" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_69" type="motorcycle" depart="135.92" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_70" type="car_sedan" depart="137.87" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_71" type="car_sedan" depart="139.83" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_72" type="car_compact" depart="141.78" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_73" type="car_sedan" depart="143.74" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_74" type="car_compact" depart="145.69" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_75" type="car_compact" depart="147.65" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_76" type="car_compact" depart="149.60" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_77" type="car_compact" depart="151.56" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_78" type="car_suv" depart="153.51" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_79" type="car_sedan" depart="155.47" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_80" type="car_compact" depart="157.42" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_81" type="car_compact" depart="159.38" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_82" type="car_suv" depart="161.34" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_83" type="car_sedan" depart="163.29" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_84" type="car_suv" depart="165.25" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_85" type="car_sedan" depart="167.20" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="bike_5" type="bike" depart="168.60" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_86" type="car_sedan" depart="169.16" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_87" type="truck" depart="171.11" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_88" type="car_suv" depart="173.07" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_89" type="car_sedan" depart="175.02" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_90" type="car_sedan" depart="176.98" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_91" type="motorcycle" depart="178.93" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_92" type="car_compact" depart="180.89" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_93" type="car_sedan" depart="182.84" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_94" type="car_compact" depart="184.80" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_95" type="bus" depart="186.75" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_96" type="car_suv" depart="188.71" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_97" type="motorcycle" depart="190.66" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_98" type="car_sedan" depart="192.62" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_99" type="car_sedan" depart="194.58" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_100" type="car_suv" depart="196.53" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_101" type="car_sedan" depart="198.49" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_102" type="bus" depart="200.44" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="bike_6" type="bike" depart="202.12" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_103" type="car_sedan" depart="202.40" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_104" type="motorcycle" depart="204.35" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_105" type="car_compact" depart="206.31" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_106" type="car_sedan" depart="208.26" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_107" type="car_sedan" depart="210.22" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_108" type="car_suv" depart="212.17" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_109" type="car_compact" depart="214.13" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_110" type="car_sedan" depart="216.08" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_111" type="car_suv" depart="218.04" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_112" type="van" depart="219.99" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_113" type="car_compact" depart="221.95" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_114" type="car_suv" depart="223.90" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_115" type="car_compact" depart="225.86" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_116" type="car_suv" depart="227.82" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_117" type="car_compact" depart="229.77" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_118" type="bus" depart="231.73" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_119" type="car_sedan" depart="233.68" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="bike_7" type="bike" depart="235.64" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_120" type="car_sedan" depart="235.64" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_121" type="car_compact" depart="237.59" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_122" type="car_sedan" depart="239.55" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_123" type="car_suv" depart="241.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_124" type="motorcycle" depart="243.46" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_125" type="truck" depart="245.41" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_126" type="car_compact" depart="247.37" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_127" type="motorcycle" depart="249.32" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_128" type="car_sedan" depart="251.28" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_129" type="car_suv" depart="253.23" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_130" type="car_sedan" depart="255.19" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_131" type="car_suv" depart="257.15" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_132" type="car_compact" depart="259.10" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_133" type="car_sedan" depart="261.06" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_134" type="car_suv" depart="263.01" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_135" type="car_suv" depart="264.97" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_136" type="car_sedan" depart="266.92" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_137" type="car_compact" depart="268.88" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="bike_8" type="bike" depart="269.16" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_138" type="truck" depart="270.83" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_139" type="car_suv" depart="272.79" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_140" type="truck" depart="274.74" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_141" type="motorcycle" depart="276.70" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_142" type="car_sedan" depart="278.65" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_143" type="car_compact" depart="280.61" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_144" type="motorcycle" depart="282.56" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_145" type="bus" depart="284.52" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_146" type="car_sedan" depart="286.47" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_147" type="motorcycle" depart="288.43" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_148" type="car_compact" depart="290.39" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_149" type="car_sedan" depart="292.34" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_150" type="van" depart="294.30" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_151" type="car_sedan" depart="296.25" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_152" type="car_sedan" depart="298.21" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_153" type="car_compact" depart="300.16" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_154" type="car_suv" depart="302.12" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="bike_9" type="bike" depart="302.68" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_155" type="motorcycle" depart="304.07" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_156" type="car_compact" depart="306.03" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_157" type="car_sedan" depart="307.98" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_158" type="motorcycle" depart="309.94" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_159" type="car_sedan" depart="311.89" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_160" type="car_compact" depart="313.85" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_161" type="truck" depart="315.80" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_162" type="truck" depart="317.76" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_163" type="car_sedan" depart="319.72" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_164" type="motorcycle" depart="321.67" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_165" type="car_sedan" depart="323.63" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_166" type="motorcycle" depart="325.58" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_167" type="van" depart="327.54" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_168" type="car_sedan" depart="329.49" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_169" type="truck" depart="331.45" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_170" type="car_sedan" depart="333.40" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_171" type="car_compact" depart="335.36" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="bike_10" type="bike" depart="336.20" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_172" type="car_compact" depart="337.31" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_173" type="car_sedan" depart="339.27" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_174" type="car_sedan" depart="341.22" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_175" type="car_suv" depart="343.18" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_176" type="car_sedan" depart="345.13" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_177" type="car_sedan" depart="347.09" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_178" type="van" depart="349.04" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_179" type="car_compact" depart="351.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_180" type="car_sedan" depart="352.96" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_181" type="car_compact" depart="354.91" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_182" type="van" depart="356.87" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_183" type="car_compact" depart="358.82" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_184" type="car_compact" depart="360.78" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_185" type="car_compact" depart="362.73" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_186" type="car_compact" depart="364.69" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_187" type="car_compact" depart="366.64" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_188" type="motorcycle" depart="368.60" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="bike_11" type="bike" depart="369.72" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_189" type="car_sedan" depart="370.55" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_190" type="car_compact" depart="372.51" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_191" type="truck" depart="374.46" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_192" type="car_sedan" depart="376.42" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_193" type="car_compact" depart="378.37" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_194" type="car_compact" depart="380.33" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_195" type="motorcycle" depart="382.28" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_196" type="car_compact" depart="384.24" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_197" type="motorcycle" depart="386.20" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_198" type="car_sedan" depart="388.15" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_199" type="van" depart="390.11" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_200" type="car_sedan" depart="392.06" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_201" type="car_compact" depart="394.02" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_202" type="car_sedan" depart="395.97" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_203" type="car_compact" depart="397.93" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_204" type="van" depart="399.88" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_205" type="van" depart="401.84" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="bike_12" type="bike" depart="403.23" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_206" type="car_suv" depart="403.79" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_207" type="car_compact" depart="405.75" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_208" type="car_sedan" depart="407.70" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_209" type="car_compact" depart="409.66" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_210" type="car_suv" depart="411.61" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_211" type="car_compact" depart="413.57" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_212" type="car_sedan" depart="415.53" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_213" type="van" depart="417.48" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_214" type="van" depart="419.44" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_215" type="car_suv" depart="421.39" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_216" type="car_compact" depart="423.35" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_217" type="motorcycle" depart="425.30" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_218" type="car_sedan" depart="427.26" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_219" type="car_compact" depart="429.21" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_220" type="car_sedan" depart="431.17" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_221" type="car_compact" depart="433.12" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_222" type="car_sedan" depart="435.08" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="bike_13" type="bike" depart="436.75" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_223" type="car_compact" depart="437.03" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_224" type="car_sedan" depart="438.99" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_225" type="motorcycle" depart="440.94" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_226" type="motorcycle" depart="442.90" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_227" type="car_compact" depart="444.85" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_228" type="motorcycle" depart="446.81" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_229" type="car_compact" depart="448.77" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_230" type="car_compact" depart="450.72" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_231" type="car_sedan" depart="452.68" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_232" type="car_compact" depart="454.63" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_233" type="car_sedan" depart="456.59" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_234" type="car_sedan" depart="458.54" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_235" type="van" depart="460.50" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_236" type="truck" depart="462.45" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_237" type="car_sedan" depart="464.41" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_238" type="motorcycle" depart="466.36" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_239" type="car_sedan" depart="468.32" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="bike_14" type="bike" depart="470.27" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_240" type="car_compact" depart="470.27" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_241" type="car_compact" depart="472.23" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_242" type="car_sedan" depart="474.18" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_243" type="car_compact" depart="476.14" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_244" type="car_compact" depart="478.09" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_245" type="car_compact" depart="480.05" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_246" type="motorcycle" depart="482.01" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_247" type="car_compact" depart="483.96" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_248" type="car_sedan" depart="485.92" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_249" type="car_compact" depart="487.87" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_250" type="car_compact" depart="489.83" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_251" type="van" depart="491.78" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_252" type="car_sedan" depart="493.74" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_253" type="car_suv" depart="495.69" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_254" type="car_sedan" depart="497.65" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_255" type="car_sedan" depart="499.60" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_256" type="car_suv" depart="501.56" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_257" type="van" depart="503.51" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="bike_15" type="bike" depart="503.79" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_258" type="car_sedan" depart="505.47" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_259" type="car_sedan" depart="507.42" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_260" type="car_sedan" depart="509.38" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_261" type="bus" depart="511.34" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_262" type="car_compact" depart="513.29" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_263" type="car_compact" depart="515.25" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_264" type="car_compact" depart="517.20" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_265" type="car_sedan" depart="519.16" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_266" type="car_suv" depart="521.11" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_267" type="car_compact" depart="523.07" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_268" type="motorcycle" depart="525.02" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_269" type="bus" depart="526.98" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_270" type="car_suv" depart="528.93" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_271" type="car_compact" depart="530.89" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_272" type="motorcycle" depart="532.84" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_273" type="van" depart="534.80" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_274" type="car_compact" depart="536.75" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="bike_16" type="bike" depart="537.31" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_275" type="car_sedan" depart="538.71" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_276" type="motorcycle" depart="540.66" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_277" type="van" depart="542.62" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_278" type="van" depart="544.58" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_279" type="van" depart="546.53" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_280" type="car_compact" depart="548.49" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_281" type="car_sedan" depart="550.44" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_282" type="car_sedan" depart="552.40" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_283" type="car_sedan" depart="554.35" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_284" type="car_compact" depart="556.31" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_285" type="car_sedan" depart="558.26" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_286" type="truck" depart="560.22" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_287" type="car_suv" depart="562.17" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_288" type="motorcycle" depart="564.13" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_289" type="car_compact" depart="566.08" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_290" type="bus" depart="568.04" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_291" type="car_sedan" depart="569.99" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="bike_17" type="bike" depart="570.83" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_292" type="car_sedan" depart="571.95" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_293" type="car_sedan" depart="573.90" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_294" type="motorcycle" depart="575.86" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_295" type="motorcycle" depart="577.82" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_296" type="car_suv" depart="579.77" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_297" type="car_sedan" depart="581.73" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_298" type="car_sedan" depart="583.68" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_299" type="motorcycle" depart="585.64" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_300" type="motorcycle" depart="587.59" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_301" type="van" depart="589.55" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_302" type="car_suv" depart="591.50" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_303" type="car_compact" depart="593.46" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_304" type="car_sedan" depart="595.41" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_305" type="motorcycle" depart="597.37" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_306" type="bus" depart="599.32" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_307" type="car_sedan" depart="601.28" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_308" type="car_compact" depart="603.23" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="bike_18" type="bike" depart="604.35" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_309" type="truck" depart="605.19" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_310" type="car_sedan" depart="607.15" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_311" type="car_compact" depart="609.10" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_312" type="motorcycle" depart="611.06" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_313" type="truck" depart="613.01" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_314" type="car_compact" depart="614.97" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_315" type="car_compact" depart="616.92" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_316" type="car_compact" depart="618.88" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_317" type="car_compact" depart="620.83" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_318" type="car_compact" depart="622.79" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_319" type="car_sedan" depart="624.74" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_320" type="car_suv" depart="626.70" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_321" type="car_suv" depart="628.65" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_322" type="bus" depart="630.61" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_323" type="car_compact" depart="632.56" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_324" type="van" depart="634.52" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_325" type="bus" depart="636.47" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="bike_19" type="bike" depart="637.87" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_326" type="car_suv" depart="638.43" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_327" type="car_compact" depart="640.39" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_328" type="car_suv" depart="642.34" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_329" type="car_sedan" depart="644.30" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_330" type="truck" depart="646.25" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_331" type="car_compact" depart="648.21" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_332" type="car_compact" depart="650.16" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_333" type="car_sedan" depart="652.12" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_334" type="car_compact" depart="654.07" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_335" type="car_compact" depart="656.03" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_336" type="car_compact" depart="657.98" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_337" type="car_compact" depart="659.94" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_338" type="truck" depart="661.89" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_339" type="car_sedan" depart="663.85" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_340" type="motorcycle" depart="665.80" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_341" type="motorcycle" depart="667.76" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_342" type="car_compact" depart="669.71" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="bike_20" type="bike" depart="671.39" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_343" type="bus" depart="671.67" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_344" type="car_sedan" depart="673.63" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_345" type="car_compact" depart="675.58" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_346" type="car_sedan" depart="677.54" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_347" type="car_sedan" depart="679.49" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_348" type="truck" depart="681.45" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_349" type="car_compact" depart="683.40" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_350" type="car_sedan" depart="685.36" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_351" type="car_compact" depart="687.31" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_352" type="car_compact" depart="689.27" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_353" type="motorcycle" depart="691.22" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_354" type="motorcycle" depart="693.18" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_355" type="car_suv" depart="695.13" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_356" type="truck" depart="697.09" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_357" type="motorcycle" depart="699.04" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_358" type="car_suv" depart="701.00" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_359" type="car_sedan" depart="702.96" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="bike_21" type="bike" depart="704.91" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_360" type="car_suv" depart="704.91" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_361" type="car_compact" depart="706.87" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_362" type="car_sedan" depart="708.82" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_363" type="bus" depart="710.78" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_364" type="van" depart="712.73" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_365" type="car_sedan" depart="714.69" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_366" type="truck" depart="716.64" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_367" type="car_compact" depart="718.60" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_368" type="car_sedan" depart="720.55" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_369" type="car_compact" depart="722.51" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_370" type="car_compact" depart="724.46" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_371" type="van" depart="726.42" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_372" type="truck" depart="728.37" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_373" type="car_compact" depart="730.33" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_374" type="car_compact" depart="732.28" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_375" type="car_compact" depart="734.24" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_376" type="motorcycle" depart="736.20" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_377" type="motorcycle" depart="738.15" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="bike_22" type="bike" depart="738.43" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_378" type="car_suv" depart="740.11" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_379" type="car_suv" depart="742.06" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_380" type="van" depart="744.02" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_381" type="car_sedan" depart="745.97" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_382" type="car_compact" depart="747.93" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_383" type="van" depart="749.88" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_384" type="truck" depart="751.84" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_385" type="car_sedan" depart="753.79" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_386" type="car_sedan" depart="755.75" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_387" type="car_sedan" depart="757.70" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_388" type="car_sedan" depart="759.66" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_389" type="car_sedan" depart="761.61" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_390" type="car_compact" depart="763.57" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_391" type="car_sedan" depart="765.53" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_392" type="car_sedan" depart="767.48" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_393" type="motorcycle" depart="769.44" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_394" type="car_compact" depart="771.39" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="bike_23" type="bike" depart="771.95" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_395" type="car_compact" depart="773.35" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_396" type="car_compact" depart="775.30" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_397" type="motorcycle" depart="777.26" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_398" type="motorcycle" depart="779.21" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_399" type="car_compact" depart="781.17" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_400" type="car_suv" depart="783.12" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_401" type="car_compact" depart="785.08" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_402" type="car_compact" depart="787.03" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_403" type="car_compact" depart="788.99" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_404" type="truck" depart="790.94" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_405" type="car_compact" depart="792.90" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_406" type="bus" depart="794.85" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_407" type="car_compact" depart="796.81" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_408" type="car_compact" depart="798.77" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_409" type="car_compact" depart="800.72" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_410" type="motorcycle" depart="802.68" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_411" type="bus" depart="804.63" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="bike_24" type="bike" depart="805.47" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_412" type="motorcycle" depart="806.59" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_413" type="car_sedan" depart="808.54" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_414" type="car_suv" depart="810.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_415" type="car_sedan" depart="812.45" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_416" type="motorcycle" depart="814.41" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_417" type="bus" depart="816.36" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_418" type="car_suv" depart="818.32" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_419" type="car_sedan" depart="820.27" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_420" type="motorcycle" depart="822.23" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_421" type="car_sedan" depart="824.18" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_422" type="motorcycle" depart="826.14" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_423" type="car_compact" depart="828.09" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_424" type="car_compact" depart="830.05" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_425" type="car_compact" depart="832.01" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_426" type="van" depart="833.96" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_427" type="car_sedan" depart="835.92" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_428" type="motorcycle" depart="837.87" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="bike_25" type="bike" depart="838.99" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_429" type="car_compact" depart="839.83" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_430" type="car_compact" depart="841.78" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_431" type="car_sedan" depart="843.74" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_432" type="car_suv" depart="845.69" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_433" type="car_sedan" depart="847.65" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_434" type="car_sedan" depart="849.60" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_435" type="car_compact" depart="851.56" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_436" type="van" depart="853.51" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_437" type="car_suv" depart="855.47" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_438" type="car_sedan" depart="857.42" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_439" type="car_sedan" depart="859.38" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_440" type="bus" depart="861.34" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_441" type="bus" depart="863.29" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_442" type="car_sedan" depart="865.25" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_443" type="van" depart="867.20" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_444" type="car_sedan" depart="869.16" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_445" type="car_compact" depart="871.11" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="bike_26" type="bike" depart="872.51" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_446" type="car_compact" depart="873.07" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_447" type="truck" depart="875.02" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_448" type="car_sedan" depart="876.98" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_449" type="car_suv" depart="878.93" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_450" type="car_sedan" depart="880.89" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_451" type="truck" depart="882.84" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_452" type="car_compact" depart="884.80" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_453" type="car_compact" depart="886.75" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_454" type="car_sedan" depart="888.71" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_455" type="car_suv" depart="890.66" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_456" type="car_sedan" depart="892.62" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_457" type="car_suv" depart="894.58" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_458" type="car_compact" depart="896.53" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_459" type="car_sedan" depart="898.49" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_460" type="car_suv" depart="900.44" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_461" type="car_suv" depart="902.40" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_462" type="car_compact" depart="904.35" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="bike_27" type="bike" depart="906.03" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_463" type="truck" depart="906.31" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_464" type="bus" depart="908.26" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_465" type="car_compact" depart="910.22" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_466" type="car_compact" depart="912.17" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_467" type="car_suv" depart="914.13" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_468" type="motorcycle" depart="916.08" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_469" type="motorcycle" depart="918.04" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_470" type="truck" depart="919.99" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_471" type="car_suv" depart="921.95" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_472" type="motorcycle" depart="923.90" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_473" type="car_compact" depart="925.86" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_474" type="car_suv" depart="927.82" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_475" type="bus" depart="929.77" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_476" type="truck" depart="931.73" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_477" type="motorcycle" depart="933.68" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_478" type="car_sedan" depart="935.64" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_479" type="car_sedan" depart="937.59" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="bike_28" type="bike" depart="939.55" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_480" type="motorcycle" depart="939.55" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_481" type="car_compact" depart="941.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_482" type="car_suv" depart="943.46" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_483" type="car_compact" depart="945.41" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_484" type="motorcycle" depart="947.37" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_485" type="car_compact" depart="949.32" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_486" type="truck" depart="951.28" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_487" type="car_suv" depart="953.23" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_488" type="bus" depart="955.19" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_489" type="car_compact" depart="957.15" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_490" type="car_sedan" depart="959.10" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_491" type="car_sedan" depart="961.06" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_492" type="car_suv" depart="963.01" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_493" type="bus" depart="964.97" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_494" type="car_compact" depart="966.92" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_495" type="car_compact" depart="968.88" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_496" type="car_compact" depart="970.83" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_497" type="car_compact" depart="972.79" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="bike_29" type="bike" depart="973.07" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_498" type="car_suv" depart="974.74" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_499" type="van" depart="976.70" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_500" type="motorcycle" depart="978.65" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_501" type="van" depart="980.61" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_502" type="car_sedan" depart="982.56" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_503" type="car_suv" depart="984.52" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_504" type="car_compact" depart="986.47" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_505" type="car_sedan" depart="988.43" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_506" type="car_suv" depart="990.39" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_507" type="car_compact" depart="992.34" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_508" type="car_compact" depart="994.30" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_509" type="car_sedan" depart="996.25" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_510" type="car_compact" depart="998.21" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_511" type="car_suv" depart="1000.16" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_512" type="car_sedan" depart="1002.12" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_513" type="van" depart="1004.07" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_514" type="car_sedan" depart="1006.03" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="bike_30" type="bike" depart="1006.59" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_515" type="car_compact" depart="1007.98" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_516" type="car_sedan" depart="1009.94" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_517" type="car_suv" depart="1011.89" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_518" type="car_compact" depart="1013.85" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_519" type="car_compact" depart="1015.80" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_520" type="van" depart="1017.76" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_521" type="car_suv" depart="1019.71" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_522" type="car_compact" depart="1021.67" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_523" type="car_compact" depart="1023.63" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_524" type="motorcycle" depart="1025.58" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_525" type="car_compact" depart="1027.54" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_526" type="car_suv" depart="1029.49" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_527" type="car_compact" depart="1031.45" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_528" type="car_sedan" depart="1033.40" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_529" type="motorcycle" depart="1035.36" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_530" type="car_compact" depart="1037.31" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_531" type="car_sedan" depart="1039.27" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="bike_31" type="bike" depart="1040.11" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_532" type="car_sedan" depart="1041.22" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_533" type="van" depart="1043.18" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_534" type="car_compact" depart="1045.13" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_535" type="car_sedan" depart="1047.09" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_536" type="car_sedan" depart="1049.04" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_537" type="car_suv" depart="1051.00" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_538" type="truck" depart="1052.96" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_539" type="car_compact" depart="1054.91" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_540" type="car_sedan" depart="1056.87" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_541" type="car_sedan" depart="1058.82" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_542" type="car_sedan" depart="1060.78" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_543" type="car_compact" depart="1062.73" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_544" type="car_sedan" depart="1064.69" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_545" type="car_sedan" depart="1066.64" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_546" type="car_suv" depart="1068.60" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_547" type="car_compact" depart="1070.55" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_548" type="van" depart="1072.51" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="bike_32" type="bike" depart="1073.63" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_549" type="car_sedan" depart="1074.46" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_550" type="motorcycle" depart="1076.42" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_551" type="car_sedan" depart="1078.37" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_552" type="van" depart="1080.33" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_553" type="motorcycle" depart="1082.28" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_554" type="car_sedan" depart="1084.24" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_555" type="van" depart="1086.20" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_556" type="car_sedan" depart="1088.15" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_557" type="car_sedan" depart="1090.11" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_558" type="car_sedan" depart="1092.06" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_559" type="car_sedan" depart="1094.02" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_560" type="car_sedan" depart="1095.97" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_561" type="car_compact" depart="1097.93" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_562" type="van" depart="1099.88" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_563" type="motorcycle" depart="1101.84" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_564" type="car_sedan" depart="1103.79" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_565" type="car_sedan" depart="1105.75" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="bike_33" type="bike" depart="1107.15" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_566" type="motorcycle" depart="1107.70" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_567" type="car_sedan" depart="1109.66" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_568" type="car_compact" depart="1111.61" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_569" type="van" depart="1113.57" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_570" type="car_sedan" depart="1115.52" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_571" type="bus" depart="1117.48" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_572" type="van" depart="1119.44" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_573" type="car_compact" depart="1121.39" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_574" type="car_compact" depart="1123.35" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_575" type="car_sedan" depart="1125.30" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_576" type="van" depart="1127.26" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_577" type="car_compact" depart="1129.21" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_578" type="car_compact" depart="1131.17" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_579" type="car_compact" depart="1133.12" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_580" type="motorcycle" depart="1135.08" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_581" type="motorcycle" depart="1137.03" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_582" type="motorcycle" depart="1138.99" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="bike_34" type="bike" depart="1140.66" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_583" type="car_suv" depart="1140.94" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_584" type="motorcycle" depart="1142.90" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_585" type="motorcycle" depart="1144.85" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_586" type="motorcycle" depart="1146.81" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_587" type="van" depart="1148.77" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_588" type="car_sedan" depart="1150.72" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_589" type="car_sedan" depart="1152.68" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_590" type="motorcycle" depart="1154.63" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_591" type="car_sedan" depart="1156.59" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_592" type="motorcycle" depart="1158.54" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_593" type="car_compact" depart="1160.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_594" type="bus" depart="1162.45" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_595" type="car_compact" depart="1164.41" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_596" type="car_compact" depart="1166.36" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_597" type="car_compact" depart="1168.32" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_598" type="motorcycle" depart="1170.27" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_599" type="car_compact" depart="1172.23" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="bike_35" type="bike" depart="1174.18" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_600" type="car_compact" depart="1174.18" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_601" type="car_sedan" depart="1176.14" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_602" type="car_sedan" depart="1178.09" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_603" type="car_compact" depart="1180.05" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_604" type="car_suv" depart="1182.01" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_605" type="car_sedan" depart="1183.96" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_606" type="car_compact" depart="1185.92" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_607" type="car_sedan" depart="1187.87" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_608" type="van" depart="1189.83" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_609" type="motorcycle" depart="1191.78" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_610" type="van" depart="1193.74" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_611" type="car_compact" depart="1195.69" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_612" type="car_suv" depart="1197.65" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_613" type="car_compact" depart="1199.60" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_614" type="car_compact" depart="1201.56" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_615" type="bus" depart="1203.51" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_616" type="car_suv" depart="1205.47" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_617" type="car_sedan" depart="1207.42" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="bike_36" type="bike" depart="1207.70" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_618" type="van" depart="1209.38" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_619" type="car_suv" depart="1211.34" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_620" type="truck" depart="1213.29" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_621" type="car_sedan" depart="1215.25" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_622" type="car_sedan" depart="1217.20" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_623" type="motorcycle" depart="1219.16" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_624" type="bus" depart="1221.11" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_625" type="car_compact" depart="1223.07" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_626" type="van" depart="1225.02" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_627" type="car_sedan" depart="1226.98" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_628" type="car_compact" depart="1228.93" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_629" type="truck" depart="1230.89" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_630" type="car_suv" depart="1232.84" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_631" type="car_suv" depart="1234.80" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_632" type="bus" depart="1236.75" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_633" type="motorcycle" depart="1238.71" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_634" type="car_compact" depart="1240.66" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="bike_37" type="bike" depart="1241.22" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_635" type="car_suv" depart="1242.62" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_636" type="car_sedan" depart="1244.58" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_637" type="car_compact" depart="1246.53" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_638" type="motorcycle" depart="1248.49" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_639" type="car_sedan" depart="1250.44" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_640" type="car_sedan" depart="1252.40" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_641" type="car_sedan" depart="1254.35" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_642" type="car_suv" depart="1256.31" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_643" type="car_suv" depart="1258.26" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_644" type="car_compact" depart="1260.22" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_645" type="car_compact" depart="1262.17" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_646" type="van" depart="1264.13" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_647" type="car_suv" depart="1266.08" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_648" type="car_sedan" depart="1268.04" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_649" type="truck" depart="1269.99" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_650" type="car_sedan" depart="1271.95" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_651" type="car_compact" depart="1273.90" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="bike_38" type="bike" depart="1274.74" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_652" type="car_compact" depart="1275.86" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_653" type="car_compact" depart="1277.82" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_654" type="car_sedan" depart="1279.77" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_655" type="car_compact" depart="1281.73" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_656" type="motorcycle" depart="1283.68" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_657" type="car_sedan" depart="1285.64" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_658" type="car_sedan" depart="1287.59" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_659" type="bus" depart="1289.55" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_660" type="car_compact" depart="1291.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_661" type="truck" depart="1293.46" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_662" type="bus" depart="1295.41" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_663" type="motorcycle" depart="1297.37" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_664" type="car_sedan" depart="1299.32" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_665" type="truck" depart="1301.28" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_666" type="car_suv" depart="1303.23" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_667" type="car_compact" depart="1305.19" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_668" type="van" depart="1307.15" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="bike_39" type="bike" depart="1308.26" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_669" type="car_sedan" depart="1309.10" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_670" type="van" depart="1311.06" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_671" type="car_sedan" depart="1313.01" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_672" type="car_compact" depart="1314.97" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_673" type="car_suv" depart="1316.92" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_674" type="car_compact" depart="1318.88" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_675" type="car_suv" depart="1320.83" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_676" type="car_sedan" depart="1322.79" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_677" type="car_compact" depart="1324.74" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_678" type="car_compact" depart="1326.70" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_679" type="van" depart="1328.65" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_680" type="car_compact" depart="1330.61" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_681" type="car_sedan" depart="1332.56" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_682" type="car_sedan" depart="1334.52" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_683" type="car_sedan" depart="1336.47" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_684" type="car_compact" depart="1338.43" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_685" type="van" depart="1340.39" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_40" type="bike" depart="1341.78" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_686" type="motorcycle" depart="1342.34" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_687" type="motorcycle" depart="1344.30" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_688" type="car_sedan" depart="1346.25" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_689" type="car_sedan" depart="1348.21" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_690" type="car_sedan" depart="1350.16" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_691" type="car_compact" depart="1352.12" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_692" type="car_compact" depart="1354.07" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_693" type="car_sedan" depart="1356.03" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_694" type="car_sedan" depart="1357.98" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_695" type="car_sedan" depart="1359.94" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_696" type="van" depart="1361.89" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_697" type="car_suv" depart="1363.85" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_698" type="car_sedan" depart="1365.80" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_699" type="car_sedan" depart="1367.76" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_700" type="motorcycle" depart="1369.71" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_701" type="car_compact" depart="1371.67" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_702" type="car_compact" depart="1373.63" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="bike_41" type="bike" depart="1375.30" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_703" type="van" depart="1375.58" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_704" type="car_sedan" depart="1377.54" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_705" type="car_suv" depart="1379.49" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_706" type="car_suv" depart="1381.45" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_707" type="car_sedan" depart="1383.40" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_708" type="car_compact" depart="1385.36" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_709" type="truck" depart="1387.31" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_710" type="car_sedan" depart="1389.27" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_711" type="truck" depart="1391.22" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_712" type="car_compact" depart="1393.18" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_713" type="car_sedan" depart="1395.13" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_714" type="car_sedan" depart="1397.09" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_715" type="truck" depart="1399.04" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_716" type="car_sedan" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_717" type="car_sedan" depart="1402.96" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_718" type="motorcycle" depart="1404.91" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_719" type="car_compact" depart="1406.87" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="bike_42" type="bike" depart="1408.82" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_720" type="car_sedan" depart="1408.82" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_721" type="van" depart="1410.78" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_722" type="car_compact" depart="1412.73" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_723" type="car_sedan" depart="1414.69" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_724" type="motorcycle" depart="1416.64" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_725" type="car_compact" depart="1418.60" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_726" type="car_compact" depart="1420.55" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_727" type="truck" depart="1422.51" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_728" type="motorcycle" depart="1424.46" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_729" type="car_sedan" depart="1426.42" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_730" type="car_sedan" depart="1428.37" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_731" type="car_compact" depart="1430.33" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_732" type="car_compact" depart="1432.28" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_733" type="car_sedan" depart="1434.24" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_734" type="car_sedan" depart="1436.20" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_735" type="car_compact" depart="1438.15" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_736" type="car_suv" depart="1440.11" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_737" type="car_compact" depart="1442.06" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_43" type="bike" depart="1442.34" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_738" type="motorcycle" depart="1444.02" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_739" type="van" depart="1445.97" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_740" type="car_compact" depart="1447.93" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_741" type="car_sedan" depart="1449.88" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_742" type="car_suv" depart="1451.84" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_743" type="car_sedan" depart="1453.79" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_744" type="car_sedan" depart="1455.75" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_745" type="car_compact" depart="1457.70" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_746" type="car_compact" depart="1459.66" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_747" type="car_compact" depart="1461.61" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_748" type="car_compact" depart="1463.57" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_749" type="motorcycle" depart="1465.52" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_750" type="bus" depart="1467.48" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_751" type="car_suv" depart="1469.44" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_752" type="car_compact" depart="1471.39" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_753" type="van" depart="1473.35" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_754" type="truck" depart="1475.30" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="bike_44" type="bike" depart="1475.86" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_755" type="bus" depart="1477.26" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_756" type="car_sedan" depart="1479.21" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_757" type="car_sedan" depart="1481.17" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_758" type="car_sedan" depart="1483.12" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_759" type="car_sedan" depart="1485.08" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_760" type="car_sedan" depart="1487.03" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_761" type="motorcycle" depart="1488.99" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_762" type="car_compact" depart="1490.94" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_763" type="truck" depart="1492.90" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_764" type="car_compact" depart="1494.85" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_765" type="car_sedan" depart="1496.81" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_766" type="van" depart="1498.77" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_767" type="car_suv" depart="1500.72" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_768" type="motorcycle" depart="1502.68" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_769" type="car_compact" depart="1504.63" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_770" type="car_suv" depart="1506.59" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_771" type="car_sedan" depart="1508.54" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="bike_45" type="bike" depart="1509.38" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_772" type="car_sedan" depart="1510.50" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_773" type="van" depart="1512.45" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_774" type="car_sedan" depart="1514.41" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_775" type="bus" depart="1516.36" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_776" type="van" depart="1518.32" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_777" type="car_compact" depart="1520.27" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_778" type="van" depart="1522.23" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_779" type="car_suv" depart="1524.18" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_780" type="van" depart="1526.14" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_781" type="car_compact" depart="1528.09" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_782" type="car_compact" depart="1530.05" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_783" type="car_compact" depart="1532.01" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_784" type="car_suv" depart="1533.96" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_785" type="car_sedan" depart="1535.92" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_786" type="car_sedan" depart="1537.87" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_787" type="truck" depart="1539.83" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_788" type="car_compact" depart="1541.78" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="bike_46" type="bike" depart="1542.90" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_789" type="car_compact" depart="1543.74" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_790" type="car_compact" depart="1545.69" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_791" type="car_compact" depart="1547.65" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_792" type="van" depart="1549.60" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_793" type="car_sedan" depart="1551.56" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_794" type="van" depart="1553.51" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_795" type="van" depart="1555.47" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_796" type="motorcycle" depart="1557.42" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_797" type="van" depart="1559.38" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_798" type="car_compact" depart="1561.33" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_799" type="car_compact" depart="1563.29" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_800" type="car_sedan" depart="1565.25" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_801" type="car_sedan" depart="1567.20" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_802" type="car_compact" depart="1569.16" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_803" type="car_sedan" depart="1571.11" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_804" type="car_suv" depart="1573.07" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_805" type="truck" depart="1575.02" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="bike_47" type="bike" depart="1576.42" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_806" type="car_sedan" depart="1576.98" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_807" type="car_compact" depart="1578.93" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_808" type="car_sedan" depart="1580.89" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_809" type="car_sedan" depart="1582.84" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_810" type="car_suv" depart="1584.80" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_811" type="van" depart="1586.75" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_812" type="car_compact" depart="1588.71" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_813" type="truck" depart="1590.66" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_814" type="car_compact" depart="1592.62" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_815" type="car_compact" depart="1594.58" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_816" type="motorcycle" depart="1596.53" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_817" type="car_compact" depart="1598.49" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_818" type="car_suv" depart="1600.44" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_819" type="van" depart="1602.40" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_820" type="car_compact" depart="1604.35" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_821" type="car_compact" depart="1606.31" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_822" type="car_compact" depart="1608.26" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="bike_48" type="bike" depart="1609.94" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_823" type="car_sedan" depart="1610.22" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_824" type="car_suv" depart="1612.17" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_825" type="car_suv" depart="1614.13" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_826" type="bus" depart="1616.08" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_827" type="car_sedan" depart="1618.04" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_828" type="motorcycle" depart="1619.99" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_829" type="car_compact" depart="1621.95" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_830" type="car_suv" depart="1623.90" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_831" type="van" depart="1625.86" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_832" type="car_suv" depart="1627.82" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_833" type="car_sedan" depart="1629.77" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_834" type="car_suv" depart="1631.73" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_835" type="car_suv" depart="1633.68" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_836" type="car_compact" depart="1635.64" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_837" type="car_compact" depart="1637.59" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_838" type="car_suv" depart="1639.55" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_839" type="car_suv" depart="1641.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_49" type="bike" depart="1643.46" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_840" type="car_sedan" depart="1643.46" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_841" type="truck" depart="1645.41" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_842" type="car_suv" depart="1647.37" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_843" type="car_sedan" depart="1649.32" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_844" type="car_suv" depart="1651.28" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_845" type="car_suv" depart="1653.23" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_846" type="van" depart="1655.19" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_847" type="car_sedan" depart="1657.15" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_848" type="car_compact" depart="1659.10" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_849" type="car_sedan" depart="1661.06" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_850" type="car_compact" depart="1663.01" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_851" type="car_suv" depart="1664.97" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_852" type="car_sedan" depart="1666.92" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_853" type="car_sedan" depart="1668.88" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_854" type="car_sedan" depart="1670.83" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_855" type="car_compact" depart="1672.79" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_856" type="car_suv" depart="1674.74" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_857" type="motorcycle" depart="1676.70" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="bike_50" type="bike" depart="1676.98" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_858" type="car_sedan" depart="1678.65" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_859" type="car_compact" depart="1680.61" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_860" type="car_sedan" depart="1682.56" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_861" type="van" depart="1684.52" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_862" type="car_sedan" depart="1686.47" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_863" type="car_compact" depart="1688.43" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_864" type="car_compact" depart="1690.39" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_865" type="car_suv" depart="1692.34" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_866" type="motorcycle" depart="1694.30" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_867" type="car_compact" depart="1696.25" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_868" type="car_sedan" depart="1698.21" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_869" type="car_suv" depart="1700.16" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_870" type="car_sedan" depart="1702.12" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_871" type="car_compact" depart="1704.07" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_872" type="car_suv" depart="1706.03" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_873" type="car_compact" depart="1707.98" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_874" type="motorcycle" depart="1709.94" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="bike_51" type="bike" depart="1710.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_875" type="car_sedan" depart="1711.89" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_876" type="motorcycle" depart="1713.85" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_877" type="car_compact" depart="1715.80" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_878" type="car_sedan" depart="1717.76" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_879" type="van" depart="1719.71" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_880" type="car_suv" depart="1721.67" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_881" type="car_suv" depart="1723.63" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_882" type="car_compact" depart="1725.58" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_883" type="car_sedan" depart="1727.54" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_884" type="van" depart="1729.49" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_885" type="car_sedan" depart="1731.45" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_886" type="car_suv" depart="1733.40" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_887" type="car_compact" depart="1735.36" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_888" type="car_sedan" depart="1737.31" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_889" type="van" depart="1739.27" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_890" type="van" depart="1741.22" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_891" type="car_sedan" depart="1743.18" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="bike_52" type="bike" depart="1744.02" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_892" type="car_suv" depart="1745.13" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_893" type="car_suv" depart="1747.09" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_894" type="car_sedan" depart="1749.04" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_895" type="car_sedan" depart="1751.00" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_896" type="car_sedan" depart="1752.96" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_897" type="car_compact" depart="1754.91" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_898" type="bus" depart="1756.87" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_899" type="car_compact" depart="1758.82" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_900" type="car_sedan" depart="1760.78" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_901" type="car_compact" depart="1762.73" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_902" type="car_sedan" depart="1764.69" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_903" type="car_compact" depart="1766.64" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_904" type="car_compact" depart="1768.60" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_905" type="car_sedan" depart="1770.55" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_906" type="car_sedan" depart="1772.51" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_907" type="car_sedan" depart="1774.46" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_908" type="motorcycle" depart="1776.42" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="bike_53" type="bike" depart="1777.54" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_909" type="car_sedan" depart="1778.37" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_910" type="car_sedan" depart="1780.33" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_911" type="car_sedan" depart="1782.28" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_912" type="van" depart="1784.24" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_913" type="car_sedan" depart="1786.20" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_914" type="car_compact" depart="1788.15" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_915" type="car_compact" depart="1790.11" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_916" type="car_suv" depart="1792.06" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_917" type="car_compact" depart="1794.02" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_918" type="bus" depart="1795.97" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_919" type="motorcycle" depart="1797.93" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_920" type="motorcycle" depart="1799.88" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_921" type="car_compact" depart="1801.84" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_922" type="car_compact" depart="1803.79" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_923" type="car_compact" depart="1805.75" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_924" type="car_compact" depart="1807.70" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_925" type="van" depart="1809.66" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="bike_54" type="bike" depart="1811.06" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_926" type="car_compact" depart="1811.61" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_927" type="car_compact" depart="1813.57" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_928" type="car_sedan" depart="1815.52" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_929" type="car_sedan" depart="1817.48" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_930" type="car_compact" depart="1819.44" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_931" type="car_suv" depart="1821.39" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_932" type="truck" depart="1823.35" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_933" type="motorcycle" depart="1825.30" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_934" type="car_sedan" depart="1827.26" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_935" type="bus" depart="1829.21" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_936" type="car_sedan" depart="1831.17" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_937" type="car_compact" depart="1833.12" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_938" type="car_sedan" depart="1835.08" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_939" type="bus" depart="1837.03" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_940" type="van" depart="1838.99" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_941" type="car_compact" depart="1840.94" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_942" type="car_sedan" depart="1842.90" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="bike_55" type="bike" depart="1844.58" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_943" type="van" depart="1844.85" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_944" type="car_compact" depart="1846.81" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_945" type="truck" depart="1848.77" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_946" type="truck" depart="1850.72" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_947" type="car_suv" depart="1852.68" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_948" type="car_compact" depart="1854.63" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_949" type="car_sedan" depart="1856.59" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_950" type="van" depart="1858.54" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_951" type="car_compact" depart="1860.50" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_952" type="motorcycle" depart="1862.45" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_953" type="car_compact" depart="1864.41" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_954" type="car_suv" depart="1866.36" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_955" type="car_sedan" depart="1868.32" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_956" type="car_sedan" depart="1870.27" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_957" type="car_compact" depart="1872.23" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_958" type="car_sedan" depart="1874.18" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_959" type="car_sedan" depart="1876.14" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="bike_56" type="bike" depart="1878.09" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_960" type="car_sedan" depart="1878.09" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_961" type="car_suv" depart="1880.05" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_962" type="van" depart="1882.01" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_963" type="car_compact" depart="1883.96" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_964" type="car_sedan" depart="1885.92" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_965" type="bus" depart="1887.87" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_966" type="car_compact" depart="1889.83" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_967" type="car_compact" depart="1891.78" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_968" type="motorcycle" depart="1893.74" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_969" type="car_compact" depart="1895.69" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_970" type="car_suv" depart="1897.65" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_971" type="car_suv" depart="1899.60" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_972" type="truck" depart="1901.56" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_973" type="car_suv" depart="1903.51" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_974" type="car_compact" depart="1905.47" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_975" type="car_compact" depart="1907.42" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_976" type="motorcycle" depart="1909.38" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_977" type="car_compact" depart="1911.33" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="bike_57" type="bike" depart="1911.61" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_978" type="car_compact" depart="1913.29" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_979" type="car_suv" depart="1915.25" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_980" type="motorcycle" depart="1917.20" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_981" type="car_compact" depart="1919.16" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_982" type="van" depart="1921.11" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_983" type="car_suv" depart="1923.07" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_984" type="van" depart="1925.02" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_985" type="car_compact" depart="1926.98" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_986" type="car_compact" depart="1928.93" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_987" type="motorcycle" depart="1930.89" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_988" type="van" depart="1932.84" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_989" type="car_suv" depart="1934.80" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_990" type="car_sedan" depart="1936.75" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_991" type="car_compact" depart="1938.71" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_992" type="car_sedan" depart="1940.66" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_993" type="car_compact" depart="1942.62" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_994" type="car_sedan" depart="1944.58" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="bike_58" type="bike" depart="1945.13" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_995" type="car_suv" depart="1946.53" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_996" type="car_compact" depart="1948.49" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_997" type="van" depart="1950.44" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_998" type="car_compact" depart="1952.40" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_999" type="motorcycle" depart="1954.35" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1000" type="car_sedan" depart="1956.31" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1001" type="car_sedan" depart="1958.26" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1002" type="van" depart="1960.22" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1003" type="car_compact" depart="1962.17" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1004" type="motorcycle" depart="1964.13" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1005" type="car_sedan" depart="1966.08" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1006" type="car_compact" depart="1968.04" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1007" type="van" depart="1969.99" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1008" type="car_compact" depart="1971.95" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1009" type="car_sedan" depart="1973.90" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1010" type="car_compact" depart="1975.86" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1011" type="car_sedan" depart="1977.82" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_59" type="bike" depart="1978.65" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1012" type="car_compact" depart="1979.77" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1013" type="car_compact" depart="1981.73" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1014" type="car_compact" depart="1983.68" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1015" type="car_suv" depart="1985.64" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1016" type="van" depart="1987.59" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1017" type="car_suv" depart="1989.55" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_1018" type="motorcycle" depart="1991.50" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1019" type="motorcycle" depart="1993.46" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1020" type="truck" depart="1995.41" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1021" type="car_compact" depart="1997.37" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1022" type="car_sedan" depart="1999.32" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1023" type="car_sedan" depart="2001.28" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1024" type="car_suv" depart="2003.23" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1025" type="car_compact" depart="2005.19" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1026" type="car_sedan" depart="2007.14" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1027" type="car_compact" depart="2009.10" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1028" type="car_sedan" depart="2011.06" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="bike_60" type="bike" depart="2012.17" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1029" type="car_compact" depart="2013.01" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1030" type="car_suv" depart="2014.97" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1031" type="car_sedan" depart="2016.92" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1032" type="motorcycle" depart="2018.88" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1033" type="car_compact" depart="2020.83" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1034" type="car_compact" depart="2022.79" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1035" type="car_compact" depart="2024.74" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1036" type="bus" depart="2026.70" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1037" type="car_suv" depart="2028.65" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1038" type="car_suv" depart="2030.61" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1039" type="car_sedan" depart="2032.56" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1040" type="car_compact" depart="2034.52" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1041" type="car_sedan" depart="2036.47" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1042" type="van" depart="2038.43" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1043" type="car_suv" depart="2040.39" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1044" type="car_suv" depart="2042.34" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1045" type="car_sedan" depart="2044.30" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="bike_61" type="bike" depart="2045.69" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1046" type="car_suv" depart="2046.25" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1047" type="car_suv" depart="2048.21" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1048" type="car_sedan" depart="2050.16" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1049" type="car_sedan" depart="2052.12" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1050" type="car_suv" depart="2054.07" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1051" type="car_suv" depart="2056.03" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1052" type="truck" depart="2057.98" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1053" type="motorcycle" depart="2059.94" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1054" type="car_compact" depart="2061.89" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1055" type="truck" depart="2063.85" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1056" type="car_suv" depart="2065.80" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1057" type="car_sedan" depart="2067.76" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1058" type="car_suv" depart="2069.71" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1059" type="car_compact" depart="2071.67" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1060" type="car_sedan" depart="2073.63" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1061" type="motorcycle" depart="2075.58" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1062" type="car_sedan" depart="2077.54" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="bike_62" type="bike" depart="2079.21" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1063" type="van" depart="2079.49" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1064" type="car_sedan" depart="2081.45" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1065" type="car_compact" depart="2083.40" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1066" type="van" depart="2085.36" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1067" type="car_suv" depart="2087.31" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1068" type="motorcycle" depart="2089.27" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1069" type="car_compact" depart="2091.22" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1070" type="bus" depart="2093.18" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1071" type="car_sedan" depart="2095.13" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1072" type="car_compact" depart="2097.09" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1073" type="car_sedan" depart="2099.04" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1074" type="car_compact" depart="2101.00" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1075" type="car_sedan" depart="2102.96" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1076" type="car_sedan" depart="2104.91" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1077" type="car_sedan" depart="2106.87" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1078" type="car_suv" depart="2108.82" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1079" type="car_compact" depart="2110.78" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="bike_63" type="bike" depart="2112.73" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1080" type="motorcycle" depart="2112.73" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1081" type="motorcycle" depart="2114.69" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1082" type="car_sedan" depart="2116.64" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1083" type="car_suv" depart="2118.60" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1084" type="truck" depart="2120.55" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1085" type="car_suv" depart="2122.51" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1086" type="car_sedan" depart="2124.46" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1087" type="car_compact" depart="2126.42" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1088" type="car_sedan" depart="2128.37" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1089" type="bus" depart="2130.33" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1090" type="car_sedan" depart="2132.28" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1091" type="car_sedan" depart="2134.24" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1092" type="car_sedan" depart="2136.20" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1093" type="van" depart="2138.15" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1094" type="car_sedan" depart="2140.11" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1095" type="motorcycle" depart="2142.06" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1096" type="motorcycle" depart="2144.02" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1097" type="bus" depart="2145.97" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="bike_64" type="bike" depart="2146.25" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1098" type="motorcycle" depart="2147.93" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1099" type="car_sedan" depart="2149.88" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1100" type="car_compact" depart="2151.84" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1101" type="car_compact" depart="2153.79" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1102" type="truck" depart="2155.75" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1103" type="truck" depart="2157.70" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1104" type="van" depart="2159.66" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1105" type="car_suv" depart="2161.61" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1106" type="truck" depart="2163.57" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1107" type="car_suv" depart="2165.52" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1108" type="car_compact" depart="2167.48" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1109" type="car_sedan" depart="2169.44" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1110" type="motorcycle" depart="2171.39" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1111" type="motorcycle" depart="2173.35" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1112" type="car_suv" depart="2175.30" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1113" type="car_compact" depart="2177.26" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1114" type="car_compact" depart="2179.21" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="bike_65" type="bike" depart="2179.77" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1115" type="car_compact" depart="2181.17" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1116" type="car_suv" depart="2183.12" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1117" type="van" depart="2185.08" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1118" type="car_compact" depart="2187.03" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1119" type="motorcycle" depart="2188.99" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_1120" type="car_compact" depart="2190.94" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1121" type="car_compact" depart="2192.90" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1122" type="car_sedan" depart="2194.85" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1123" type="car_compact" depart="2196.81" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1124" type="motorcycle" depart="2198.77" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1125" type="car_compact" depart="2200.72" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1126" type="motorcycle" depart="2202.68" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1127" type="truck" depart="2204.63" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1128" type="car_sedan" depart="2206.59" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_1129" type="bus" depart="2208.54" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1130" type="car_compact" depart="2210.50" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1131" type="car_suv" depart="2212.45" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="bike_66" type="bike" depart="2213.29" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1132" type="car_suv" depart="2214.41" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1133" type="truck" depart="2216.36" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1134" type="car_compact" depart="2218.32" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1135" type="car_compact" depart="2220.27" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1136" type="van" depart="2222.23" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1137" type="truck" depart="2224.18" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1138" type="car_sedan" depart="2226.14" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1139" type="car_compact" depart="2228.09" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1140" type="car_compact" depart="2230.05" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1141" type="motorcycle" depart="2232.01" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1142" type="bus" depart="2233.96" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1143" type="car_compact" depart="2235.92" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1144" type="car_suv" depart="2237.87" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1145" type="motorcycle" depart="2239.83" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1146" type="motorcycle" depart="2241.78" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1147" type="car_compact" depart="2243.74" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1148" type="car_suv" depart="2245.69" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="bike_67" type="bike" depart="2246.81" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1149" type="car_sedan" depart="2247.65" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1150" type="car_sedan" depart="2249.60" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1151" type="car_sedan" depart="2251.56" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1152" type="car_compact" depart="2253.51" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1153" type="car_sedan" depart="2255.47" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1154" type="motorcycle" depart="2257.42" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1155" type="car_sedan" depart="2259.38" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1156" type="car_suv" depart="2261.33" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1157" type="car_compact" depart="2263.29" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1158" type="car_sedan" depart="2265.25" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1159" type="car_sedan" depart="2267.20" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1160" type="bus" depart="2269.16" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1161" type="car_suv" depart="2271.11" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1162" type="car_compact" depart="2273.07" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1163" type="car_sedan" depart="2275.02" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1164" type="car_sedan" depart="2276.98" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1165" type="car_compact" depart="2278.93" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="bike_68" type="bike" depart="2280.33" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1166" type="car_suv" depart="2280.89" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1167" type="car_suv" depart="2282.84" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1168" type="car_compact" depart="2284.80" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_1169" type="car_compact" depart="2286.75" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1170" type="car_sedan" depart="2288.71" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1171" type="car_suv" depart="2290.66" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1172" type="car_compact" depart="2292.62" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1173" type="van" depart="2294.58" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1174" type="bus" depart="2296.53" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1175" type="car_sedan" depart="2298.49" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1176" type="car_sedan" depart="2300.44" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1177" type="car_sedan" depart="2302.40" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1178" type="car_compact" depart="2304.35" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1179" type="bus" depart="2306.31" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1180" type="car_compact" depart="2308.26" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1181" type="truck" depart="2310.22" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1182" type="van" depart="2312.17" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="bike_69" type="bike" depart="2313.85" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1183" type="motorcycle" depart="2314.13" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1184" type="car_suv" depart="2316.08" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1185" type="car_sedan" depart="2318.04" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1186" type="van" depart="2319.99" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1187" type="car_compact" depart="2321.95" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1188" type="car_compact" depart="2323.90" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1189" type="car_sedan" depart="2325.86" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1190" type="truck" depart="2327.82" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1191" type="car_suv" depart="2329.77" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1192" type="motorcycle" depart="2331.73" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1193" type="car_sedan" depart="2333.68" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1194" type="car_compact" depart="2335.64" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1195" type="truck" depart="2337.59" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1196" type="car_compact" depart="2339.55" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1197" type="car_sedan" depart="2341.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1198" type="car_sedan" depart="2343.46" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1199" type="truck" depart="2345.41" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="bike_70" type="bike" depart="2347.37" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1200" type="car_sedan" depart="2347.37" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1201" type="car_suv" depart="2349.32" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1202" type="car_compact" depart="2351.28" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1203" type="car_suv" depart="2353.23" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1204" type="car_compact" depart="2355.19" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1205" type="car_compact" depart="2357.14" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1206" type="car_compact" depart="2359.10" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1207" type="car_compact" depart="2361.06" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1208" type="car_sedan" depart="2363.01" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1209" type="car_suv" depart="2364.97" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1210" type="van" depart="2366.92" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1211" type="car_compact" depart="2368.88" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1212" type="car_suv" depart="2370.83" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1213" type="car_sedan" depart="2372.79" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1214" type="car_sedan" depart="2374.74" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1215" type="car_sedan" depart="2376.70" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1216" type="car_sedan" depart="2378.65" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1217" type="car_sedan" depart="2380.61" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="bike_71" type="bike" depart="2380.89" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1218" type="car_compact" depart="2382.56" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1219" type="car_compact" depart="2384.52" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1220" type="van" depart="2386.47" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1221" type="car_sedan" depart="2388.43" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1222" type="car_compact" depart="2390.39" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1223" type="van" depart="2392.34" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1224" type="motorcycle" depart="2394.30" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1225" type="car_suv" depart="2396.25" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1226" type="car_sedan" depart="2398.21" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1227" type="car_compact" depart="2400.16" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1228" type="car_suv" depart="2402.12" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1229" type="car_sedan" depart="2404.07" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1230" type="car_suv" depart="2406.03" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1231" type="car_sedan" depart="2407.98" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1232" type="van" depart="2409.94" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1233" type="car_compact" depart="2411.89" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1234" type="car_sedan" depart="2413.85" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="bike_72" type="bike" depart="2414.41" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1235" type="car_compact" depart="2415.80" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1236" type="motorcycle" depart="2417.76" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1237" type="car_compact" depart="2419.71" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1238" type="car_sedan" depart="2421.67" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1239" type="motorcycle" depart="2423.63" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1240" type="car_suv" depart="2425.58" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1241" type="car_compact" depart="2427.54" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1242" type="car_sedan" depart="2429.49" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1243" type="car_suv" depart="2431.45" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1244" type="car_suv" depart="2433.40" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1245" type="car_compact" depart="2435.36" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1246" type="car_sedan" depart="2437.31" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1247" type="car_sedan" depart="2439.27" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1248" type="car_suv" depart="2441.22" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1249" type="bus" depart="2443.18" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1250" type="car_suv" depart="2445.13" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1251" type="bus" depart="2447.09" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="bike_73" type="bike" depart="2447.93" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1252" type="car_suv" depart="2449.04" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1253" type="van" depart="2451.00" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1254" type="motorcycle" depart="2452.95" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1255" type="motorcycle" depart="2454.91" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1256" type="car_compact" depart="2456.87" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1257" type="van" depart="2458.82" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1258" type="car_compact" depart="2460.78" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1259" type="motorcycle" depart="2462.73" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1260" type="car_sedan" depart="2464.69" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1261" type="car_compact" depart="2466.64" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1262" type="car_compact" depart="2468.60" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1263" type="car_sedan" depart="2470.55" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_1264" type="car_compact" depart="2472.51" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1265" type="car_sedan" depart="2474.46" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1266" type="car_sedan" depart="2476.42" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1267" type="truck" depart="2478.37" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1268" type="car_suv" depart="2480.33" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="bike_74" type="bike" depart="2481.45" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1269" type="car_compact" depart="2482.28" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1270" type="van" depart="2484.24" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1271" type="car_compact" depart="2486.20" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1272" type="car_compact" depart="2488.15" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1273" type="car_sedan" depart="2490.11" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1274" type="car_sedan" depart="2492.06" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1275" type="bus" depart="2494.02" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1276" type="motorcycle" depart="2495.97" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1277" type="car_sedan" depart="2497.93" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1278" type="car_suv" depart="2499.88" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1279" type="car_sedan" depart="2501.84" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1280" type="motorcycle" depart="2503.79" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1281" type="car_suv" depart="2505.75" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1282" type="car_suv" depart="2507.70" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1283" type="car_compact" depart="2509.66" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1284" type="car_sedan" depart="2511.61" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1285" type="car_sedan" depart="2513.57" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="bike_75" type="bike" depart="2514.97" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1286" type="motorcycle" depart="2515.52" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1287" type="car_suv" depart="2517.48" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1288" type="bus" depart="2519.44" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1289" type="car_compact" depart="2521.39" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1290" type="car_compact" depart="2523.35" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1291" type="motorcycle" depart="2525.30" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1292" type="car_suv" depart="2527.26" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1293" type="car_sedan" depart="2529.21" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1294" type="car_suv" depart="2531.17" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1295" type="car_sedan" depart="2533.12" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1296" type="car_suv" depart="2535.08" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1297" type="car_suv" depart="2537.03" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1298" type="car_sedan" depart="2538.99" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1299" type="car_sedan" depart="2540.94" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1300" type="bus" depart="2542.90" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1301" type="car_sedan" depart="2544.85" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1302" type="car_compact" depart="2546.81" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="bike_76" type="bike" depart="2548.49" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1303" type="car_compact" depart="2548.77" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1304" type="car_compact" depart="2550.72" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1305" type="car_suv" depart="2552.68" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1306" type="car_compact" depart="2554.63" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_1307" type="car_compact" depart="2556.59" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1308" type="van" depart="2558.54" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1309" type="car_sedan" depart="2560.50" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1310" type="car_suv" depart="2562.45" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1311" type="car_sedan" depart="2564.41" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1312" type="motorcycle" depart="2566.36" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1313" type="car_sedan" depart="2568.32" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1314" type="car_compact" depart="2570.27" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1315" type="car_compact" depart="2572.23" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1316" type="car_sedan" depart="2574.18" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1317" type="van" depart="2576.14" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1318" type="car_sedan" depart="2578.09" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1319" type="car_suv" depart="2580.05" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="bike_77" type="bike" depart="2582.01" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1320" type="truck" depart="2582.01" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1321" type="car_sedan" depart="2583.96" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_1322" type="car_compact" depart="2585.92" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1323" type="car_compact" depart="2587.87" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1324" type="car_compact" depart="2589.83" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1325" type="car_suv" depart="2591.78" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1326" type="car_sedan" depart="2593.74" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1327" type="bus" depart="2595.69" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1328" type="motorcycle" depart="2597.65" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1329" type="van" depart="2599.60" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_1330" type="car_sedan" depart="2601.56" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1331" type="car_sedan" depart="2603.51" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1332" type="bus" depart="2605.47" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1333" type="van" depart="2607.42" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1334" type="van" depart="2609.38" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1335" type="car_sedan" depart="2611.33" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1336" type="car_compact" depart="2613.29" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1337" type="car_compact" depart="2615.25" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="bike_78" type="bike" depart="2615.53" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1338" type="car_suv" depart="2617.20" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1339" type="motorcycle" depart="2619.16" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1340" type="car_sedan" depart="2621.11" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1341" type="car_suv" depart="2623.07" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1342" type="car_compact" depart="2625.02" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1343" type="car_compact" depart="2626.98" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1344" type="car_compact" depart="2628.93" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1345" type="car_compact" depart="2630.89" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1346" type="car_sedan" depart="2632.84" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_1347" type="car_suv" depart="2634.80" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1348" type="car_sedan" depart="2636.75" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1349" type="car_suv" depart="2638.71" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1350" type="car_sedan" depart="2640.66" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1351" type="car_sedan" depart="2642.62" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1352" type="car_suv" depart="2644.58" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1353" type="car_compact" depart="2646.53" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1354" type="car_sedan" depart="2648.49" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="bike_79" type="bike" depart="2649.04" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1355" type="car_sedan" depart="2650.44" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1356" type="car_sedan" depart="2652.40" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1357" type="car_suv" depart="2654.35" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1358" type="car_sedan" depart="2656.31" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1359" type="car_compact" depart="2658.26" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1360" type="car_compact" depart="2660.22" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1361" type="car_compact" depart="2662.17" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_1362" type="car_sedan" depart="2664.13" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1363" type="car_compact" depart="2666.08" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1364" type="car_suv" depart="2668.04" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1365" type="truck" depart="2669.99" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1366" type="car_compact" depart="2671.95" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1367" type="car_compact" depart="2673.90" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1368" type="car_sedan" depart="2675.86" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1369" type="car_suv" depart="2677.82" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1370" type="car_suv" depart="2679.77" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1371" type="car_sedan" depart="2681.73" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="bike_80" type="bike" depart="2682.56" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1372" type="car_compact" depart="2683.68" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1373" type="car_compact" depart="2685.64" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1374" type="car_compact" depart="2687.59" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1375" type="car_suv" depart="2689.55" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1376" type="car_sedan" depart="2691.50" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_1377" type="car_compact" depart="2693.46" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1378" type="car_compact" depart="2695.41" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1379" type="bus" depart="2697.37" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1380" type="car_sedan" depart="2699.32" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1381" type="car_compact" depart="2701.28" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1382" type="car_sedan" depart="2703.23" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1383" type="car_compact" depart="2705.19" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1384" type="motorcycle" depart="2707.14" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1385" type="car_compact" depart="2709.10" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1386" type="car_suv" depart="2711.06" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1387" type="car_compact" depart="2713.01" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_1388" type="car_sedan" depart="2714.97" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="bike_81" type="bike" depart="2716.08" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1389" type="car_compact" depart="2716.92" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1390" type="car_suv" depart="2718.88" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1391" type="car_sedan" depart="2720.83" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1392" type="motorcycle" depart="2722.79" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1393" type="car_sedan" depart="2724.74" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1394" type="car_compact" depart="2726.70" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1395" type="car_compact" depart="2728.65" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1396" type="car_compact" depart="2730.61" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1397" type="car_compact" depart="2732.56" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1398" type="truck" depart="2734.52" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1399" type="car_compact" depart="2736.47" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1400" type="car_sedan" depart="2738.43" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1401" type="car_sedan" depart="2740.39" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1402" type="van" depart="2742.34" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1403" type="car_compact" depart="2744.30" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1404" type="car_compact" depart="2746.25" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1405" type="car_compact" depart="2748.21" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="bike_82" type="bike" depart="2749.60" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1406" type="car_compact" depart="2750.16" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1407" type="bus" depart="2752.12" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1408" type="car_compact" depart="2754.07" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1409" type="car_suv" depart="2756.03" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1410" type="car_sedan" depart="2757.98" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1411" type="car_compact" depart="2759.94" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1412" type="car_sedan" depart="2761.89" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1413" type="car_suv" depart="2763.85" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1414" type="car_compact" depart="2765.80" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1415" type="car_compact" depart="2767.76" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1416" type="van" depart="2769.71" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1417" type="motorcycle" depart="2771.67" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1418" type="motorcycle" depart="2773.63" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1419" type="car_compact" depart="2775.58" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1420" type="car_suv" depart="2777.54" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1421" type="car_compact" depart="2779.49" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1422" type="car_suv" depart="2781.45" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="bike_83" type="bike" depart="2783.12" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1423" type="car_suv" depart="2783.40" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1424" type="van" depart="2785.36" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1425" type="car_sedan" depart="2787.31" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1426" type="car_suv" depart="2789.27" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1427" type="car_suv" depart="2791.22" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1428" type="car_compact" depart="2793.18" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1429" type="bus" depart="2795.13" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1430" type="motorcycle" depart="2797.09" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1431" type="car_compact" depart="2799.04" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1432" type="car_suv" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1433" type="motorcycle" depart="2802.95" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1434" type="car_compact" depart="2804.91" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1435" type="car_suv" depart="2806.87" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1436" type="motorcycle" depart="2808.82" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1437" type="car_sedan" depart="2810.78" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1438" type="car_suv" depart="2812.73" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1439" type="car_compact" depart="2814.69" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="bike_84" type="bike" depart="2816.64" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1440" type="car_sedan" depart="2816.64" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1441" type="car_compact" depart="2818.60" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1442" type="car_sedan" depart="2820.55" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_1443" type="bus" depart="2822.51" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1444" type="car_suv" depart="2824.46" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1445" type="car_sedan" depart="2826.42" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1446" type="car_sedan" depart="2828.37" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1447" type="van" depart="2830.33" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1448" type="car_compact" depart="2832.28" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1449" type="bus" depart="2834.24" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1450" type="car_compact" depart="2836.20" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1451" type="car_sedan" depart="2838.15" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1452" type="car_suv" depart="2840.11" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1453" type="car_compact" depart="2842.06" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1454" type="car_compact" depart="2844.02" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1455" type="motorcycle" depart="2845.97" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1456" type="car_compact" depart="2847.93" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1457" type="car_sedan" depart="2849.88" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="bike_85" type="bike" depart="2850.16" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1458" type="van" depart="2851.84" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1459" type="motorcycle" depart="2853.79" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1460" type="car_compact" depart="2855.75" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1461" type="car_suv" depart="2857.70" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1462" type="van" depart="2859.66" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1463" type="car_suv" depart="2861.61" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1464" type="car_sedan" depart="2863.57" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1465" type="motorcycle" depart="2865.52" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1466" type="car_sedan" depart="2867.48" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1467" type="car_compact" depart="2869.44" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1468" type="car_compact" depart="2871.39" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1469" type="bus" depart="2873.35" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1470" type="motorcycle" depart="2875.30" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1471" type="car_compact" depart="2877.26" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1472" type="car_compact" depart="2879.21" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1473" type="car_compact" depart="2881.17" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1474" type="car_sedan" depart="2883.12" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="bike_86" type="bike" depart="2883.68" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1475" type="car_compact" depart="2885.08" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1476" type="van" depart="2887.03" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1477" type="car_sedan" depart="2888.99" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1478" type="motorcycle" depart="2890.94" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_1479" type="bus" depart="2892.90" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1480" type="car_compact" depart="2894.85" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1481" type="car_compact" depart="2896.81" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1482" type="car_compact" depart="2898.76" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1483" type="car_sedan" depart="2900.72" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_1484" type="car_sedan" depart="2902.68" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1485" type="car_compact" depart="2904.63" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1486" type="car_sedan" depart="2906.59" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1487" type="car_compact" depart="2908.54" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1488" type="car_compact" depart="2910.50" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1489" type="bus" depart="2912.45" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1490" type="car_compact" depart="2914.41" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1491" type="car_sedan" depart="2916.36" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="bike_87" type="bike" depart="2917.20" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1492" type="car_sedan" depart="2918.32" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_1493" type="car_compact" depart="2920.27" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1494" type="car_compact" depart="2922.23" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1495" type="car_compact" depart="2924.18" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1496" type="car_compact" depart="2926.14" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1497" type="car_compact" depart="2928.09" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1498" type="car_sedan" depart="2930.05" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1499" type="car_sedan" depart="2932.01" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1500" type="car_compact" depart="2933.96" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1501" type="car_suv" depart="2935.92" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1502" type="car_compact" depart="2937.87" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1503" type="car_suv" depart="2939.83" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1504" type="car_suv" depart="2941.78" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1505" type="car_sedan" depart="2943.74" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1506" type="car_sedan" depart="2945.69" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1507" type="car_compact" depart="2947.65" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1508" type="car_suv" depart="2949.60" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="bike_88" type="bike" depart="2950.72" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_1509" type="car_compact" depart="2951.56" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1510" type="car_compact" depart="2953.51" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1511" type="van" depart="2955.47" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1512" type="motorcycle" depart="2957.42" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1513" type="truck" depart="2959.38" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1514" type="car_compact" depart="2961.33" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1515" type="car_suv" depart="2963.29" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1516" type="car_compact" depart="2965.25" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1517" type="car_compact" depart="2967.20" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1518" type="car_sedan" depart="2969.16" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1519" type="car_compact" depart="2971.11" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1520" type="car_suv" depart="2973.07" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1521" type="motorcycle" depart="2975.02" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1522" type="car_compact" depart="2976.98" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1523" type="car_suv" depart="2978.93" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1524" type="car_sedan" depart="2980.89" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1525" type="motorcycle" depart="2982.84" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="bike_89" type="bike" depart="2984.24" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1526" type="car_compact" depart="2984.80" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1527" type="car_sedan" depart="2986.75" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1528" type="car_compact" depart="2988.71" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1529" type="car_compact" depart="2990.66" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1530" type="car_compact" depart="2992.62" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1531" type="car_compact" depart="2994.58" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1532" type="car_sedan" depart="2996.53" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1533" type="motorcycle" depart="2998.49" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1534" type="motorcycle" depart="3000.44" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1535" type="motorcycle" depart="3002.40" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1536" type="car_compact" depart="3004.35" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1537" type="car_sedan" depart="3006.31" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1538" type="car_compact" depart="3008.26" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1539" type="car_suv" depart="3010.22" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1540" type="car_compact" depart="3012.17" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1541" type="motorcycle" depart="3014.13" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1542" type="car_compact" depart="3016.08" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="bike_90" type="bike" depart="3017.76" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1543" type="car_compact" depart="3018.04" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1544" type="motorcycle" depart="3019.99" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1545" type="car_sedan" depart="3021.95" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1546" type="van" depart="3023.90" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1547" type="car_suv" depart="3025.86" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1548" type="car_sedan" depart="3027.82" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1549" type="car_sedan" depart="3029.77" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1550" type="car_sedan" depart="3031.73" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1551" type="car_sedan" depart="3033.68" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1552" type="car_suv" depart="3035.64" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1553" type="car_compact" depart="3037.59" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1554" type="car_sedan" depart="3039.55" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1555" type="van" depart="3041.50" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1556" type="truck" depart="3043.46" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1557" type="car_compact" depart="3045.41" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1558" type="car_sedan" depart="3047.37" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1559" type="car_sedan" depart="3049.32" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="bike_91" type="bike" depart="3051.28" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1560" type="motorcycle" depart="3051.28" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1561" type="car_sedan" depart="3053.23" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1562" type="truck" depart="3055.19" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1563" type="van" depart="3057.14" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1564" type="car_compact" depart="3059.10" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1565" type="car_compact" depart="3061.06" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1566" type="motorcycle" depart="3063.01" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1567" type="car_compact" depart="3064.97" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1568" type="car_suv" depart="3066.92" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1569" type="car_sedan" depart="3068.88" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1570" type="van" depart="3070.83" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1571" type="car_compact" depart="3072.79" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1572" type="car_sedan" depart="3074.74" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1573" type="car_sedan" depart="3076.70" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1574" type="car_sedan" depart="3078.65" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1575" type="car_sedan" depart="3080.61" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1576" type="car_sedan" depart="3082.56" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1577" type="car_sedan" depart="3084.52" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="bike_92" type="bike" depart="3084.80" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1578" type="car_compact" depart="3086.47" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1579" type="car_sedan" depart="3088.43" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1580" type="motorcycle" depart="3090.39" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1581" type="car_compact" depart="3092.34" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1582" type="car_suv" depart="3094.30" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1583" type="car_suv" depart="3096.25" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1584" type="van" depart="3098.21" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1585" type="motorcycle" depart="3100.16" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1586" type="car_compact" depart="3102.12" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1587" type="car_sedan" depart="3104.07" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1588" type="car_sedan" depart="3106.03" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1589" type="car_compact" depart="3107.98" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1590" type="car_sedan" depart="3109.94" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1591" type="bus" depart="3111.89" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1592" type="car_suv" depart="3113.85" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1593" type="car_compact" depart="3115.80" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1594" type="car_sedan" depart="3117.76" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="bike_93" type="bike" depart="3118.32" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1595" type="car_compact" depart="3119.71" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </vehicle>
    <vehicle id="veh_1596" type="car_compact" depart="3121.67" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1597" type="car_sedan" depart="3123.63" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1598" type="car_sedan" depart="3125.58" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in" />
    </vehicle>
    <vehicle id="veh_1599" type="car_sedan" depart="3127.54" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1600" type="car_compact" depart="3129.49" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1601" type="van" depart="3131.45" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1602" type="car_compact" depart="3133.40" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1603" type="car_sedan" depart="3135.36" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1604" type="motorcycle" depart="3137.31" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1605" type="van" depart="3139.27" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1606" type="car_compact" depart="3141.22" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1607" type="van" depart="3143.18" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1608" type="car_suv" depart="3145.13" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1609" type="car_compact" depart="3147.09" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1610" type="car_sedan" depart="3149.04" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1611" type="car_suv" depart="3151.00" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="bike_94" type="bike" depart="3151.84" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1612" type="truck" depart="3152.95" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1613" type="car_sedan" depart="3154.91" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1614" type="bus" depart="3156.87" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1615" type="motorcycle" depart="3158.82" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1616" type="van" depart="3160.78" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1617" type="car_compact" depart="3162.73" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1618" type="car_sedan" depart="3164.69" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1619" type="car_compact" depart="3166.64" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1620" type="car_suv" depart="3168.60" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1621" type="car_suv" depart="3170.55" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1622" type="car_sedan" depart="3172.51" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1623" type="motorcycle" depart="3174.46" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1624" type="car_sedan" depart="3176.42" departLane="best" departSpeed="max">
        <route edges="ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1625" type="car_compact" depart="3178.37" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1626" type="truck" depart="3180.33" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1627" type="car_suv" depart="3182.28" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1628" type="car_sedan" depart="3184.24" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="bike_95" type="bike" depart="3185.36" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1629" type="motorcycle" depart="3186.20" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1630" type="car_sedan" depart="3188.15" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1631" type="car_sedan" depart="3190.11" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1632" type="car_suv" depart="3192.06" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1633" type="car_suv" depart="3194.02" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1634" type="truck" depart="3195.97" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in" />
    </vehicle>
    <vehicle id="veh_1635" type="motorcycle" depart="3197.93" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1636" type="car_suv" depart="3199.88" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1637" type="car_compact" depart="3201.84" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1638" type="car_suv" depart="3203.79" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1639" type="motorcycle" depart="3205.75" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1640" type="car_sedan" depart="3207.70" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1641" type="car_suv" depart="3209.66" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1642" type="car_compact" depart="3211.61" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1643" type="motorcycle" depart="3213.57" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1644" type="car_suv" depart="3215.52" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1645" type="car_suv" depart="3217.48" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="bike_96" type="bike" depart="3218.88" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1646" type="bus" depart="3219.44" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1647" type="car_sedan" depart="3221.39" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1648" type="car_sedan" depart="3223.35" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1649" type="car_suv" depart="3225.30" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1650" type="car_compact" depart="3227.26" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1651" type="car_sedan" depart="3229.21" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1652" type="car_compact" depart="3231.17" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1653" type="car_suv" depart="3233.12" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1654" type="car_sedan" depart="3235.08" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1655" type="car_suv" depart="3237.03" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1656" type="car_sedan" depart="3238.99" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1657" type="car_sedan" depart="3240.94" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1658" type="motorcycle" depart="3242.90" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1659" type="car_sedan" depart="3244.85" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1660" type="car_sedan" depart="3246.81" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1661" type="car_sedan" depart="3248.76" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1662" type="car_sedan" depart="3250.72" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="bike_97" type="bike" depart="3252.40" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_1663" type="car_compact" depart="3252.68" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1664" type="bus" depart="3254.63" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1665" type="van" depart="3256.59" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0" />
    </vehicle>
    <vehicle id="veh_1666" type="van" depart="3258.54" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1667" type="car_sedan" depart="3260.50" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1668" type="car_sedan" depart="3262.45" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </vehicle>
    <vehicle id="veh_1669" type="car_compact" depart="3264.41" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1670" type="car_compact" depart="3266.36" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1671" type="bus" depart="3268.32" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1672" type="car_compact" depart="3270.27" departLane="best" departSpeed="max">
        <route edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_1673" type="car_compact" depart="3272.23" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1674" type="car_sedan" depart="3274.18" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1675" type="van" depart="3276.14" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1676" type="motorcycle" depart="3278.09" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="veh_1677" type="car_sedan" depart="3280.05" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1678" type="car_compact" depart="3282.01" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1679" type="car_compact" depart="3283.96" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="bike_98" type="bike" depart="3285.92" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1680" type="car_compact" depart="3285.92" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1681" type="car_sedan" depart="3287.87" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1682" type="motorcycle" depart="3289.83" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1683" type="car_sedan" depart="3291.78" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1684" type="car_suv" depart="3293.74" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0" />
    </vehicle>
    <vehicle id="veh_1685" type="car_compact" depart="3295.69" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1686" type="car_sedan" depart="3297.65" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1687" type="van" depart="3299.60" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1688" type="bus" depart="3301.56" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1689" type="bus" depart="3303.51" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1690" type="car_compact" depart="3305.47" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1691" type="car_suv" depart="3307.42" departLane="best" departSpeed="max">
        <route edges="T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1692" type="car_compact" depart="3309.38" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1693" type="car_sedan" depart="3311.33" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1694" type="car_compact" depart="3313.29" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1695" type="car_compact" depart="3315.25" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1696" type="truck" depart="3317.20" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1697" type="truck" depart="3319.16" departLane="best" departSpeed="max">
        <route edges="ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="bike_99" type="bike" depart="3319.44" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1698" type="car_compact" depart="3321.11" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1699" type="motorcycle" depart="3323.07" departLane="best" departSpeed="max">
        <route edges="T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1700" type="car_sedan" depart="3325.02" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1701" type="car_compact" depart="3326.98" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1702" type="car_compact" depart="3328.93" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1703" type="car_compact" depart="3330.89" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1704" type="car_compact" depart="3332.84" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1705" type="motorcycle" depart="3334.80" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1706" type="car_sedan" depart="3336.75" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1707" type="car_sedan" depart="3338.71" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_1708" type="truck" depart="3340.66" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1709" type="car_compact" depart="3342.62" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1710" type="car_suv" depart="3344.57" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1711" type="car_compact" depart="3346.53" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1712" type="car_compact" depart="3348.49" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1713" type="car_suv" depart="3350.44" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1714" type="car_compact" depart="3352.40" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="bike_100" type="bike" depart="3352.96" departLane="best" departSpeed="max">
        <route edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1715" type="car_compact" depart="3354.35" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1716" type="car_sedan" depart="3356.31" departLane="best" departSpeed="max">
        <route edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1717" type="car_suv" depart="3358.26" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1718" type="car_sedan" depart="3360.22" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1719" type="motorcycle" depart="3362.17" departLane="best" departSpeed="max">
        <route edges="ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1720" type="car_sedan" depart="3364.13" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1721" type="car_compact" depart="3366.08" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1722" type="car_suv" depart="3368.04" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </vehicle>
    <vehicle id="veh_1723" type="car_compact" depart="3369.99" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1724" type="car_suv" depart="3371.95" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1725" type="car_compact" depart="3373.90" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1726" type="car_sedan" depart="3375.86" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1727" type="car_suv" depart="3377.82" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1728" type="car_compact" depart="3379.77" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1" />
    </vehicle>
    <vehicle id="veh_1729" type="truck" depart="3381.73" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1730" type="car_compact" depart="3383.68" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1731" type="car_sedan" depart="3385.64" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="bike_101" type="bike" depart="3386.47" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1732" type="car_compact" depart="3387.59" departLane="best" departSpeed="max">
        <route edges="ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1733" type="car_compact" depart="3389.55" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2" />
    </vehicle>
    <vehicle id="veh_1734" type="car_compact" depart="3391.50" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1735" type="car_compact" depart="3393.46" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1736" type="motorcycle" depart="3395.41" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1737" type="car_suv" depart="3397.37" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1738" type="car_sedan" depart="3399.32" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1739" type="car_sedan" depart="3401.28" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1740" type="car_suv" depart="3403.23" departLane="best" departSpeed="max">
        <route edges="T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1741" type="car_sedan" depart="3405.19" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1742" type="motorcycle" depart="3407.14" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1743" type="car_compact" depart="3409.10" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1744" type="bus" depart="3411.06" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1745" type="car_compact" depart="3413.01" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1746" type="car_compact" depart="3414.97" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1747" type="car_compact" depart="3416.92" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </vehicle>
    <vehicle id="veh_1748" type="motorcycle" depart="3418.88" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="bike_102" type="bike" depart="3419.99" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2" />
    </vehicle>
    <vehicle id="veh_1749" type="car_compact" depart="3420.83" departLane="best" departSpeed="max">
        <route edges="T2_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in" />
    </vehicle>
    <vehicle id="veh_1750" type="car_sedan" depart="3422.79" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1751" type="car_compact" depart="3424.74" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1752" type="van" depart="3426.70" departLane="best" departSpeed="max">
        <route edges="XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea" />
    </vehicle>
    <vehicle id="veh_1753" type="van" depart="3428.65" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1754" type="car_suv" depart="3430.61" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1755" type="van" depart="3432.56" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T0_0" />
    </vehicle>
    <vehicle id="veh_1756" type="car_compact" depart="3434.52" departLane="best" departSpeed="max">
        <route edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1757" type="car_sedan" depart="3436.47" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1758" type="motorcycle" depart="3438.43" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1759" type="car_compact" depart="3440.39" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1760" type="car_sedan" depart="3442.34" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1761" type="motorcycle" depart="3444.30" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </vehicle>
    <vehicle id="veh_1762" type="car_compact" depart="3446.25" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1763" type="car_sedan" depart="3448.21" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1764" type="car_suv" depart="3450.16" departLane="best" departSpeed="max">
        <route edges="XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1765" type="van" depart="3452.12" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </vehicle>
    <vehicle id="bike_103" type="bike" depart="3453.51" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1766" type="van" depart="3454.07" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out" />
    </vehicle>
    <vehicle id="veh_1767" type="car_sedan" depart="3456.03" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1768" type="car_sedan" depart="3457.98" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1769" type="car_suv" depart="3459.94" departLane="best" departSpeed="max">
        <route edges="ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1770" type="car_sedan" depart="3461.89" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1771" type="car_compact" depart="3463.85" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </vehicle>
    <vehicle id="veh_1772" type="car_compact" depart="3465.80" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </vehicle>
    <vehicle id="veh_1773" type="car_suv" depart="3467.76" departLane="best" departSpeed="max">
        <route edges="T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1774" type="car_suv" depart="3469.71" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1775" type="car_sedan" depart="3471.67" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1776" type="car_sedan" depart="3473.63" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1777" type="car_sedan" depart="3475.58" departLane="best" departSpeed="max">
        <route edges="T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </vehicle>
    <vehicle id="veh_1778" type="car_suv" depart="3477.54" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1779" type="car_compact" depart="3479.49" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1780" type="car_compact" depart="3481.45" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1781" type="bus" depart="3483.40" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1782" type="car_suv" depart="3485.36" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2" />
    </vehicle>
    <vehicle id="bike_104" type="bike" depart="3487.03" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1783" type="car_compact" depart="3487.31" departLane="best" departSpeed="max">
        <route edges="ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2" />
    </vehicle>
    <vehicle id="veh_1784" type="car_compact" depart="3489.27" departLane="best" departSpeed="max">
        <route edges="T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1785" type="car_compact" depart="3491.22" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1" />
    </vehicle>
    <vehicle id="veh_1786" type="car_compact" depart="3493.18" departLane="best" departSpeed="max">
        <route edges="T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </vehicle>
    <vehicle id="veh_1787" type="motorcycle" depart="3495.13" departLane="best" departSpeed="max">
        <route edges="T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1788" type="motorcycle" depart="3497.09" departLane="best" departSpeed="max">
        <route edges="T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1789" type="car_compact" depart="3499.04" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1790" type="car_suv" depart="3501.00" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1791" type="motorcycle" depart="3502.95" departLane="best" departSpeed="max">
        <route edges="XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1792" type="truck" depart="3504.91" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb" />
    </vehicle>
    <vehicle id="veh_1793" type="car_sedan" depart="3506.87" departLane="best" departSpeed="max">
        <route edges="T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1794" type="car_sedan" depart="3508.82" departLane="best" departSpeed="max">
        <route edges="ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1795" type="car_compact" depart="3510.78" departLane="best" departSpeed="max">
        <route edges="XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1796" type="car_sedan" depart="3512.73" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out" />
    </vehicle>
    <vehicle id="veh_1797" type="car_compact" depart="3514.69" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa" />
    </vehicle>
    <vehicle id="veh_1798" type="car_sedan" depart="3516.64" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="veh_1799" type="car_compact" depart="3518.60" departLane="best" departSpeed="max">
        <route edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in" />
    </vehicle>
    <vehicle id="bike_105" type="bike" depart="3520.55" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1800" type="truck" depart="3520.55" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1" />
    </vehicle>
    <vehicle id="veh_1801" type="car_suv" depart="3522.51" departLane="best" departSpeed="max">
        <route edges="T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1802" type="car_compact" depart="3524.46" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </vehicle>
    <vehicle id="veh_1803" type="car_sedan" depart="3526.42" departLane="best" departSpeed="max">
        <route edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1804" type="car_suv" depart="3528.37" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </vehicle>
    <vehicle id="veh_1805" type="car_suv" depart="3530.33" departLane="best" departSpeed="max">
        <route edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1" />
    </vehicle>
    <vehicle id="veh_1806" type="car_sedan" depart="3532.28" departLane="best" departSpeed="max">
        <route edges="T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1807" type="car_sedan" depart="3534.24" departLane="best" departSpeed="max">
        <route edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </vehicle>
    <vehicle id="veh_1808" type="car_suv" depart="3536.20" departLane="best" departSpeed="max">
        <route edges="T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </vehicle>
    <vehicle id="veh_1809" type="car_sedan" depart="3538.15" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </vehicle>
    <vehicle id="veh_1810" type="car_compact" depart="3540.11" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1811" type="car_sedan" depart="3542.06" departLane="best" departSpeed="max">
        <route edges="ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1812" type="truck" depart="3544.02" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
    <vehicle id="veh_1813" type="car_sedan" depart="3545.97" departLane="best" departSpeed="max">
        <route edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out" />
    </vehicle>
    <vehicle id="veh_1814" type="car_compact" depart="3547.93" departLane="best" departSpeed="max">
        <route edges="T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T2_2 T2_2_T2_1" />
    </vehicle>
    <vehicle id="veh_1815" type="car_compact" depart="3549.88" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1816" type="car_suv" depart="3551.84" departLane="best" departSpeed="max">
        <route edges="XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1817" type="car_suv" depart="3553.79" departLane="best" departSpeed="max">
        <route edges="T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="bike_106" type="bike" depart="3554.07" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1818" type="car_compact" depart="3555.75" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </vehicle>
    <vehicle id="veh_1819" type="car_sedan" depart="3557.70" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T3_1 T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1820" type="car_sedan" depart="3559.66" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T2_2 T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0" />
    </vehicle>
    <vehicle id="veh_1821" type="car_compact" depart="3561.61" departLane="best" departSpeed="max">
        <route edges="T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1822" type="van" depart="3563.57" departLane="best" departSpeed="max">
        <route edges="T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </vehicle>
    <vehicle id="veh_1823" type="van" depart="3565.52" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0 T1_0_T0_0 T0_0_T0_1 T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </vehicle>
    <vehicle id="veh_1824" type="van" depart="3567.48" departLane="best" departSpeed="max">
        <route edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1" />
    </vehicle>
    <vehicle id="veh_1825" type="car_suv" depart="3569.44" departLane="best" departSpeed="max">
        <route edges="T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </vehicle>
    <vehicle id="veh_1826" type="car_compact" depart="3571.39" departLane="best" departSpeed="max">
        <route edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb I_Eb_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </vehicle>
    <vehicle id="veh_1827" type="car_sedan" depart="3573.35" departLane="best" departSpeed="max">
        <route edges="T1_0_T0_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </vehicle>
    <vehicle id="veh_1828" type="car_suv" depart="3575.30" departLane="best" departSpeed="max">
        <route edges="T0_1_T0_0 T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L" />
    </vehicle>
    <vehicle id="veh_1829" type="car_sedan" depart="3577.26" departLane="best" departSpeed="max">
        <route edges="T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea O_Ea_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb ramp_O_Wb_XW_out XW_out_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in" />
    </vehicle>
    <vehicle id="veh_1830" type="car_suv" depart="3579.21" departLane="best" departSpeed="max">
        <route edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </vehicle>
    <vehicle id="veh_1831" type="car_suv" depart="3581.17" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0" />
    </vehicle>
    <vehicle id="veh_1832" type="car_sedan" depart="3583.12" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T1_0 T1_0_T1_1 T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </vehicle>
    <vehicle id="veh_1833" type="car_compact" depart="3585.08" departLane="best" departSpeed="max">
        <route edges="T2_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in ramp_XW_in_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out" />
    </vehicle>
    <vehicle id="veh_1834" type="car_compact" depart="3587.03" departLane="best" departSpeed="max">
        <route edges="T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0 T4_0_T3_0 T3_0_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa I_Wa_I_Wb I_Wb_I_W1 I_W1_I_N0 I_N0_I_N1 I_N1_I_E1 I_E1_I_Eb ramp_I_Eb_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </vehicle>
    <vehicle id="bike_107" type="bike" depart="3587.59" departLane="best" departSpeed="max">
        <route edges="T1_1_T0_1.L T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2 T4_2_T3_2" />
    </vehicle>
    <vehicle id="veh_1835" type="car_sedan" depart="3588.99" departLane="best" departSpeed="max">
        <route edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb" />
    </vehicle>
    <vehicle id="veh_1836" type="motorcycle" depart="3590.94" departLane="best" departSpeed="max">
        <route edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2 T1_2_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in" />
    </vehicle>
    <vehicle id="veh_1837" type="car_compact" depart="3592.90" departLane="best" departSpeed="max">
        <route edges="T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </vehicle>
    <vehicle id="veh_1838" type="car_compact" depart="3594.85" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_0 T3_0_T2_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_XE_in XE_in_XE_out ramp_XE_out_O_Eb O_Eb_O_E1 O_E1_O_N1 O_N1_O_N0 O_N0_O_W1 O_W1_O_Wb O_Wb_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </vehicle>
    <vehicle id="veh_1839" type="car_suv" depart="3596.81" departLane="best" departSpeed="max">
        <route edges="T3_1_T3_2 T3_2_T4_2 T4_2_T4_1 T4_1_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in XE_in_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </vehicle>
    <vehicle id="veh_1840" type="car_compact" depart="3598.76" departLane="best" departSpeed="max">
        <route edges="XW_in_XW_out ramp_XW_out_O_Wa O_Wa_O_W0 O_W0_O_S0 O_S0_O_S1 O_S1_O_E0 O_E0_O_Ea ramp_O_Ea_XE_out XE_out_XE_in ramp_XE_in_I_Ea I_Ea_I_E0 I_E0_I_S1 I_S1_I_S0 I_S0_I_W0 I_W0_I_Wa ramp_I_Wa_XW_in XW_in_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0" />
    </vehicle>
</routes>
