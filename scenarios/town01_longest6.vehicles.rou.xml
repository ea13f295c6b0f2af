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
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="init_1" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="init_10" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="init_11" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="init_12" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="init_13" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="init_14" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="init_15" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="init_16" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="init_17" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="init_18" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="init_19" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="init_2" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="init_20" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="init_21" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="init_22" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="init_23" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="init_24" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="init_25" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="init_26" type="bus" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="init_27" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="init_28" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="init_29" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="init_3" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="init_30" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="init_31" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="init_32" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="init_33" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="init_34" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="init_35" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="init_36" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="init_37" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="init_38" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="init_39" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="init_4" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="init_40" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="init_41" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="init_42" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="init_43" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="init_44" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="init_45" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="init_46" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="init_47" type="truck" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="init_48" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="init_49" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="init_5" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="init_50" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="init_51" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="init_52" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="init_53" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="init_54" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="init_55" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="init_56" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="init_57" type="car_suv" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="init_58" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="init_59" type="motorcycle" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="init_6" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="init_7" type="car_compact" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="init_8" type="car_sedan" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="init_9" type="van" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="initbike_0" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="initbike_1" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="initbike_2" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="initbike_3" type="bike" depart="0.00" departLane="best" departSpeed="max" departPos="random_free">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="bike_0" type="bike" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_0" type="bus" depart="1.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_1" type="car_suv" depart="6.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_2" type="car_compact" depart="11.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_3" type="car_sedan" depart="16.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_4" type="car_suv" depart="21.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_5" type="car_compact" depart="26.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_6" type="van" depart="31.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_7" type="car_compact" depart="36.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="bike_1" type="bike" depart="41.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_8" type="car_sedan" depart="41.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_9" type="van" depart="46.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_10" type="car_compact" depart="51.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_11" type="car_suv" depart="56.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_12" type="car_sedan" depart="61.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_13" type="car_sedan" depart="66.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_14" type="car_sedan" depart="71.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_15" type="car_compact" depart="76.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="bike_2" type="bike" depart="81.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_16" type="car_compact" depart="81.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_17" type="bus" depart="86.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_18" type="car_sedan" depart="91.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_19" type="car_suv" depart="96.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_20" type="car_compact" depart="101.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_21" type="car_sedan" depart="106.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_22" type="car_sedan" depart="111.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_23" type="car_suv" depart="116.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="bike_3" type="bike" depart="121.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_24" type="motorcycle" depart="121.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_25" type="truck" depart="126.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_26" type="bus" depart="131.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_27" type="car_sedan" depart="136.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_28" type="car_sedan" depart="141.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_29" type="car_compact" depart="146.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_30" type="car_compact" depart="151.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_31" type="car_sedan" depart="156.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_4" type="bike" depart="161.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_32" type="van" depart="161.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_33" type="car_compact" depart="166.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_34" type="motorcycle" depart="171.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_35" type="car_compact" depart="176.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_36" type="car_suv" depart="181.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_37" type="car_sedan" depart="186.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_38" type="car_compact" depart="191.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_39" type="car_compact" depart="196.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="bike_5" type="bike" depart="201.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_40" type="car_sedan" depart="201.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_41" type="motorcycle" depart="206.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_42" type="car_compact" depart="211.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_43" type="car_compact" depart="216.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_44" type="car_compact" depart="221.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_45" type="car_sedan" depart="226.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_46" type="car_compact" depart="231.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_47" type="truck" depart="236.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="bike_6" type="bike" depart="241.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_48" type="car_compact" depart="241.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_49" type="car_suv" depart="246.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_50" type="car_suv" depart="251.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_51" type="car_suv" depart="256.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_52" type="car_suv" depart="261.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_53" type="motorcycle" depart="266.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_54" type="motorcycle" depart="271.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_55" type="car_sedan" depart="276.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_7" type="bike" depart="281.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_56" type="car_sedan" depart="281.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_57" type="car_suv" depart="286.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_58" type="car_compact" depart="291.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_59" type="motorcycle" depart="296.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_60" type="car_compact" depart="301.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_61" type="car_suv" depart="306.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_62" type="car_compact" depart="311.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_63" type="car_compact" depart="316.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="bike_8" type="bike" depart="321.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_64" type="car_compact" depart="321.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_65" type="car_sedan" depart="326.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_66" type="motorcycle" depart="331.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_67" type="car_compact" depart="336.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_68" type="car_compact" depart="341.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_69" type="motorcycle" depart="346.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_70" type="car_sedan" depart="351.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_71" type="car_sedan" depart="356.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="bike_9" type="bike" depart="361.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_72" type="car_compact" depart="361.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_73" type="car_sedan" depart="366.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_74" type="car_compact" depart="371.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_75" type="car_compact" depart="376.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_76" type="car_compact" depart="381.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_77" type="car_compact" depart="386.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_78" type="car_suv" depart="391.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_79" type="car_sedan" depart="396.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="bike_10" type="bike" depart="401.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_80" type="car_compact" depart="401.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_81" type="car_compact" depart="406.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_82" type="car_suv" depart="411.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_83" type="car_sedan" depart="416.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_84" type="car_suv" depart="421.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_85" type="car_sedan" depart="426.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_86" type="car_sedan" depart="431.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_87" type="truck" depart="436.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="bike_11" type="bike" depart="441.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_88" type="car_suv" depart="441.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_89" type="car_sedan" depart="446.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_90" type="car_sedan" depart="451.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_91" type="motorcycle" depart="456.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_92" type="car_compact" depart="461.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_93" type="car_sedan" depart="466.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_94" type="car_compact" depart="471.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_95" type="bus" depart="476.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="bike_12" type="bike" depart="481.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_96" type="car_suv" depart="481.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_97" type="motorcycle" depart="486.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_98" type="car_sedan" depart="491.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_99" type="car_sedan" depart="496.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_100" type="car_suv" depart="501.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_101" type="car_sedan" depart="506.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_102" type="bus" depart="511.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_103" type="car_sedan" depart="516.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="bike_13" type="bike" depart="521.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_104" type="motorcycle" depart="521.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_105" type="car_compact" depart="526.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_106" type="car_sedan" depart="531.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_107" type="car_sedan" depart="536.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_108" type="car_suv" depart="541.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_109" type="car_compact" depart="546.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_110" type="car_sedan" depart="551.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_111" type="car_suv" depart="556.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="bike_14" type="bike" depart="561.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_112" type="van" depart="561.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_113" type="car_compact" depart="566.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_114" type="car_suv" depart="571.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_115" type="car_compact" depart="576.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_116" type="car_suv" depart="581.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_117" type="car_compact" depart="586.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_118" type="bus" depart="591.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_119" type="car_sedan" depart="596.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="bike_15" type="bike" depart="601.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_120" type="car_sedan" depart="601.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_121" type="car_compact" depart="606.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_122" type="car_sedan" depart="611.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_123" type="car_suv" depart="616.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_124" type="motorcycle" depart="621.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_125" type="truck" depart="626.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_126" type="car_compact" depart="631.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_127" type="motorcycle" depart="636.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="bike_16" type="bike" depart="641.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_128" type="car_sedan" depart="641.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_129" type="car_suv" depart="646.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_130" type="car_sedan" depart="651.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_131" type="car_suv" depart="656.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_132" type="car_compact" depart="661.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_133" type="car_sedan" depart="666.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_134" type="car_suv" depart="671.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_135" type="car_suv" depart="676.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="bike_17" type="bike" depart="681.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_136" type="car_sedan" depart="681.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_137" type="car_compact" depart="686.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_138" type="truck" depart="691.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_139" type="car_suv" depart="696.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_140" type="truck" depart="701.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_141" type="motorcycle" depart="706.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_142" type="car_sedan" depart="711.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_143" type="car_compact" depart="716.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="bike_18" type="bike" depart="721.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_144" type="motorcycle" depart="721.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_145" type="bus" depart="726.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_146" type="car_sedan" depart="731.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_147" type="motorcycle" depart="736.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_148" type="car_compact" depart="741.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_149" type="car_sedan" depart="746.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_150" type="van" depart="751.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_151" type="car_sedan" depart="756.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_19" type="bike" depart="761.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_152" type="car_sedan" depart="761.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_153" type="car_compact" depart="766.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_154" type="car_suv" depart="771.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_155" type="motorcycle" depart="776.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_156" type="car_compact" depart="781.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_157" type="car_sedan" depart="786.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_158" type="motorcycle" depart="791.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_159" type="car_sedan" depart="796.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="bike_20" type="bike" depart="801.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_160" type="car_compact" depart="801.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_161" type="truck" depart="806.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_162" type="truck" depart="811.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_163" type="car_sedan" depart="816.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_164" type="motorcycle" depart="821.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_165" type="car_sedan" depart="826.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_166" type="motorcycle" depart="831.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_167" type="van" depart="836.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="bike_21" type="bike" depart="841.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_168" type="car_sedan" depart="841.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_169" type="truck" depart="846.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_170" type="car_sedan" depart="851.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_171" type="car_compact" depart="856.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_172" type="car_compact" depart="861.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_173" type="car_sedan" depart="866.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_174" type="car_sedan" depart="871.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_175" type="car_suv" depart="876.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="bike_22" type="bike" depart="881.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_176" type="car_sedan" depart="881.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_177" type="car_sedan" depart="886.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_178" type="van" depart="891.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_179" type="car_compact" depart="896.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_180" type="car_sedan" depart="901.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_181" type="car_compact" depart="906.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_182" type="van" depart="911.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_183" type="car_compact" depart="916.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="bike_23" type="bike" depart="921.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_184" type="car_compact" depart="921.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_185" type="car_compact" depart="926.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_186" type="car_compact" depart="931.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_187" type="car_compact" depart="936.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_188" type="motorcycle" depart="941.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_189" type="car_sedan" depart="946.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_190" type="car_compact" depart="951.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_191" type="truck" depart="956.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="bike_24" type="bike" depart="961.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_192" type="car_sedan" depart="961.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_193" type="car_compact" depart="966.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_194" type="car_compact" depart="971.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_195" type="motorcycle" depart="976.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_196" type="car_compact" depart="981.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_197" type="motorcycle" depart="986.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_198" type="car_sedan" depart="991.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_199" type="van" depart="996.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="bike_25" type="bike" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_200" type="car_sedan" depart="1001.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_201" type="car_compact" depart="1006.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_202" type="car_sedan" depart="1011.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_203" type="car_compact" depart="1016.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_204" type="van" depart="1021.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_205" type="van" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_206" type="car_suv" depart="1031.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_207" type="car_compact" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="bike_26" type="bike" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_208" type="car_sedan" depart="1041.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_209" type="car_compact" depart="1046.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_210" type="car_suv" depart="1051.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_211" type="car_compact" depart="1056.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_212" type="car_sedan" depart="1061.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_213" type="van" depart="1066.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_214" type="van" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_215" type="car_suv" depart="1076.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="bike_27" type="bike" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_216" type="car_compact" depart="1081.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_217" type="motorcycle" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_218" type="car_sedan" depart="1091.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_219" type="car_compact" depart="1096.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_220" type="car_sedan" depart="1101.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_221" type="car_compact" depart="1106.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_222" type="car_sedan" depart="1111.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_223" type="car_compact" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_28" type="bike" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_224" type="car_sedan" depart="1121.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_225" type="motorcycle" depart="1126.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_226" type="motorcycle" depart="1131.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_227" type="car_compact" depart="1136.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_228" type="motorcycle" depart="1141.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_229" type="car_compact" depart="1146.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_230" type="car_compact" depart="1151.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_231" type="car_sedan" depart="1156.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_29" type="bike" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_232" type="car_compact" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_233" type="car_sedan" depart="1166.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_234" type="car_sedan" depart="1171.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_235" type="van" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_236" type="truck" depart="1181.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_237" type="car_sedan" depart="1186.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_238" type="motorcycle" depart="1191.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_239" type="car_sedan" depart="1196.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="bike_30" type="bike" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_240" type="car_compact" depart="1201.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_241" type="car_compact" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_242" type="car_sedan" depart="1211.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_243" type="car_compact" depart="1216.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_244" type="car_compact" depart="1221.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_245" type="car_compact" depart="1226.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_246" type="motorcycle" depart="1231.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_247" type="car_compact" depart="1236.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="bike_31" type="bike" depart="1241.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_248" type="car_sedan" depart="1241.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_249" type="car_compact" depart="1246.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_250" type="car_compact" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_251" type="van" depart="1256.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_252" type="car_sedan" depart="1261.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_253" type="car_suv" depart="1266.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_254" type="car_sedan" depart="1271.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_255" type="car_sedan" depart="1276.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="bike_32" type="bike" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_256" type="car_suv" depart="1281.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_257" type="van" depart="1286.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_258" type="car_sedan" depart="1291.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_259" type="car_sedan" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_260" type="car_sedan" depart="1301.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_261" type="bus" depart="1306.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_262" type="car_compact" depart="1311.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_263" type="car_compact" depart="1316.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_33" type="bike" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_264" type="car_compact" depart="1321.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_265" type="car_sedan" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_266" type="car_suv" depart="1331.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_267" type="car_compact" depart="1336.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_268" type="motorcycle" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_269" type="bus" depart="1346.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_270" type="car_suv" depart="1351.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_271" type="car_compact" depart="1356.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="bike_34" type="bike" depart="1361.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_272" type="motorcycle" depart="1361.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_273" type="van" depart="1366.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_274" type="car_compact" depart="1371.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_275" type="car_sedan" depart="1376.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_276" type="motorcycle" depart="1381.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_277" type="van" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_278" type="van" depart="1391.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_279" type="van" depart="1396.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_35" type="bike" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_280" type="car_compact" depart="1401.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_281" type="car_sedan" depart="1406.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_282" type="car_sedan" depart="1411.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_283" type="car_sedan" depart="1416.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_284" type="car_compact" depart="1421.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_285" type="car_sedan" depart="1426.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_286" type="truck" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_287" type="car_suv" depart="1436.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="bike_36" type="bike" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_288" type="motorcycle" depart="1441.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_289" type="car_compact" depart="1446.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_290" type="bus" depart="1451.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_291" type="car_sedan" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_292" type="car_sedan" depart="1461.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_293" type="car_sedan" depart="1466.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_294" type="motorcycle" depart="1471.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_295" type="motorcycle" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="bike_37" type="bike" depart="1481.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_296" type="car_suv" depart="1481.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_297" type="car_sedan" depart="1486.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_298" type="car_sedan" depart="1491.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_299" type="motorcycle" depart="1496.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_300" type="motorcycle" depart="1501.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_301" type="van" depart="1506.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_302" type="car_suv" depart="1511.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_303" type="car_compact" depart="1516.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="bike_38" type="bike" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_304" type="car_sedan" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_305" type="motorcycle" depart="1526.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_306" type="bus" depart="1531.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_307" type="car_sedan" depart="1536.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_308" type="car_compact" depart="1541.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_309" type="truck" depart="1546.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_310" type="car_sedan" depart="1551.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_311" type="car_compact" depart="1556.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="bike_39" type="bike" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_312" type="motorcycle" depart="1561.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_313" type="truck" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_314" type="car_compact" depart="1571.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_315" type="car_compact" depart="1576.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_316" type="car_compact" depart="1581.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_317" type="car_compact" depart="1586.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_318" type="car_compact" depart="1591.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_319" type="car_sedan" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_40" type="bike" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_320" type="car_suv" depart="1601.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_321" type="car_suv" depart="1606.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_322" type="bus" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_323" type="car_compact" depart="1616.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_324" type="van" depart="1621.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_325" type="bus" depart="1626.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_326" type="car_suv" depart="1631.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_327" type="car_compact" depart="1636.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="bike_41" type="bike" depart="1641.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_328" type="car_suv" depart="1641.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_329" type="car_sedan" depart="1646.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_330" type="truck" depart="1651.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_331" type="car_compact" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_332" type="car_compact" depart="1661.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_333" type="car_sedan" depart="1666.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_334" type="car_compact" depart="1671.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_335" type="car_compact" depart="1676.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="bike_42" type="bike" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_336" type="car_compact" depart="1681.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_337" type="car_compact" depart="1686.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_338" type="truck" depart="1691.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_339" type="car_sedan" depart="1696.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_340" type="motorcycle" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_341" type="motorcycle" depart="1706.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_342" type="car_compact" depart="1711.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_343" type="bus" depart="1716.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="bike_43" type="bike" depart="1721.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_344" type="car_sedan" depart="1721.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_345" type="car_compact" depart="1726.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_346" type="car_sedan" depart="1731.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_347" type="car_sedan" depart="1736.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_348" type="truck" depart="1741.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_349" type="car_compact" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_350" type="car_sedan" depart="1751.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_351" type="car_compact" depart="1756.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_44" type="bike" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_352" type="car_compact" depart="1761.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_353" type="motorcycle" depart="1766.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_354" type="motorcycle" depart="1771.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_355" type="car_suv" depart="1776.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_356" type="truck" depart="1781.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_357" type="motorcycle" depart="1786.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_358" type="car_suv" depart="1791.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_359" type="car_sedan" depart="1796.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="bike_45" type="bike" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_360" type="car_suv" depart="1801.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_361" type="car_compact" depart="1806.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_362" type="car_sedan" depart="1811.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_363" type="bus" depart="1816.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_364" type="van" depart="1821.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_365" type="car_sedan" depart="1826.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_366" type="truck" depart="1831.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_367" type="car_compact" depart="1836.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="bike_46" type="bike" depart="1841.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_368" type="car_sedan" depart="1841.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_369" type="car_compact" depart="1846.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_370" type="car_compact" depart="1851.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_371" type="van" depart="1856.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_372" type="truck" depart="1861.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_373" type="car_compact" depart="1866.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_374" type="car_compact" depart="1871.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_375" type="car_compact" depart="1876.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="bike_47" type="bike" depart="1881.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_376" type="motorcycle" depart="1881.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_377" type="motorcycle" depart="1886.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_378" type="car_suv" depart="1891.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_379" type="car_suv" depart="1896.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_380" type="van" depart="1901.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_381" type="car_sedan" depart="1906.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_382" type="car_compact" depart="1911.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_383" type="van" depart="1916.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="bike_48" type="bike" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_384" type="truck" depart="1921.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_385" type="car_sedan" depart="1926.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_386" type="car_sedan" depart="1931.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_387" type="car_sedan" depart="1936.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_388" type="car_sedan" depart="1941.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_389" type="car_sedan" depart="1946.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_390" type="car_compact" depart="1951.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_391" type="car_sedan" depart="1956.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="bike_49" type="bike" depart="1961.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_392" type="car_sedan" depart="1961.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_393" type="motorcycle" depart="1966.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_394" type="car_compact" depart="1971.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_395" type="car_compact" depart="1976.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_396" type="car_compact" depart="1981.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_397" type="motorcycle" depart="1986.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_398" type="motorcycle" depart="1991.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_399" type="car_compact" depart="1996.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_50" type="bike" depart="2001.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_400" type="car_suv" depart="2001.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_401" type="car_compact" depart="2006.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_402" type="car_compact" depart="2011.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_403" type="car_compact" depart="2016.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_404" type="truck" depart="2021.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_405" type="car_compact" depart="2026.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_406" type="bus" depart="2031.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_407" type="car_compact" depart="2036.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_51" type="bike" depart="2041.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_408" type="car_compact" depart="2041.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_409" type="car_compact" depart="2046.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_410" type="motorcycle" depart="2051.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_411" type="bus" depart="2056.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_412" type="motorcycle" depart="2061.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_413" type="car_sedan" depart="2066.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_414" type="car_suv" depart="2071.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_415" type="car_sedan" depart="2076.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="bike_52" type="bike" depart="2081.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_416" type="motorcycle" depart="2081.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_417" type="bus" depart="2086.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_418" type="car_suv" depart="2091.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_419" type="car_sedan" depart="2096.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_420" type="motorcycle" depart="2101.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_421" type="car_sedan" depart="2106.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_422" type="motorcycle" depart="2111.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_423" type="car_compact" depart="2116.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="bike_53" type="bike" depart="2121.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_424" type="car_compact" depart="2121.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_425" type="car_compact" depart="2126.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_426" type="van" depart="2131.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_427" type="car_sedan" depart="2136.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_428" type="motorcycle" depart="2141.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_429" type="car_compact" depart="2146.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_430" type="car_compact" depart="2151.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_431" type="car_sedan" depart="2156.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="bike_54" type="bike" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_432" type="car_suv" depart="2161.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_433" type="car_sedan" depart="2166.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_434" type="car_sedan" depart="2171.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_435" type="car_compact" depart="2176.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_436" type="van" depart="2181.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_437" type="car_suv" depart="2186.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_438" type="car_sedan" depart="2191.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_439" type="car_sedan" depart="2196.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="bike_55" type="bike" depart="2201.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_440" type="bus" depart="2201.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_441" type="bus" depart="2206.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_442" type="car_sedan" depart="2211.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_443" type="van" depart="2216.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_444" type="car_sedan" depart="2221.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_445" type="car_compact" depart="2226.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_446" type="car_compact" depart="2231.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_447" type="truck" depart="2236.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="bike_56" type="bike" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_448" type="car_sedan" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </vehicle>
    <vehicle id="veh_449" type="car_suv" depart="2246.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_450" type="car_sedan" depart="2251.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_451" type="truck" depart="2256.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_452" type="car_compact" depart="2261.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_453" type="car_compact" depart="2266.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_454" type="car_sedan" depart="2271.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_455" type="car_suv" depart="2276.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="bike_57" type="bike" depart="2281.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_456" type="car_sedan" depart="2281.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_457" type="car_suv" depart="2286.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_458" type="car_compact" depart="2291.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_459" type="car_sedan" depart="2296.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_460" type="car_suv" depart="2301.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_461" type="car_suv" depart="2306.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_462" type="car_compact" depart="2311.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_463" type="truck" depart="2316.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_58" type="bike" depart="2321.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_464" type="bus" depart="2321.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_465" type="car_compact" depart="2326.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_466" type="car_compact" depart="2331.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_467" type="car_suv" depart="2336.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_468" type="motorcycle" depart="2341.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_469" type="motorcycle" depart="2346.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_470" type="truck" depart="2351.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_471" type="car_suv" depart="2356.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_59" type="bike" depart="2361.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_472" type="motorcycle" depart="2361.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_473" type="car_compact" depart="2366.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_474" type="car_suv" depart="2371.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_475" type="bus" depart="2376.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_476" type="truck" depart="2381.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_477" type="motorcycle" depart="2386.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_478" type="car_sedan" depart="2391.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_479" type="car_sedan" depart="2396.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="bike_60" type="bike" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_480" type="motorcycle" depart="2401.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_481" type="car_compact" depart="2406.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_482" type="car_suv" depart="2411.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_483" type="car_compact" depart="2416.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_484" type="motorcycle" depart="2421.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_485" type="car_compact" depart="2426.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_486" type="truck" depart="2431.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_487" type="car_suv" depart="2436.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="bike_61" type="bike" depart="2441.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_488" type="bus" depart="2441.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_489" type="car_compact" depart="2446.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_490" type="car_sedan" depart="2451.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_491" type="car_sedan" depart="2456.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_492" type="car_suv" depart="2461.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_493" type="bus" depart="2466.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_494" type="car_compact" depart="2471.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_495" type="car_compact" depart="2476.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="bike_62" type="bike" depart="2481.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_496" type="car_compact" depart="2481.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_497" type="car_compact" depart="2486.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_498" type="car_suv" depart="2491.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_499" type="van" depart="2496.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_500" type="motorcycle" depart="2501.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_501" type="van" depart="2506.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_502" type="car_sedan" depart="2511.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_503" type="car_suv" depart="2516.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="bike_63" type="bike" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_504" type="car_compact" depart="2521.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_505" type="car_sedan" depart="2526.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_506" type="car_suv" depart="2531.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_507" type="car_compact" depart="2536.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_508" type="car_compact" depart="2541.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_509" type="car_sedan" depart="2546.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_510" type="car_compact" depart="2551.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_511" type="car_suv" depart="2556.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="bike_64" type="bike" depart="2561.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_512" type="car_sedan" depart="2561.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_513" type="van" depart="2566.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_514" type="car_sedan" depart="2571.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_515" type="car_compact" depart="2576.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_516" type="car_sedan" depart="2581.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_517" type="car_suv" depart="2586.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_518" type="car_compact" depart="2591.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_519" type="car_compact" depart="2596.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="bike_65" type="bike" depart="2601.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_520" type="van" depart="2601.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_521" type="car_suv" depart="2606.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_522" type="car_compact" depart="2611.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_523" type="car_compact" depart="2616.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_524" type="motorcycle" depart="2621.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_525" type="car_compact" depart="2626.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_526" type="car_suv" depart="2631.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_527" type="car_compact" depart="2636.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_66" type="bike" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_528" type="car_sedan" depart="2641.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_529" type="motorcycle" depart="2646.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_530" type="car_compact" depart="2651.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="veh_531" type="car_sedan" depart="2656.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_532" type="car_sedan" depart="2661.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_533" type="van" depart="2666.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_534" type="car_compact" depart="2671.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_535" type="car_sedan" depart="2676.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="bike_67" type="bike" depart="2681.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_536" type="car_sedan" depart="2681.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_537" type="car_suv" depart="2686.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_538" type="truck" depart="2691.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_539" type="car_compact" depart="2696.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_540" type="car_sedan" depart="2701.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_541" type="car_sedan" depart="2706.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_542" type="car_sedan" depart="2711.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_543" type="car_compact" depart="2716.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="bike_68" type="bike" depart="2721.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_544" type="car_sedan" depart="2721.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_545" type="car_sedan" depart="2726.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_546" type="car_suv" depart="2731.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_547" type="car_compact" depart="2736.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_548" type="van" depart="2741.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_549" type="car_sedan" depart="2746.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_550" type="motorcycle" depart="2751.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_551" type="car_sedan" depart="2756.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="bike_69" type="bike" depart="2761.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_552" type="van" depart="2761.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_553" type="motorcycle" depart="2766.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="veh_554" type="car_sedan" depart="2771.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_555" type="van" depart="2776.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_556" type="car_sedan" depart="2781.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_557" type="car_sedan" depart="2786.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_558" type="car_sedan" depart="2791.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_559" type="car_sedan" depart="2796.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="bike_70" type="bike" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_560" type="car_sedan" depart="2801.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_561" type="car_compact" depart="2806.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_562" type="van" depart="2811.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_563" type="motorcycle" depart="2816.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_564" type="car_sedan" depart="2821.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_565" type="car_sedan" depart="2826.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_566" type="motorcycle" depart="2831.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_567" type="car_sedan" depart="2836.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="bike_71" type="bike" depart="2841.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_568" type="car_compact" depart="2841.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_569" type="van" depart="2846.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_570" type="car_sedan" depart="2851.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_571" type="bus" depart="2856.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_572" type="van" depart="2861.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_573" type="car_compact" depart="2866.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_574" type="car_compact" depart="2871.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_575" type="car_sedan" depart="2876.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="bike_72" type="bike" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_576" type="van" depart="2881.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_577" type="car_compact" depart="2886.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_578" type="car_compact" depart="2891.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_579" type="car_compact" depart="2896.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_580" type="motorcycle" depart="2901.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_581" type="motorcycle" depart="2906.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_582" type="motorcycle" depart="2911.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_583" type="car_suv" depart="2916.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="bike_73" type="bike" depart="2921.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_584" type="motorcycle" depart="2921.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_585" type="motorcycle" depart="2926.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_586" type="motorcycle" depart="2931.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_587" type="van" depart="2936.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_588" type="car_sedan" depart="2941.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="veh_589" type="car_sedan" depart="2946.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_590" type="motorcycle" depart="2951.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_591" type="car_sedan" depart="2956.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="bike_74" type="bike" depart="2961.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_592" type="motorcycle" depart="2961.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_593" type="car_compact" depart="2966.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_594" type="bus" depart="2971.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_595" type="car_compact" depart="2976.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_596" type="car_compact" depart="2981.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_597" type="car_compact" depart="2986.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="veh_598" type="motorcycle" depart="2991.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_599" type="car_compact" depart="2996.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="bike_75" type="bike" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_600" type="car_compact" depart="3001.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_601" type="car_sedan" depart="3006.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_602" type="car_sedan" depart="3011.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_603" type="car_compact" depart="3016.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_604" type="car_suv" depart="3021.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_605" type="car_sedan" depart="3026.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_606" type="car_compact" depart="3031.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_607" type="car_sedan" depart="3036.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </vehicle>
    <vehicle id="bike_76" type="bike" depart="3041.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_608" type="van" depart="3041.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_609" type="motorcycle" depart="3046.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_610" type="van" depart="3051.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_611" type="car_compact" depart="3056.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_612" type="car_suv" depart="3061.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_613" type="car_compact" depart="3066.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_614" type="car_compact" depart="3071.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_615" type="bus" depart="3076.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="bike_77" type="bike" depart="3081.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_616" type="car_suv" depart="3081.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_617" type="car_sedan" depart="3086.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_618" type="van" depart="3091.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_619" type="car_suv" depart="3096.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_620" type="truck" depart="3101.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_621" type="car_sedan" depart="3106.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_622" type="car_sedan" depart="3111.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </vehicle>
    <vehicle id="veh_623" type="motorcycle" depart="3116.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="bike_78" type="bike" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_624" type="bus" depart="3121.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_625" type="car_compact" depart="3126.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_626" type="van" depart="3131.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_627" type="car_sedan" depart="3136.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1" />
    </vehicle>
    <vehicle id="veh_628" type="car_compact" depart="3141.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_629" type="truck" depart="3146.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_630" type="car_suv" depart="3151.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_631" type="car_suv" depart="3156.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="bike_79" type="bike" depart="3161.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_632" type="bus" depart="3161.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </vehicle>
    <vehicle id="veh_633" type="motorcycle" depart="3166.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_634" type="car_compact" depart="3171.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="veh_635" type="car_suv" depart="3176.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_636" type="car_sedan" depart="3181.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_637" type="car_compact" depart="3186.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_638" type="motorcycle" depart="3191.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_639" type="car_sedan" depart="3196.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="bike_80" type="bike" depart="3201.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_640" type="car_sedan" depart="3201.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_641" type="car_sedan" depart="3206.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_642" type="car_suv" depart="3211.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </vehicle>
    <vehicle id="veh_643" type="car_suv" depart="3216.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_644" type="car_compact" depart="3221.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_645" type="car_compact" depart="3226.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_646" type="van" depart="3231.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_647" type="car_suv" depart="3236.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="bike_81" type="bike" depart="3241.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_648" type="car_sedan" depart="3241.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2" />
    </vehicle>
    <vehicle id="veh_649" type="truck" depart="3246.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </vehicle>
    <vehicle id="veh_650" type="car_sedan" depart="3251.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </vehicle>
    <vehicle id="veh_651" type="car_compact" depart="3256.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_652" type="car_compact" depart="3261.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_653" type="car_compact" depart="3266.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_654" type="car_sedan" depart="3271.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </vehicle>
    <vehicle id="veh_655" type="car_compact" depart="3276.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="bike_82" type="bike" depart="3281.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_656" type="motorcycle" depart="3281.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2" />
    </vehicle>
    <vehicle id="veh_657" type="car_sedan" depart="3286.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_658" type="car_sedan" depart="3291.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </vehicle>
    <vehicle id="veh_659" type="bus" depart="3296.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_660" type="car_compact" depart="3301.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </vehicle>
    <vehicle id="veh_661" type="truck" depart="3306.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </vehicle>
    <vehicle id="veh_662" type="bus" depart="3311.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_663" type="motorcycle" depart="3316.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </vehicle>
    <vehicle id="bike_83" type="bike" depart="3321.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </vehicle>
    <vehicle id="veh_664" type="car_sedan" depart="3321.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2" />
    </vehicle>
    <vehicle id="veh_665" type="truck" depart="3326.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_666" type="car_suv" depart="3331.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="veh_667" type="car_compact" depart="3336.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_668" type="van" depart="3341.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_669" type="car_sedan" depart="3346.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_670" type="van" depart="3351.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </vehicle>
    <vehicle id="veh_671" type="car_sedan" depart="3356.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </vehicle>
    <vehicle id="bike_84" type="bike" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_672" type="car_compact" depart="3361.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_673" type="car_suv" depart="3366.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </vehicle>
    <vehicle id="veh_674" type="car_compact" depart="3371.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_675" type="car_suv" depart="3376.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </vehicle>
    <vehicle id="veh_676" type="car_sedan" depart="3381.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_677" type="car_compact" depart="3386.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1" />
    </vehicle>
    <vehicle id="veh_678" type="car_compact" depart="3391.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_679" type="van" depart="3396.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="bike_85" type="bike" depart="3401.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_680" type="car_compact" depart="3401.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </vehicle>
    <vehicle id="veh_681" type="car_sedan" depart="3406.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_682" type="car_sedan" depart="3411.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </vehicle>
    <vehicle id="veh_683" type="car_sedan" depart="3416.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2" />
    </vehicle>
    <vehicle id="veh_684" type="car_compact" depart="3421.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </vehicle>
    <vehicle id="veh_685" type="van" depart="3426.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="veh_686" type="motorcycle" depart="3431.00" departLane="best" departSpeed="max">
        <route edges="J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </vehicle>
    <vehicle id="veh_687" type="motorcycle" depart="3436.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </vehicle>
    <vehicle id="bike_86" type="bike" depart="3441.00" departLane="best" departSpeed="max">
        <route edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_688" type="car_sedan" depart="3441.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </vehicle>
    <vehicle id="veh_689" type="car_sedan" depart="3446.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_690" type="car_sedan" depart="3451.00" departLane="best" departSpeed="max">
        <route edges="J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </vehicle>
    <vehicle id="veh_691" type="car_compact" depart="3456.00" departLane="best" departSpeed="max">
        <route edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_692" type="car_compact" depart="3461.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </vehicle>
    <vehicle id="veh_693" type="car_sedan" depart="3466.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1" />
    </vehicle>
    <vehicle id="veh_694" type="car_sedan" depart="3471.00" departLane="best" departSpeed="max">
        <route edges="J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_695" type="car_sedan" depart="3476.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </vehicle>
    <vehicle id="bike_87" type="bike" depart="3481.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </vehicle>
    <vehicle id="veh_696" type="van" depart="3481.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </vehicle>
    <vehicle id="veh_697" type="car_suv" depart="3486.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1" />
    </vehicle>
    <vehicle id="veh_698" type="car_sedan" depart="3491.00" departLane="best" departSpeed="max">
        <route edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_699" type="car_sedan" depart="3496.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </vehicle>
    <vehicle id="veh_700" type="motorcycle" depart="3501.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2" />
    </vehicle>
    <vehicle id="veh_701" type="car_compact" depart="3506.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </vehicle>
    <vehicle id="veh_702" type="car_compact" depart="3511.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_703" type="van" depart="3516.00" departLane="best" departSpeed="max">
        <route edges="J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </vehicle>
    <vehicle id="bike_88" type="bike" depart="3521.00" departLane="best" departSpeed="max">
        <route edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
    <vehicle id="veh_704" type="car_sedan" depart="3521.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_705" type="car_suv" depart="3526.00" departLane="best" departSpeed="max">
        <route edges="J1_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_706" type="car_suv" depart="3531.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </vehicle>
    <vehicle id="veh_707" type="car_sedan" depart="3536.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J2_3 J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1" />
    </vehicle>
    <vehicle id="veh_708" type="car_compact" depart="3541.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </vehicle>
    <vehicle id="veh_709" type="truck" depart="3546.00" departLane="best" departSpeed="max">
        <route edges="J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </vehicle>
    <vehicle id="veh_710" type="car_sedan" depart="3551.00" departLane="best" departSpeed="max">
        <route edges="J2_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1" />
    </vehicle>
    <vehicle id="veh_711" type="truck" depart="3556.00" departLane="best" departSpeed="max">
        <route edges="J1_3_J0_3 J0_3_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </vehicle>
    <vehicle id="bike_89" type="bike" depart="3561.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </vehicle>
    <vehicle id="veh_712" type="car_compact" depart="3561.00" departLane="best" departSpeed="max">
        <route edges="J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </vehicle>
    <vehicle id="veh_713" type="car_sedan" depart="3566.00" departLane="best" departSpeed="max">
        <route edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_714" type="car_sedan" depart="3571.00" departLane="best" departSpeed="max">
        <route edges="J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </vehicle>
    <vehicle id="veh_715" type="truck" depart="3576.00" departLane="best" departSpeed="max">
        <route edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J3_2 J3_2_J3_3" />
    </vehicle>
    <vehicle id="veh_716" type="car_sedan" depart="3581.00" departLane="best" departSpeed="max">
        <route edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </vehicle>
    <vehicle id="veh_717" type="car_sedan" depart="3586.00" departLane="best" departSpeed="max">
        <route edges="J0_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </vehicle>
    <vehicle id="veh_718" type="motorcycle" depart="3591.00" departLane="best" departSpeed="max">
        <route edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1" />
    </vehicle>
    <vehicle id="veh_719" type="car_compact" depart="3596.00" departLane="best" departSpeed="max">
        <route edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </vehicle>
</routes>
