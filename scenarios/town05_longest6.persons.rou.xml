<routes>
    <person id="initped_0" depart="0.00" departPos="random">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="initped_1" depart="0.00" departPos="random">
        <walk edges="J1_0_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1 J4_0_J4_1.L J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="initped_10" depart="0.00" departPos="random">
        <walk edges="J2_4_J2_3.L J2_4_J2_3 J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4" />
    </person>
    <person id="initped_11" depart="0.00" departPos="random">
        <walk edges="J0_4_J1_4 J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="initped_12" depart="0.00" departPos="random">
        <walk edges="J4_2_J4_3.L J4_4_J4_3.L J4_4_J4_3" />
    </person>
    <person id="initped_13" depart="0.00" departPos="random">
        <walk edges="J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J1_3 J0_3_J1_3" />
    </person>
    <person id="initped_14" depart="0.00" departPos="random">
        <walk edges="J2_0_J2_1.L J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_4_J1_3 J1_4_J0_4" />
    </person>
    <person id="initped_15" depart="0.00" departPos="random">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_1_J6_1" />
    </person>
    <person id="initped_16" depart="0.00" departPos="random">
        <walk edges="J1_3_J1_2 J1_4_J1_3 J1_5_J1_4 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5" />
    </person>
    <person id="initped_17" depart="0.00" departPos="random">
        <walk edges="J5_4_J6_4 J5_4_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </person>
    <person id="initped_18" depart="0.00" departPos="random">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J3_2_J2_2.L J3_2_J2_2 J3_2_J3_1 J3_2_J3_1.L" />
    </person>
    <person id="initped_19" depart="0.00" departPos="random">
        <walk edges="J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T J1_5_J2_5 J0_5_J1_5" />
    </person>
    <person id="initped_2" depart="0.00" departPos="random">
        <walk edges="EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L" />
    </person>
    <person id="initped_20" depart="0.00" departPos="random">
        <walk edges="J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J5_5_J5_4" />
    </person>
    <person id="initped_21" depart="0.00" departPos="random">
        <walk edges="J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4 EL_north_T_J2_5.L" />
    </person>
    <person id="initped_22" depart="0.00" departPos="random">
        <walk edges="J0_3_J0_4 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3" />
    </person>
    <person id="initped_23" depart="0.00" departPos="random">
        <walk edges="EL_south_T_J2_0 J2_0_J1_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2 J0_2_J0_3 J0_3_J0_4" />
    </person>
    <person id="initped_24" depart="0.00" departPos="random">
        <walk edges="J3_2_J3_3 J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J5_1 J5_1_J6_1 J6_1_J6_0" />
    </person>
    <person id="initped_25" depart="0.00" departPos="random">
        <walk edges="J4_1_J4_2.L J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2.L J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3" />
    </person>
    <person id="initped_26" depart="0.00" departPos="random">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1" />
    </person>
    <person id="initped_27" depart="0.00" departPos="random">
        <walk edges="J4_0_J4_1 J4_0_J4_1.L J4_1_J5_1 J5_1_J6_1 J6_2_J6_1 J6_3_J6_2" />
    </person>
    <person id="initped_28" depart="0.00" departPos="random">
        <walk edges="J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J3_4_J3_3.L J3_4_J3_3" />
    </person>
    <person id="initped_29" depart="0.00" departPos="random">
        <walk edges="J4_0_J4_1 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0" />
    </person>
    <person id="initped_3" depart="0.00" departPos="random">
        <walk edges="J5_5_J5_4 J4_5_J5_5 J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5 J0_5_J0_4 J0_5_J0_4.L J0_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </person>
    <person id="initped_30" depart="0.00" departPos="random">
        <walk edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L J2_5_EL_north_T J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J6_5_J5_5" />
    </person>
    <person id="initped_31" depart="0.00" departPos="random">
        <walk edges="J6_5_J6_4 J5_5_J6_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J0_5_J1_5" />
    </person>
    <person id="initped_32" depart="0.00" departPos="random">
        <walk edges="J4_3_J4_4.L J4_3_J4_4 J5_3_J4_3 J6_3_J5_3 J6_2_J6_3" />
    </person>
    <person id="initped_33" depart="0.00" departPos="random">
        <walk edges="J1_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1 J3_1_J4_1 J4_0_J4_1.L" />
    </person>
    <person id="initped_34" depart="0.00" departPos="random">
        <walk edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </person>
    <person id="initped_35" depart="0.00" departPos="random">
        <walk edges="J4_2_J4_3.L J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4" />
    </person>
    <person id="initped_36" depart="0.00" departPos="random">
        <walk edges="J4_5_J5_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J0_3_J1_3" />
    </person>
    <person id="initped_37" depart="0.00" departPos="random">
        <walk edges="J2_3_J2_2 J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="initped_38" depart="0.00" departPos="random">
        <walk edges="J3_5_EL_north_T J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </person>
    <person id="initped_39" depart="0.00" departPos="random">
        <walk edges="J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J5_4_J6_4 J5_4_J6_4.L J6_4_J6_5" />
    </person>
    <person id="initped_4" depart="0.00" departPos="random">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0" />
    </person>
    <person id="initped_40" depart="0.00" departPos="random">
        <walk edges="J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J3_0_EL_south_T EL_south_T_J2_0" />
    </person>
    <person id="initped_41" depart="0.00" departPos="random">
        <walk edges="J5_1_J5_0 J4_1_J5_1 J3_1_J4_1 J3_2_J3_1.L J3_2_J3_1 J2_2_J3_2.L J2_2_J3_2" />
    </person>
    <person id="initped_42" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1.L J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_4_J1_3 J1_4_J0_4" />
    </person>
    <person id="initped_43" depart="0.00" departPos="random">
        <walk edges="J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 EL_south_T_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </person>
    <person id="initped_44" depart="0.00" departPos="random">
        <walk edges="J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J4_0 J4_1_J4_0.L" />
    </person>
    <person id="initped_45" depart="0.00" departPos="random">
        <walk edges="J0_4_J1_4 J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J5_0_J5_1" />
    </person>
    <person id="initped_46" depart="0.00" departPos="random">
        <walk edges="EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J5_0_J4_0" />
    </person>
    <person id="initped_47" depart="0.00" departPos="random">
        <walk edges="J5_1_J6_1 J4_1_J5_1 J4_2_J4_1.L J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2 J3_2_J3_3" />
    </person>
    <person id="initped_48" depart="0.00" departPos="random">
        <walk edges="J4_3_J4_4.L J4_4_J4_5 J4_4_J4_5.L J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T J1_5_J2_5" />
    </person>
    <person id="initped_49" depart="0.00" departPos="random">
        <walk edges="J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_0_J3_1.L J3_0_J3_1 J3_0_EL_south_T" />
    </person>
    <person id="initped_5" depart="0.00" departPos="random">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="initped_50" depart="0.00" departPos="random">
        <walk edges="J1_4_J2_4 J1_4_J2_4.L J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J5_4_J6_4 J5_4_J6_4.L J6_3_J6_4.L J6_3_J6_4" />
    </person>
    <person id="initped_51" depart="0.00" departPos="random">
        <walk edges="J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4" />
    </person>
    <person id="initped_52" depart="0.00" departPos="random">
        <walk edges="J4_2_J4_3 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="initped_53" depart="0.00" departPos="random">
        <walk edges="J5_3_J5_2 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="initped_54" depart="0.00" departPos="random">
        <walk edges="J0_1_J1_1 J1_2_J1_1 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J6_4_J5_4.L J6_4_J5_4" />
    </person>
    <person id="initped_55" depart="0.00" departPos="random">
        <walk edges="J1_2_J1_1 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J6_2 J5_2_J6_2.L J6_2_J6_1" />
    </person>
    <person id="initped_56" depart="0.00" departPos="random">
        <walk edges="J6_4_J6_5 J6_3_J6_4.L J6_3_J6_4 J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J4_0_J4_1.L J4_0_J4_1" />
    </person>
    <person id="initped_57" depart="0.00" departPos="random">
        <walk edges="EL_north_T_J3_5 J2_5_EL_north_T J2_5_J2_4 J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J1_3 J1_3_J0_3 J0_2_J0_3" />
    </person>
    <person id="initped_58" depart="0.00" departPos="random">
        <walk edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5" />
    </person>
    <person id="initped_59" depart="0.00" departPos="random">
        <walk edges="J4_0_J4_1.L J4_1_J5_1 J5_1_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4" />
    </person>
    <person id="initped_6" depart="0.00" departPos="random">
        <walk edges="J4_3_J4_4 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_1_J2_1" />
    </person>
    <person id="initped_60" depart="0.00" departPos="random">
        <walk edges="J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L" />
    </person>
    <person id="initped_61" depart="0.00" departPos="random">
        <walk edges="J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="initped_62" depart="0.00" departPos="random">
        <walk edges="J0_3_J1_3 J2_3_J1_3 J3_3_J2_3 J3_4_J3_3.L J3_4_J3_3" />
    </person>
    <person id="initped_63" depart="0.00" departPos="random">
        <walk edges="J4_3_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="initped_64" depart="0.00" departPos="random">
        <walk edges="J3_1_J2_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_3_J4_4" />
    </person>
    <person id="initped_65" depart="0.00" departPos="random">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J2_4_J3_4.L J2_4_J3_4 J2_4_J2_3 J2_4_J2_3.L" />
    </person>
    <person id="initped_66" depart="0.00" departPos="random">
        <walk edges="J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="initped_67" depart="0.00" departPos="random">
        <walk edges="J5_4_J6_4 J5_4_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </person>
    <person id="initped_68" depart="0.00" departPos="random">
        <walk edges="J0_4_J0_5 J0_3_J0_4 J0_2_J0_3 J0_1_J0_2 J0_1_J1_1" />
    </person>
    <person id="initped_69" depart="0.00" departPos="random">
        <walk edges="J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1" />
    </person>
    <person id="initped_7" depart="0.00" departPos="random">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="initped_70" depart="0.00" departPos="random">
        <walk edges="J4_1_J4_0.L J4_1_J4_0 J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2 J0_2_J0_3 J0_3_J0_4" />
    </person>
    <person id="initped_71" depart="0.00" departPos="random">
        <walk edges="J5_0_J4_0 J4_0_J4_1 J4_0_J4_1.L J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_4_J1_3" />
    </person>
    <person id="initped_72" depart="0.00" departPos="random">
        <walk edges="EL_north_T_J3_5 J2_5_EL_north_T J2_5_J2_4 J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1" />
    </person>
    <person id="initped_73" depart="0.00" departPos="random">
        <walk edges="J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L" />
    </person>
    <person id="initped_74" depart="0.00" departPos="random">
        <walk edges="J2_4_J2_5 J2_4_J1_4 J2_4_J1_4.L J1_3_J1_4 J1_2_J1_3 J1_2_J1_1" />
    </person>
    <person id="initped_75" depart="0.00" departPos="random">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J6_2_J5_2.L J6_2_J5_2 J6_2_J6_1" />
    </person>
    <person id="initped_76" depart="0.00" departPos="random">
        <walk edges="J3_3_J3_4.L J3_3_J3_4 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L" />
    </person>
    <person id="initped_77" depart="0.00" departPos="random">
        <walk edges="J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J2_4" />
    </person>
    <person id="initped_78" depart="0.00" departPos="random">
        <walk edges="J6_0_J6_1 J5_0_J6_0 J4_0_J5_0 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="initped_79" depart="0.00" departPos="random">
        <walk edges="J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3" />
    </person>
    <person id="initped_8" depart="0.00" departPos="random">
        <walk edges="J1_4_J2_4.L J1_4_J2_4 J0_4_J1_4.L J0_4_J1_4 J0_5_J0_4.L J0_5_J0_4" />
    </person>
    <person id="initped_80" depart="0.00" departPos="random">
        <walk edges="J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3" />
    </person>
    <person id="initped_9" depart="0.00" departPos="random">
        <walk edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J6_2 J5_2_J6_2.L J6_1_J6_2.L J6_1_J6_2" />
    </person>
    <person id="ped_0" depart="1.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_1" depart="5.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_2" depart="9.00">
        <walk edges="J4_2_J3_2.L J3_1_J3_2.L J3_1_J3_2 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_3" depart="13.00">
        <walk edges="J1_5_J2_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J5_4_J5_5 J5_3_J5_4 J6_3_J5_3" />
    </person>
    <person id="ped_4" depart="17.00">
        <walk edges="J6_5_J6_4 J5_5_J6_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J1_3 J1_3_J0_3 J0_2_J0_3 J0_1_J0_2" />
    </person>
    <person id="ped_5" depart="21.00">
        <walk edges="J5_4_J4_4 J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J4_1_J5_1 J4_0_J4_1.L J4_0_J4_1 J4_0_J3_0" />
    </person>
    <person id="ped_6" depart="25.00">
        <walk edges="J2_4_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_7" depart="29.00">
        <walk edges="J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_8" depart="33.00">
        <walk edges="J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L" />
    </person>
    <person id="ped_9" depart="37.00">
        <walk edges="J4_0_J4_1.L J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_10" depart="41.00">
        <walk edges="EL_north_T_J2_5 J2_5_EL_north_T J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_11" depart="45.00">
        <walk edges="J6_2_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_12" depart="49.00">
        <walk edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_5_J5_4" />
    </person>
    <person id="ped_13" depart="53.00">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J3_4_J2_4.L" />
    </person>
    <person id="ped_14" depart="57.00">
        <walk edges="J3_0_J3_1.L J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_15" depart="61.00">
        <walk edges="J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J4_5_J5_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2" />
    </person>
    <person id="ped_16" depart="65.00">
        <walk edges="J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J1_5" />
    </person>
    <person id="ped_17" depart="69.00">
        <walk edges="J2_5_J1_5 J1_4_J1_5 J1_3_J1_4 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J0_0_J1_0" />
    </person>
    <person id="ped_18" depart="73.00">
        <walk edges="J3_2_J3_3 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L" />
    </person>
    <person id="ped_19" depart="77.00">
        <walk edges="J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_3_J3_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_20" depart="81.00">
        <walk edges="J5_3_J6_3 J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_21" depart="85.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_22" depart="89.00">
        <walk edges="J4_0_J3_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4" />
    </person>
    <person id="ped_23" depart="93.00">
        <walk edges="J4_5_J5_5 J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T J1_5_J2_5 J0_5_J1_5 J0_4_J0_5" />
    </person>
    <person id="ped_24" depart="97.00">
        <walk edges="J1_2_J0_2 J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J5_1 J5_1_J6_1" />
    </person>
    <person id="ped_25" depart="101.00">
        <walk edges="J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_26" depart="105.00">
        <walk edges="J2_1_J1_1 J2_1_J2_0 J2_1_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0" />
    </person>
    <person id="ped_27" depart="109.00">
        <walk edges="J1_2_J1_3 J1_3_J1_4 J1_4_J1_5 J0_5_J1_5" />
    </person>
    <person id="ped_28" depart="113.00">
        <walk edges="J3_1_J3_0 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J1_2_J0_2" />
    </person>
    <person id="ped_29" depart="117.00">
        <walk edges="J5_0_J4_0 J4_0_J4_1 J4_0_J4_1.L J3_1_J4_1 J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2" />
    </person>
    <person id="ped_30" depart="121.00">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_31" depart="125.00">
        <walk edges="EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J4_4_J4_5.L J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_3_J5_3" />
    </person>
    <person id="ped_32" depart="129.00">
        <walk edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_33" depart="133.00">
        <walk edges="J5_4_J5_3 J4_3_J5_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_34" depart="137.00">
        <walk edges="J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 EL_north_T_J3_5 J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L" />
    </person>
    <person id="ped_35" depart="141.00">
        <walk edges="J6_0_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J5_2 J6_2_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_3_J3_2.L J3_3_J3_2" />
    </person>
    <person id="ped_36" depart="145.00">
        <walk edges="J4_0_J3_0 J3_0_EL_south_T EL_south_T_J2_0 J2_0_J1_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_37" depart="149.00">
        <walk edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_38" depart="153.00">
        <walk edges="J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_3_J4_3" />
    </person>
    <person id="ped_39" depart="157.00">
        <walk edges="J3_2_J3_1 J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_40" depart="161.00">
        <walk edges="J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0 J6_0_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L" />
    </person>
    <person id="ped_41" depart="165.00">
        <walk edges="J2_5_J2_4 J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_3_J1_4 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J0_0_J1_0" />
    </person>
    <person id="ped_42" depart="169.00">
        <walk edges="EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L" />
    </person>
    <person id="ped_43" depart="173.00">
        <walk edges="J0_1_J1_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3" />
    </person>
    <person id="ped_44" depart="177.00">
        <walk edges="J0_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_0" />
    </person>
    <person id="ped_45" depart="181.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_46" depart="185.00">
        <walk edges="J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J3_0_J4_0 J3_0_J4_0.L" />
    </person>
    <person id="ped_47" depart="189.00">
        <walk edges="J4_4_J4_3 J4_4_J5_4 J4_4_J5_4.L J5_5_J5_4" />
    </person>
    <person id="ped_48" depart="193.00">
        <walk edges="J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L" />
    </person>
    <person id="ped_49" depart="197.00">
        <walk edges="J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J6_2_J5_2.L J6_2_J5_2 J6_1_J6_2.L J6_1_J6_2 J6_0_J6_1" />
    </person>
    <person id="ped_50" depart="201.00">
        <walk edges="J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J1_4_J2_4.L" />
    </person>
    <person id="ped_51" depart="205.00">
        <walk edges="J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_3_J3_3" />
    </person>
    <person id="ped_52" depart="209.00">
        <walk edges="J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4" />
    </person>
    <person id="ped_53" depart="213.00">
        <walk edges="J5_2_J6_2 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J3_2_J2_2" />
    </person>
    <person id="ped_54" depart="217.00">
        <walk edges="J5_1_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4" />
    </person>
    <person id="ped_55" depart="221.00">
        <walk edges="J3_0_J3_1.L J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L J5_4_J4_4" />
    </person>
    <person id="ped_56" depart="225.00">
        <walk edges="J4_4_J3_4 J4_5_J4_4.L J4_5_J4_4 J5_5_J4_5.L J5_5_J4_5" />
    </person>
    <person id="ped_57" depart="229.00">
        <walk edges="J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J6_1_J5_1 J6_0_J6_1" />
    </person>
    <person id="ped_58" depart="233.00">
        <walk edges="J4_5_J4_4.L J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_3_J6_4.L J6_3_J6_4" />
    </person>
    <person id="ped_59" depart="237.00">
        <walk edges="J6_4_J6_3 J5_3_J6_3 J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_60" depart="241.00">
        <walk edges="J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L" />
    </person>
    <person id="ped_61" depart="245.00">
        <walk edges="J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L J6_2_J5_2 J6_2_J6_1 J6_1_J6_0" />
    </person>
    <person id="ped_62" depart="249.00">
        <walk edges="J1_3_J2_3 J1_4_J1_3 J0_4_J1_4.L J0_4_J1_4 J0_4_J0_5" />
    </person>
    <person id="ped_63" depart="253.00">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J5_4" />
    </person>
    <person id="ped_64" depart="257.00">
        <walk edges="J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L" />
    </person>
    <person id="ped_65" depart="261.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_66" depart="265.00">
        <walk edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J4_0" />
    </person>
    <person id="ped_67" depart="269.00">
        <walk edges="J4_1_J4_0 J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J1_3_J1_2 J1_4_J1_3 J1_4_J0_4" />
    </person>
    <person id="ped_68" depart="273.00">
        <walk edges="J4_0_J4_1.L J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5" />
    </person>
    <person id="ped_69" depart="277.00">
        <walk edges="J5_4_J5_3 J4_3_J5_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J3_2" />
    </person>
    <person id="ped_70" depart="281.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L" />
    </person>
    <person id="ped_71" depart="285.00">
        <walk edges="J2_0_EL_south_T J3_0_EL_south_T J3_1_J3_0.L J3_1_J3_0" />
    </person>
    <person id="ped_72" depart="289.00">
        <walk edges="J4_5_J3_5.L J4_5_J3_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J4_0 J4_1_J4_0.L" />
    </person>
    <person id="ped_73" depart="293.00">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_1_J3_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_74" depart="297.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3" />
    </person>
    <person id="ped_75" depart="301.00">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J3_0_J4_0.L" />
    </person>
    <person id="ped_76" depart="305.00">
        <walk edges="J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J4_5_J5_5 J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T" />
    </person>
    <person id="ped_77" depart="309.00">
        <walk edges="J5_1_J4_1 J6_1_J5_1 J6_2_J6_1 J6_2_J6_3 J6_3_J6_4" />
    </person>
    <person id="ped_78" depart="313.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L" />
    </person>
    <person id="ped_79" depart="317.00">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_3_J5_2" />
    </person>
    <person id="ped_80" depart="321.00">
        <walk edges="J5_2_J6_2.L J5_2_J6_2 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1 J3_0_EL_south_T EL_south_T_J2_0" />
    </person>
    <person id="ped_81" depart="325.00">
        <walk edges="J4_4_J4_5.L J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L" />
    </person>
    <person id="ped_82" depart="329.00">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L" />
    </person>
    <person id="ped_83" depart="333.00">
        <walk edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J0_4 J0_4_J0_5" />
    </person>
    <person id="ped_84" depart="337.00">
        <walk edges="J5_1_J4_1 J5_2_J5_1 J6_2_J5_2.L J6_2_J5_2" />
    </person>
    <person id="ped_85" depart="341.00">
        <walk edges="J1_4_J1_3 J1_4_J2_4 J1_4_J2_4.L J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4" />
    </person>
    <person id="ped_86" depart="345.00">
        <walk edges="J6_2_J6_3 J6_3_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_87" depart="349.00">
        <walk edges="J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J3_0_J4_0" />
    </person>
    <person id="ped_88" depart="353.00">
        <walk edges="EL_south_T_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_89" depart="357.00">
        <walk edges="J5_3_J5_4 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_90" depart="361.00">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_91" depart="365.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J5_3_J4_3 J6_3_J5_3" />
    </person>
    <person id="ped_92" depart="369.00">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J2_2_J1_2 J2_2_J1_2.L J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_93" depart="373.00">
        <walk edges="J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_94" depart="377.00">
        <walk edges="J3_4_J3_5 J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L J5_4_J4_4" />
    </person>
    <person id="ped_95" depart="381.00">
        <walk edges="J2_4_J3_4 J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_0_J3_1.L J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_96" depart="385.00">
        <walk edges="J4_0_J4_1 J4_0_J4_1.L J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="ped_97" depart="389.00">
        <walk edges="J6_1_J6_0 J6_1_J5_1 J5_1_J4_1 J4_2_J4_1.L J4_2_J4_1 J3_2_J4_2.L" />
    </person>
    <person id="ped_98" depart="393.00">
        <walk edges="J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </person>
    <person id="ped_99" depart="397.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L" />
    </person>
    <person id="ped_100" depart="401.00">
        <walk edges="J1_1_J0_1 J1_2_J1_1 J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="ped_101" depart="405.00">
        <walk edges="J4_3_J4_4.L J4_3_J4_4 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L" />
    </person>
    <person id="ped_102" depart="409.00">
        <walk edges="J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_4_J6_5" />
    </person>
    <person id="ped_103" depart="413.00">
        <walk edges="J1_2_J1_1 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_2_J5_3" />
    </person>
    <person id="ped_104" depart="417.00">
        <walk edges="J5_2_J5_1 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J3_2_J2_2 J3_2_J2_2.L J2_3_J2_2.L J2_3_J2_2" />
    </person>
    <person id="ped_105" depart="421.00">
        <walk edges="J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_106" depart="425.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_107" depart="429.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J6_1_J5_1 J6_1_J6_2 J6_1_J6_2.L" />
    </person>
    <person id="ped_108" depart="433.00">
        <walk edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_1_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_109" depart="437.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4" />
    </person>
    <person id="ped_110" depart="441.00">
        <walk edges="J5_1_J4_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_111" depart="445.00">
        <walk edges="J2_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_112" depart="449.00">
        <walk edges="J0_1_J1_1 J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1" />
    </person>
    <person id="ped_113" depart="453.00">
        <walk edges="J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_114" depart="457.00">
        <walk edges="J1_2_J1_3 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_2_J4_2 J3_2_J4_2.L J4_1_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_115" depart="461.00">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 J2_3_J2_2 J2_3_J2_2.L J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_116" depart="465.00">
        <walk edges="J6_2_J6_1 J6_1_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </person>
    <person id="ped_117" depart="469.00">
        <walk edges="J3_5_J4_5 J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_118" depart="473.00">
        <walk edges="J1_2_J0_2 J1_2_J1_3 J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4 J2_5_EL_north_T" />
    </person>
    <person id="ped_119" depart="477.00">
        <walk edges="J4_4_J5_4.L J4_4_J5_4 J4_3_J4_4.L J4_3_J4_4 J4_3_J3_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L" />
    </person>
    <person id="ped_120" depart="481.00">
        <walk edges="J5_0_J4_0 J5_0_J5_1 J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J6_4" />
    </person>
    <person id="ped_121" depart="485.00">
        <walk edges="J1_2_J1_1 J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J5_4_J5_3 J5_4_J6_4" />
    </person>
    <person id="ped_122" depart="489.00">
        <walk edges="J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J2_4 J2_5_J2_4.L" />
    </person>
    <person id="ped_123" depart="493.00">
        <walk edges="J3_2_J4_2.L J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4 J5_5_J4_5.L J5_5_J4_5" />
    </person>
    <person id="ped_124" depart="497.00">
        <walk edges="J2_4_J2_5.L J2_4_J2_5 J2_4_J1_4 J2_4_J1_4.L J1_4_J0_4 J1_4_J0_4.L J0_4_J0_3" />
    </person>
    <person id="ped_125" depart="501.00">
        <walk edges="J6_3_J6_2 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J0_3_J1_3 J0_4_J0_3 J0_5_J0_4.L" />
    </person>
    <person id="ped_126" depart="505.00">
        <walk edges="J0_4_J1_4.L J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J4_4_J3_4.L" />
    </person>
    <person id="ped_127" depart="509.00">
        <walk edges="J4_2_J3_2 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4 J5_5_J4_5.L" />
    </person>
    <person id="ped_128" depart="513.00">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1 J3_1_J4_1 J4_1_J5_1 J5_1_J5_0 J6_0_J5_0" />
    </person>
    <person id="ped_129" depart="517.00">
        <walk edges="J3_3_J3_4 J3_3_J3_4.L J3_4_J3_5 J3_4_J3_5.L EL_north_T_J3_5" />
    </person>
    <person id="ped_130" depart="521.00">
        <walk edges="J1_1_J2_1 J2_1_J3_1 J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J5_2" />
    </person>
    <person id="ped_131" depart="525.00">
        <walk edges="J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_3_J1_3 J1_4_J1_3 J0_4_J1_4.L J0_4_J1_4 J0_4_J0_5" />
    </person>
    <person id="ped_132" depart="529.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4" />
    </person>
    <person id="ped_133" depart="533.00">
        <walk edges="J1_4_J0_4.L J1_4_J0_4 J1_4_J2_4 J1_4_J2_4.L J2_3_J2_4.L J2_3_J2_4" />
    </person>
    <person id="ped_134" depart="537.00">
        <walk edges="J6_3_J6_4.L J6_3_J6_4 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J1_2_J2_2.L" />
    </person>
    <person id="ped_135" depart="541.00">
        <walk edges="J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_3_J3_4.L J3_3_J3_4" />
    </person>
    <person id="ped_136" depart="545.00">
        <walk edges="J0_3_J0_2 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_137" depart="549.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J6_2 J5_2_J6_2.L" />
    </person>
    <person id="ped_138" depart="553.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J6_1_J5_1" />
    </person>
    <person id="ped_139" depart="557.00">
        <walk edges="J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_140" depart="561.00">
        <walk edges="J4_1_J4_0 J4_1_J5_1 J5_1_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J6_5" />
    </person>
    <person id="ped_141" depart="565.00">
        <walk edges="J2_1_J2_2 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J5_2_J5_1" />
    </person>
    <person id="ped_142" depart="569.00">
        <walk edges="J4_0_J5_0 J4_1_J4_0.L J4_1_J4_0 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5 J3_4_J3_5.L J3_5_EL_north_T" />
    </person>
    <person id="ped_143" depart="573.00">
        <walk edges="J0_0_J0_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4 J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L" />
    </person>
    <person id="ped_144" depart="577.00">
        <walk edges="EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1" />
    </person>
    <person id="ped_145" depart="581.00">
        <walk edges="J4_5_J4_4.L J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L" />
    </person>
    <person id="ped_146" depart="585.00">
        <walk edges="J1_0_J0_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J2_3_J1_3 J2_4_J2_3.L" />
    </person>
    <person id="ped_147" depart="589.00">
        <walk edges="J5_5_J6_5 J4_5_J5_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L" />
    </person>
    <person id="ped_148" depart="593.00">
        <walk edges="J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_149" depart="597.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J2_2_J3_2.L" />
    </person>
    <person id="ped_150" depart="601.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J4_0_J3_0 J4_1_J4_0.L J4_1_J4_0" />
    </person>
    <person id="ped_151" depart="605.00">
        <walk edges="J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L" />
    </person>
    <person id="ped_152" depart="609.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2.L" />
    </person>
    <person id="ped_153" depart="613.00">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_2_J1_1" />
    </person>
    <person id="ped_154" depart="617.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2" />
    </person>
    <person id="ped_155" depart="621.00">
        <walk edges="J0_3_J0_2.L J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L" />
    </person>
    <person id="ped_156" depart="625.00">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J1_4_J1_3 J0_4_J1_4.L J0_4_J1_4" />
    </person>
    <person id="ped_157" depart="629.00">
        <walk edges="J0_5_J1_5 J1_4_J1_5 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_4_J4_4 J3_4_J4_4.L J4_3_J4_4.L" />
    </person>
    <person id="ped_158" depart="633.00">
        <walk edges="J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_159" depart="637.00">
        <walk edges="J4_5_J3_5 J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_EL_south_T" />
    </person>
    <person id="ped_160" depart="641.00">
        <walk edges="J4_1_J5_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J3_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_161" depart="645.00">
        <walk edges="J1_4_J0_4 J1_4_J1_3 J1_2_J1_3 J2_2_J1_2.L" />
    </person>
    <person id="ped_162" depart="649.00">
        <walk edges="J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4" />
    </person>
    <person id="ped_163" depart="653.00">
        <walk edges="J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_164" depart="657.00">
        <walk edges="J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J0_3_J1_3 J0_4_J0_3 J0_5_J0_4.L" />
    </person>
    <person id="ped_165" depart="661.00">
        <walk edges="J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_166" depart="665.00">
        <walk edges="J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J4_0" />
    </person>
    <person id="ped_167" depart="669.00">
        <walk edges="EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1" />
    </person>
    <person id="ped_168" depart="673.00">
        <walk edges="J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J5_2_J5_1 J5_3_J5_2 J5_4_J5_3 J5_5_J5_4" />
    </person>
    <person id="ped_169" depart="677.00">
        <walk edges="J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J4_5_J5_5" />
    </person>
    <person id="ped_170" depart="681.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3" />
    </person>
    <person id="ped_171" depart="685.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_2_J3_1.L J3_2_J3_1" />
    </person>
    <person id="ped_172" depart="689.00">
        <walk edges="J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L" />
    </person>
    <person id="ped_173" depart="693.00">
        <walk edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_4_J1_3 J1_4_J0_4" />
    </person>
    <person id="ped_174" depart="697.00">
        <walk edges="J3_4_J3_5 J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L J5_3_J4_3 J6_3_J5_3" />
    </person>
    <person id="ped_175" depart="701.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_176" depart="705.00">
        <walk edges="J4_1_J4_2.L J4_1_J4_2 J4_1_J3_1 J3_1_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_177" depart="709.00">
        <walk edges="J6_2_J5_2.L J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_178" depart="713.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_179" depart="717.00">
        <walk edges="J6_3_J6_4.L J6_3_J6_4 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J3_3_J3_2" />
    </person>
    <person id="ped_180" depart="721.00">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1 J3_1_J4_1 J4_0_J4_1.L J4_0_J4_1 J5_0_J4_0" />
    </person>
    <person id="ped_181" depart="725.00">
        <walk edges="J4_4_J3_4.L J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_182" depart="729.00">
        <walk edges="J6_5_J5_5 J6_4_J6_5 J6_3_J6_4.L J6_3_J6_4 J6_2_J6_3 J6_1_J6_2.L" />
    </person>
    <person id="ped_183" depart="733.00">
        <walk edges="J3_0_J3_1.L J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1" />
    </person>
    <person id="ped_184" depart="737.00">
        <walk edges="J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J0_4 J1_4_J0_4.L J0_4_J0_3" />
    </person>
    <person id="ped_185" depart="741.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_186" depart="745.00">
        <walk edges="J3_1_J3_0 J3_1_J2_1 J2_2_J2_1.L J2_2_J2_1" />
    </person>
    <person id="ped_187" depart="749.00">
        <walk edges="J2_4_J3_4 J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L" />
    </person>
    <person id="ped_188" depart="753.00">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3 J6_2_J6_3" />
    </person>
    <person id="ped_189" depart="757.00">
        <walk edges="J1_5_J0_5 J1_4_J1_5 J1_3_J1_4 J1_2_J1_3 J1_1_J1_2" />
    </person>
    <person id="ped_190" depart="761.00">
        <walk edges="J2_4_J2_3.L J2_4_J2_3 J2_4_J3_4 J2_4_J3_4.L J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L" />
    </person>
    <person id="ped_191" depart="765.00">
        <walk edges="J3_5_J4_5 J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J4_3_J3_3" />
    </person>
    <person id="ped_192" depart="769.00">
        <walk edges="J5_2_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5" />
    </person>
    <person id="ped_193" depart="773.00">
        <walk edges="J3_3_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L" />
    </person>
    <person id="ped_194" depart="777.00">
        <walk edges="J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L" />
    </person>
    <person id="ped_195" depart="781.00">
        <walk edges="J1_0_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L" />
    </person>
    <person id="ped_196" depart="785.00">
        <walk edges="J3_1_J3_0 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J6_3" />
    </person>
    <person id="ped_197" depart="789.00">
        <walk edges="J1_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4 J2_5_EL_north_T EL_north_T_J3_5" />
    </person>
    <person id="ped_198" depart="793.00">
        <walk edges="J2_2_J3_2.L J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4" />
    </person>
    <person id="ped_199" depart="797.00">
        <walk edges="J1_1_J1_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_200" depart="801.00">
        <walk edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L EL_north_T_J2_5.L" />
    </person>
    <person id="ped_201" depart="805.00">
        <walk edges="J5_0_J4_0 J5_0_J5_1 J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J6_4" />
    </person>
    <person id="ped_202" depart="809.00">
        <walk edges="J0_1_J1_1 J1_2_J1_1 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </person>
    <person id="ped_203" depart="813.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5" />
    </person>
    <person id="ped_204" depart="817.00">
        <walk edges="J0_5_J0_4.L J0_4_J1_4 J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3" />
    </person>
    <person id="ped_205" depart="821.00">
        <walk edges="J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3" />
    </person>
    <person id="ped_206" depart="825.00">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_4_J6_4" />
    </person>
    <person id="ped_207" depart="829.00">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_208" depart="833.00">
        <walk edges="J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4 J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L" />
    </person>
    <person id="ped_209" depart="837.00">
        <walk edges="J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_4_J2_4 J3_4_J2_4.L" />
    </person>
    <person id="ped_210" depart="841.00">
        <walk edges="J3_4_J3_5.L J3_5_J4_5 J4_5_J5_5 J5_5_J5_4" />
    </person>
    <person id="ped_211" depart="845.00">
        <walk edges="J0_3_J0_4 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L J6_2_J5_2 J6_2_J6_1" />
    </person>
    <person id="ped_212" depart="849.00">
        <walk edges="J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J5_4_J5_5 J5_3_J5_4" />
    </person>
    <person id="ped_213" depart="853.00">
        <walk edges="J5_2_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L" />
    </person>
    <person id="ped_214" depart="857.00">
        <walk edges="EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0 J6_0_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_5_J6_4" />
    </person>
    <person id="ped_215" depart="861.00">
        <walk edges="J4_1_J4_0.L J4_1_J4_0 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J5_3" />
    </person>
    <person id="ped_216" depart="865.00">
        <walk edges="J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1" />
    </person>
    <person id="ped_217" depart="869.00">
        <walk edges="J1_4_J1_5 J1_3_J1_4 J2_3_J1_3 J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3" />
    </person>
    <person id="ped_218" depart="873.00">
        <walk edges="J4_4_J5_4.L J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J6_0_J5_0" />
    </person>
    <person id="ped_219" depart="877.00">
        <walk edges="J3_5_J4_5 J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0" />
    </person>
    <person id="ped_220" depart="881.00">
        <walk edges="J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J4_0 J4_1_J4_0.L" />
    </person>
    <person id="ped_221" depart="885.00">
        <walk edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_222" depart="889.00">
        <walk edges="J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_0_J4_1.L J4_0_J4_1 J5_0_J4_0" />
    </person>
    <person id="ped_223" depart="893.00">
        <walk edges="EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J3_4 J3_3_J3_4.L J3_4_J3_5" />
    </person>
    <person id="ped_224" depart="897.00">
        <walk edges="J5_2_J6_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_0_J0_1" />
    </person>
    <person id="ped_225" depart="901.00">
        <walk edges="J1_2_J0_2 J1_3_J1_2 J1_4_J1_3 J1_5_J1_4 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J6_5_J5_5" />
    </person>
    <person id="ped_226" depart="905.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L" />
    </person>
    <person id="ped_227" depart="909.00">
        <walk edges="EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_228" depart="913.00">
        <walk edges="J0_1_J0_2 J0_2_J0_3 J1_3_J0_3 J1_4_J1_3 J1_5_J1_4" />
    </person>
    <person id="ped_229" depart="917.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_0_J3_1 J3_0_J3_1.L J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J5_2" />
    </person>
    <person id="ped_230" depart="921.00">
        <walk edges="J3_1_J3_0 J3_1_J2_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L" />
    </person>
    <person id="ped_231" depart="925.00">
        <walk edges="J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_2_J5_2" />
    </person>
    <person id="ped_232" depart="929.00">
        <walk edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </person>
    <person id="ped_233" depart="933.00">
        <walk edges="J0_1_J0_0 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L" />
    </person>
    <person id="ped_234" depart="937.00">
        <walk edges="J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5 J3_4_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5" />
    </person>
    <person id="ped_235" depart="941.00">
        <walk edges="J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3 J6_3_J6_4 J6_3_J6_4.L" />
    </person>
    <person id="ped_236" depart="945.00">
        <walk edges="J3_1_J4_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4" />
    </person>
    <person id="ped_237" depart="949.00">
        <walk edges="J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J3_4_J2_4.L" />
    </person>
    <person id="ped_238" depart="953.00">
        <walk edges="J5_0_J4_0 J4_0_J4_1 J4_0_J4_1.L J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L" />
    </person>
    <person id="ped_239" depart="957.00">
        <walk edges="J3_5_J4_5 J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="ped_240" depart="961.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_241" depart="965.00">
        <walk edges="J4_4_J3_4.L J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_242" depart="969.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L" />
    </person>
    <person id="ped_243" depart="973.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J3_4 J3_3_J3_4.L J3_4_J4_4 J3_4_J4_4.L" />
    </person>
    <person id="ped_244" depart="977.00">
        <walk edges="J3_4_J2_4.L J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3" />
    </person>
    <person id="ped_245" depart="981.00">
        <walk edges="J1_3_J1_2 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J6_3 J6_4_J6_3" />
    </person>
    <person id="ped_246" depart="985.00">
        <walk edges="J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3" />
    </person>
    <person id="ped_247" depart="989.00">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_4_J4_3.L" />
    </person>
    <person id="ped_248" depart="993.00">
        <walk edges="J1_1_J2_1 J2_1_J2_2 J2_1_J2_2.L J3_2_J2_2.L" />
    </person>
    <person id="ped_249" depart="997.00">
        <walk edges="J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_250" depart="1001.00">
        <walk edges="J6_2_J6_1 J6_2_J5_2 J6_2_J5_2.L J5_2_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_251" depart="1005.00">
        <walk edges="J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_4_J6_4" />
    </person>
    <person id="ped_252" depart="1009.00">
        <walk edges="J3_4_J2_4.L J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J6_1_J5_1" />
    </person>
    <person id="ped_253" depart="1013.00">
        <walk edges="J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J6_4_J5_4.L" />
    </person>
    <person id="ped_254" depart="1017.00">
        <walk edges="J4_4_J5_4 J4_3_J4_4.L J4_3_J4_4 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_255" depart="1021.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L" />
    </person>
    <person id="ped_256" depart="1025.00">
        <walk edges="J1_5_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J5_1" />
    </person>
    <person id="ped_257" depart="1029.00">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 J1_2_J1_3 J2_3_J1_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J2_4_J3_4.L" />
    </person>
    <person id="ped_258" depart="1033.00">
        <walk edges="J4_3_J4_4 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_259" depart="1037.00">
        <walk edges="J2_5_J1_5 J2_5_J2_4 J2_5_J2_4.L J1_4_J2_4.L J1_4_J2_4" />
    </person>
    <person id="ped_260" depart="1041.00">
        <walk edges="J4_3_J4_4 J4_3_J5_3 J5_2_J5_3 J5_2_J6_2 J5_2_J6_2.L" />
    </person>
    <person id="ped_261" depart="1045.00">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3" />
    </person>
    <person id="ped_262" depart="1049.00">
        <walk edges="J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J5_4_J5_5 J5_3_J5_4 J5_2_J5_3 J5_1_J5_2 J5_1_J6_1" />
    </person>
    <person id="ped_263" depart="1053.00">
        <walk edges="J5_1_J5_2 J5_1_J4_1 J4_2_J4_1.L J4_2_J4_1" />
    </person>
    <person id="ped_264" depart="1057.00">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J5_1_J5_0" />
    </person>
    <person id="ped_265" depart="1061.00">
        <walk edges="J1_2_J2_2.L J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J3_4 J3_3_J3_4.L J4_4_J3_4.L" />
    </person>
    <person id="ped_266" depart="1065.00">
        <walk edges="J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3" />
    </person>
    <person id="ped_267" depart="1069.00">
        <walk edges="J4_0_J3_0 J4_0_J4_1 J4_0_J4_1.L J4_1_J5_1 J6_1_J5_1" />
    </person>
    <person id="ped_268" depart="1073.00">
        <walk edges="J5_0_J6_0 J4_0_J5_0 J4_1_J4_0.L J4_1_J4_0 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_269" depart="1077.00">
        <walk edges="J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L J5_4_J4_4" />
    </person>
    <person id="ped_270" depart="1081.00">
        <walk edges="J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T" />
    </person>
    <person id="ped_271" depart="1085.00">
        <walk edges="J6_1_J6_2 J6_1_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1" />
    </person>
    <person id="ped_272" depart="1089.00">
        <walk edges="J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5" />
    </person>
    <person id="ped_273" depart="1093.00">
        <walk edges="J2_4_J3_4 J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_2_J3_3.L J3_2_J3_3 J3_2_J4_2" />
    </person>
    <person id="ped_274" depart="1097.00">
        <walk edges="J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_275" depart="1101.00">
        <walk edges="J0_4_J0_3 J0_2_J0_3" />
    </person>
    <person id="ped_276" depart="1105.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1 J2_0_J2_1.L" />
    </person>
    <person id="ped_277" depart="1109.00">
        <walk edges="J2_1_J2_0 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4" />
    </person>
    <person id="ped_278" depart="1113.00">
        <walk edges="J4_5_J3_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_3_J3_4.L" />
    </person>
    <person id="ped_279" depart="1117.00">
        <walk edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_3_J2_2.L" />
    </person>
    <person id="ped_280" depart="1121.00">
        <walk edges="J5_5_J4_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2 J4_2_J5_2.L J4_2_J5_2 J4_1_J4_2.L" />
    </person>
    <person id="ped_281" depart="1125.00">
        <walk edges="J4_3_J4_4 J5_3_J4_3 J6_3_J5_3 J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2" />
    </person>
    <person id="ped_282" depart="1129.00">
        <walk edges="J4_5_J3_5 J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </person>
    <person id="ped_283" depart="1133.00">
        <walk edges="J0_5_J0_4.L J0_4_J1_4 J0_4_J1_4.L J1_4_J2_4 J1_4_J2_4.L J2_4_J3_4 J2_4_J3_4.L" />
    </person>
    <person id="ped_284" depart="1137.00">
        <walk edges="J4_0_J4_1.L J4_0_J4_1 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0" />
    </person>
    <person id="ped_285" depart="1141.00">
        <walk edges="J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_286" depart="1145.00">
        <walk edges="J0_3_J0_2.L J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_287" depart="1149.00">
        <walk edges="J5_4_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_2_J0_3" />
    </person>
    <person id="ped_288" depart="1153.00">
        <walk edges="J4_3_J4_4 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </person>
    <person id="ped_289" depart="1157.00">
        <walk edges="J5_5_J5_4 J5_4_J5_3 J4_3_J5_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_290" depart="1161.00">
        <walk edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_291" depart="1165.00">
        <walk edges="J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5" />
    </person>
    <person id="ped_292" depart="1169.00">
        <walk edges="J3_3_J3_4.L J4_4_J3_4.L J4_4_J3_4 J4_4_J4_5 J4_4_J4_5.L" />
    </person>
    <person id="ped_293" depart="1173.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_294" depart="1177.00">
        <walk edges="J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_295" depart="1181.00">
        <walk edges="J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2.L" />
    </person>
    <person id="ped_296" depart="1185.00">
        <walk edges="J2_0_J1_0 J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J6_5_J5_5" />
    </person>
    <person id="ped_297" depart="1189.00">
        <walk edges="J6_4_J6_3 J5_4_J6_4.L J5_4_J6_4 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J1_4_J2_4.L J1_4_J2_4 J0_4_J1_4.L J0_4_J1_4" />
    </person>
    <person id="ped_298" depart="1193.00">
        <walk edges="J2_0_EL_south_T J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_299" depart="1197.00">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4 EL_north_T_J3_5 J2_5_EL_north_T" />
    </person>
    <person id="ped_300" depart="1201.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_301" depart="1205.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_302" depart="1209.00">
        <walk edges="J5_4_J6_4.L J5_4_J6_4 J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_303" depart="1213.00">
        <walk edges="J5_5_J6_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2 J4_2_J5_2.L" />
    </person>
    <person id="ped_304" depart="1217.00">
        <walk edges="J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_305" depart="1221.00">
        <walk edges="J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_306" depart="1225.00">
        <walk edges="J0_2_J0_3 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J2_1_J1_1 J2_1_J3_1" />
    </person>
    <person id="ped_307" depart="1229.00">
        <walk edges="J6_1_J6_0 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J6_5 J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L" />
    </person>
    <person id="ped_308" depart="1233.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J6_4_J5_4.L" />
    </person>
    <person id="ped_309" depart="1237.00">
        <walk edges="J0_3_J0_2 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_2_J3_3.L J3_2_J3_3 J4_2_J3_2.L" />
    </person>
    <person id="ped_310" depart="1241.00">
        <walk edges="J5_1_J5_2 J5_2_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_311" depart="1245.00">
        <walk edges="J4_1_J5_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J4_4 J4_3_J4_4.L J4_4_J4_5 J4_4_J4_5.L" />
    </person>
    <person id="ped_312" depart="1249.00">
        <walk edges="J1_5_J1_4 J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J5_0_J5_1" />
    </person>
    <person id="ped_313" depart="1253.00">
        <walk edges="J4_2_J5_2 J4_2_J4_3 J4_2_J4_3.L J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_314" depart="1257.00">
        <walk edges="J2_0_J2_1.L J2_1_J3_1 J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_315" depart="1261.00">
        <walk edges="J0_1_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_316" depart="1265.00">
        <walk edges="J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_3_J1_3" />
    </person>
    <person id="ped_317" depart="1269.00">
        <walk edges="J3_5_J4_5 J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5 J0_5_J0_4 J0_5_J0_4.L J0_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </person>
    <person id="ped_318" depart="1273.00">
        <walk edges="J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J3_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_319" depart="1277.00">
        <walk edges="J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J5_4 J6_4_J5_4.L J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_320" depart="1281.00">
        <walk edges="J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T" />
    </person>
    <person id="ped_321" depart="1285.00">
        <walk edges="J3_1_J3_2.L J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_322" depart="1289.00">
        <walk edges="J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3" />
    </person>
    <person id="ped_323" depart="1293.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J1_3" />
    </person>
    <person id="ped_324" depart="1297.00">
        <walk edges="J0_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J6_3" />
    </person>
    <person id="ped_325" depart="1301.00">
        <walk edges="J3_0_J3_1.L J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </person>
    <person id="ped_326" depart="1305.00">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J1_1" />
    </person>
    <person id="ped_327" depart="1309.00">
        <walk edges="J5_4_J6_4 J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5" />
    </person>
    <person id="ped_328" depart="1313.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L" />
    </person>
    <person id="ped_329" depart="1317.00">
        <walk edges="J5_5_J5_4 J4_5_J5_5 J3_5_J4_5 J3_5_J3_4 J3_5_J3_4.L" />
    </person>
    <person id="ped_330" depart="1321.00">
        <walk edges="J4_3_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_331" depart="1325.00">
        <walk edges="EL_north_T_J3_5 J3_5_J4_5 J4_5_J5_5 J5_4_J5_5 J5_3_J5_4 J5_2_J5_3 J5_1_J5_2 J5_0_J5_1 J6_0_J5_0" />
    </person>
    <person id="ped_332" depart="1329.00">
        <walk edges="J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2.L J0_2_J1_2 J0_2_J0_1" />
    </person>
    <person id="ped_333" depart="1333.00">
        <walk edges="J5_0_J4_0 J5_1_J5_0 J5_2_J5_1 J5_3_J5_2 J4_3_J5_3 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5" />
    </person>
    <person id="ped_334" depart="1337.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L" />
    </person>
    <person id="ped_335" depart="1341.00">
        <walk edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J5_1 J5_1_J6_1 J6_1_J6_0" />
    </person>
    <person id="ped_336" depart="1345.00">
        <walk edges="J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_337" depart="1349.00">
        <walk edges="J6_3_J6_4.L J6_3_J6_4 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1" />
    </person>
    <person id="ped_338" depart="1353.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_339" depart="1357.00">
        <walk edges="J6_3_J5_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J1_2_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_340" depart="1361.00">
        <walk edges="J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2.L J4_3_J4_2 J4_3_J5_3 J5_3_J6_3" />
    </person>
    <person id="ped_341" depart="1365.00">
        <walk edges="J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J6_4_J5_4.L" />
    </person>
    <person id="ped_342" depart="1369.00">
        <walk edges="J5_3_J6_3 J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1 J3_0_EL_south_T EL_south_T_J2_0" />
    </person>
    <person id="ped_343" depart="1373.00">
        <walk edges="J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2.L" />
    </person>
    <person id="ped_344" depart="1377.00">
        <walk edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_345" depart="1381.00">
        <walk edges="J1_4_J1_5 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_4_J4_4" />
    </person>
    <person id="ped_346" depart="1385.00">
        <walk edges="J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J4_5_J5_5 J5_5_J5_4 J5_4_J5_3" />
    </person>
    <person id="ped_347" depart="1389.00">
        <walk edges="J5_2_J6_2.L J5_2_J6_2 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L" />
    </person>
    <person id="ped_348" depart="1393.00">
        <walk edges="J2_1_J1_1 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J4_5 J4_4_J4_5.L" />
    </person>
    <person id="ped_349" depart="1397.00">
        <walk edges="J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J4_3_J3_3 J4_4_J4_3.L" />
    </person>
    <person id="ped_350" depart="1401.00">
        <walk edges="J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_4_J1_4" />
    </person>
    <person id="ped_351" depart="1405.00">
        <walk edges="EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J0_4" />
    </person>
    <person id="ped_352" depart="1409.00">
        <walk edges="J4_0_J5_0 J4_1_J4_0.L J4_1_J4_0 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_353" depart="1413.00">
        <walk edges="J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5" />
    </person>
    <person id="ped_354" depart="1417.00">
        <walk edges="J0_0_J0_1 J1_1_J0_1 J1_1_J1_2" />
    </person>
    <person id="ped_355" depart="1421.00">
        <walk edges="J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_356" depart="1425.00">
        <walk edges="J6_1_J5_1 J5_1_J5_2 J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L" />
    </person>
    <person id="ped_357" depart="1429.00">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_1_J4_2.L J4_1_J4_2 J3_1_J4_1" />
    </person>
    <person id="ped_358" depart="1433.00">
        <walk edges="J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J6_3_J5_3" />
    </person>
    <person id="ped_359" depart="1437.00">
        <walk edges="J3_2_J3_3 J3_2_J3_3.L J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L" />
    </person>
    <person id="ped_360" depart="1441.00">
        <walk edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_4_J6_4 J5_4_J6_4.L" />
    </person>
    <person id="ped_361" depart="1445.00">
        <walk edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J0_2_J1_2.L J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_362" depart="1449.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J2_3_J1_3 J2_3_J2_4" />
    </person>
    <person id="ped_363" depart="1453.00">
        <walk edges="J3_0_EL_south_T J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4" />
    </person>
    <person id="ped_364" depart="1457.00">
        <walk edges="J5_3_J5_4 J5_3_J4_3 J4_3_J3_3 J3_4_J3_3.L J3_4_J3_3" />
    </person>
    <person id="ped_365" depart="1461.00">
        <walk edges="J6_2_J6_3 J6_2_J5_2 J6_2_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </person>
    <person id="ped_366" depart="1465.00">
        <walk edges="J5_1_J5_0 J4_1_J5_1 J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_367" depart="1469.00">
        <walk edges="J0_1_J0_2 J0_2_J0_3 J1_3_J0_3 J1_4_J1_3 J1_4_J1_5" />
    </person>
    <person id="ped_368" depart="1473.00">
        <walk edges="J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_369" depart="1477.00">
        <walk edges="J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1" />
    </person>
    <person id="ped_370" depart="1481.00">
        <walk edges="J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_371" depart="1485.00">
        <walk edges="J5_3_J5_4 J4_3_J5_3 J3_3_J4_3 J3_3_J3_2 J3_3_J3_2.L J2_2_J3_2.L J2_2_J3_2" />
    </person>
    <person id="ped_372" depart="1489.00">
        <walk edges="J3_3_J2_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1" />
    </person>
    <person id="ped_373" depart="1493.00">
        <walk edges="J4_0_J4_1.L J3_1_J4_1 J2_1_J3_1" />
    </person>
    <person id="ped_374" depart="1497.00">
        <walk edges="J2_0_EL_south_T J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5" />
    </person>
    <person id="ped_375" depart="1501.00">
        <walk edges="J1_4_J1_5 J1_4_J1_3 J1_3_J1_2 J0_2_J1_2.L" />
    </person>
    <person id="ped_376" depart="1505.00">
        <walk edges="J5_2_J6_2 J5_2_J5_3 J4_3_J5_3 J4_3_J4_4" />
    </person>
    <person id="ped_377" depart="1509.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_378" depart="1513.00">
        <walk edges="J5_4_J6_4.L J5_4_J6_4 J5_4_J5_3 J4_3_J5_3 J3_3_J4_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_379" depart="1517.00">
        <walk edges="J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J1_1_J2_1" />
    </person>
    <person id="ped_380" depart="1521.00">
        <walk edges="J6_0_J6_1 J5_0_J6_0 J4_0_J5_0 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3" />
    </person>
    <person id="ped_381" depart="1525.00">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_382" depart="1529.00">
        <walk edges="J4_1_J4_2 J5_1_J4_1 J6_1_J5_1 J6_0_J6_1" />
    </person>
    <person id="ped_383" depart="1533.00">
        <walk edges="J4_4_J4_5.L J4_4_J4_5 J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_3_J6_4.L J6_3_J6_4" />
    </person>
    <person id="ped_384" depart="1537.00">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J5_4" />
    </person>
    <person id="ped_385" depart="1541.00">
        <walk edges="J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J0_3_J1_3 J0_2_J0_3 J0_2_J0_1" />
    </person>
    <person id="ped_386" depart="1545.00">
        <walk edges="J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J5_4_J6_4" />
    </person>
    <person id="ped_387" depart="1549.00">
        <walk edges="J0_0_J0_1 J1_1_J0_1 J1_2_J1_1 J1_2_J1_3 J1_3_J1_4 J1_4_J1_5" />
    </person>
    <person id="ped_388" depart="1553.00">
        <walk edges="J3_3_J3_4.L J3_3_J3_4 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1" />
    </person>
    <person id="ped_389" depart="1557.00">
        <walk edges="J3_4_J2_4 J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J5_4_J6_4 J5_4_J6_4.L" />
    </person>
    <person id="ped_390" depart="1561.00">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_391" depart="1565.00">
        <walk edges="J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </person>
    <person id="ped_392" depart="1569.00">
        <walk edges="J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J6_1_J5_1" />
    </person>
    <person id="ped_393" depart="1573.00">
        <walk edges="J5_3_J5_2 J4_3_J5_3 J4_4_J4_3.L J4_4_J4_3 J4_4_J3_4 J4_4_J3_4.L" />
    </person>
    <person id="ped_394" depart="1577.00">
        <walk edges="J6_1_J5_1 J5_1_J4_1 J4_2_J4_1.L" />
    </person>
    <person id="ped_395" depart="1581.00">
        <walk edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J6_2_J5_2.L J6_2_J5_2 J6_3_J6_2" />
    </person>
    <person id="ped_396" depart="1585.00">
        <walk edges="J4_1_J4_0 J4_2_J4_1.L J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2 J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_397" depart="1589.00">
        <walk edges="J6_5_J6_4 J5_5_J6_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J2_4" />
    </person>
    <person id="ped_398" depart="1593.00">
        <walk edges="J6_1_J6_2.L J6_1_J6_2 J6_1_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </person>
    <person id="ped_399" depart="1597.00">
        <walk edges="J1_4_J1_5 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_400" depart="1601.00">
        <walk edges="J4_2_J4_3.L J4_2_J4_3 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_401" depart="1605.00">
        <walk edges="J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_0_J3_1.L" />
    </person>
    <person id="ped_402" depart="1609.00">
        <walk edges="EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_403" depart="1613.00">
        <walk edges="J2_4_J2_3 J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_3_J4_4.L J4_3_J4_4" />
    </person>
    <person id="ped_404" depart="1617.00">
        <walk edges="J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_1_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4" />
    </person>
    <person id="ped_405" depart="1621.00">
        <walk edges="J2_3_J3_3 J2_3_J1_3 J1_4_J1_3 J0_4_J1_4.L" />
    </person>
    <person id="ped_406" depart="1625.00">
        <walk edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1 J3_1_J4_1 J4_1_J5_1 J5_1_J6_1 J6_1_J6_0" />
    </person>
    <person id="ped_407" depart="1629.00">
        <walk edges="J5_3_J5_2 J4_2_J5_2.L J4_2_J5_2 J4_2_J4_1 J4_2_J4_1.L" />
    </person>
    <person id="ped_408" depart="1633.00">
        <walk edges="J0_2_J0_3 J0_2_J1_2 J0_2_J1_2.L J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_1_J4_2.L" />
    </person>
    <person id="ped_409" depart="1637.00">
        <walk edges="EL_south_T_J3_0 J2_0_EL_south_T J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J1_4_J2_4.L" />
    </person>
    <person id="ped_410" depart="1641.00">
        <walk edges="J0_2_J1_2.L J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J4_2_J4_3" />
    </person>
    <person id="ped_411" depart="1645.00">
        <walk edges="J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_412" depart="1649.00">
        <walk edges="J6_5_J6_4 J6_4_J6_3 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3" />
    </person>
    <person id="ped_413" depart="1653.00">
        <walk edges="J5_3_J5_4 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_3_J1_2" />
    </person>
    <person id="ped_414" depart="1657.00">
        <walk edges="J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4" />
    </person>
    <person id="ped_415" depart="1661.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J2_4_J3_4.L J2_4_J3_4 J2_4_J2_3" />
    </person>
    <person id="ped_416" depart="1665.00">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J1_1_J2_1 J0_1_J1_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_417" depart="1669.00">
        <walk edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_418" depart="1673.00">
        <walk edges="J1_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_419" depart="1677.00">
        <walk edges="J1_0_J0_0 J1_0_J1_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1" />
    </person>
    <person id="ped_420" depart="1681.00">
        <walk edges="J3_0_J3_1.L J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T" />
    </person>
    <person id="ped_421" depart="1685.00">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J2_2_J3_2.L J2_2_J3_2 J2_1_J2_2.L J2_1_J2_2" />
    </person>
    <person id="ped_422" depart="1689.00">
        <walk edges="J5_4_J5_3 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5 J3_4_J3_5.L" />
    </person>
    <person id="ped_423" depart="1693.00">
        <walk edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3" />
    </person>
    <person id="ped_424" depart="1697.00">
        <walk edges="J5_4_J6_4.L J5_4_J6_4 J5_4_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_425" depart="1701.00">
        <walk edges="J4_3_J5_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_426" depart="1705.00">
        <walk edges="J1_1_J2_1 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_427" depart="1709.00">
        <walk edges="J5_2_J5_3 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_428" depart="1713.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </person>
    <person id="ped_429" depart="1717.00">
        <walk edges="J0_5_J0_4 J0_5_J0_4.L J0_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_430" depart="1721.00">
        <walk edges="J0_2_J0_3 J1_3_J0_3 J1_4_J1_3 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L" />
    </person>
    <person id="ped_431" depart="1725.00">
        <walk edges="J4_5_J4_4 J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T J1_5_J2_5 J0_5_J1_5 J0_4_J0_5" />
    </person>
    <person id="ped_432" depart="1729.00">
        <walk edges="J1_0_J1_1 J1_1_J1_2 J2_2_J1_2.L" />
    </person>
    <person id="ped_433" depart="1733.00">
        <walk edges="J5_3_J4_3 J5_4_J5_3 J5_5_J5_4" />
    </person>
    <person id="ped_434" depart="1737.00">
        <walk edges="J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_435" depart="1741.00">
        <walk edges="EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1" />
    </person>
    <person id="ped_436" depart="1745.00">
        <walk edges="J6_1_J6_2 J6_1_J5_1 J5_1_J4_1 J4_2_J4_1.L" />
    </person>
    <person id="ped_437" depart="1749.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J0_2_J1_2.L" />
    </person>
    <person id="ped_438" depart="1753.00">
        <walk edges="J4_0_J4_1.L J4_1_J5_1 J5_2_J5_1 J6_2_J5_2.L" />
    </person>
    <person id="ped_439" depart="1757.00">
        <walk edges="J1_5_J2_5 J2_5_EL_north_T EL_north_T_J3_5 J3_5_J4_5" />
    </person>
    <person id="ped_440" depart="1761.00">
        <walk edges="J2_3_J2_2 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_441" depart="1765.00">
        <walk edges="J4_2_J5_2 J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_4_J2_4" />
    </person>
    <person id="ped_442" depart="1769.00">
        <walk edges="J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J2_4 J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J1_3_J2_3" />
    </person>
    <person id="ped_443" depart="1773.00">
        <walk edges="J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 EL_south_T_J2_0 EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0" />
    </person>
    <person id="ped_444" depart="1777.00">
        <walk edges="J6_4_J6_5 J6_3_J6_4.L J6_3_J6_4 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_445" depart="1781.00">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L" />
    </person>
    <person id="ped_446" depart="1785.00">
        <walk edges="EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_447" depart="1789.00">
        <walk edges="J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_448" depart="1793.00">
        <walk edges="J5_5_J6_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </person>
    <person id="ped_449" depart="1797.00">
        <walk edges="J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_1_J4_1" />
    </person>
    <person id="ped_450" depart="1801.00">
        <walk edges="J1_2_J0_2.L J0_2_J0_3 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4 J1_5_J0_5" />
    </person>
    <person id="ped_451" depart="1805.00">
        <walk edges="J0_4_J1_4.L J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J4_4_J3_4.L J4_4_J3_4 J4_4_J4_5" />
    </person>
    <person id="ped_452" depart="1809.00">
        <walk edges="J4_5_J5_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_3_J3_4.L" />
    </person>
    <person id="ped_453" depart="1813.00">
        <walk edges="J4_5_J5_5 J4_4_J4_5.L J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_3_J5_3" />
    </person>
    <person id="ped_454" depart="1817.00">
        <walk edges="J5_0_J5_1 J5_2_J5_1 J5_3_J5_2 J4_3_J5_3 J3_3_J4_3 J3_3_J2_3" />
    </person>
    <person id="ped_455" depart="1821.00">
        <walk edges="J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L" />
    </person>
    <person id="ped_456" depart="1825.00">
        <walk edges="J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_1_J5_1" />
    </person>
    <person id="ped_457" depart="1829.00">
        <walk edges="J3_2_J3_3 J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </person>
    <person id="ped_458" depart="1833.00">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J1_4_J2_4.L" />
    </person>
    <person id="ped_459" depart="1837.00">
        <walk edges="J3_1_J3_2 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L" />
    </person>
    <person id="ped_460" depart="1841.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5 J0_5_J0_4 J0_5_J0_4.L J0_4_J0_3 J0_3_J0_2" />
    </person>
    <person id="ped_461" depart="1845.00">
        <walk edges="J4_3_J4_2.L J4_3_J4_2 J4_3_J5_3 J5_4_J5_3 J5_4_J5_5" />
    </person>
    <person id="ped_462" depart="1849.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2" />
    </person>
    <person id="ped_463" depart="1853.00">
        <walk edges="J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J5_1 J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J6_4_J5_4.L" />
    </person>
    <person id="ped_464" depart="1857.00">
        <walk edges="J6_3_J6_2 J6_4_J6_3 J6_4_J5_4 J6_4_J5_4.L J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T" />
    </person>
    <person id="ped_465" depart="1861.00">
        <walk edges="J4_1_J4_2.L J4_1_J4_2 J4_1_J5_1 J5_1_J5_0 J6_0_J5_0" />
    </person>
    <person id="ped_466" depart="1865.00">
        <walk edges="J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L J6_2_J5_2 J6_1_J6_2.L J6_1_J6_2 J6_0_J6_1" />
    </person>
    <person id="ped_467" depart="1869.00">
        <walk edges="J1_2_J0_2 J1_2_J1_1 J2_1_J1_1" />
    </person>
    <person id="ped_468" depart="1873.00">
        <walk edges="J1_2_J2_2.L J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_469" depart="1877.00">
        <walk edges="J6_3_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_470" depart="1881.00">
        <walk edges="J3_0_J4_0.L J3_0_J4_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_471" depart="1885.00">
        <walk edges="J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_472" depart="1889.00">
        <walk edges="J3_0_J4_0.L J3_0_J4_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4 EL_north_T_J3_5 EL_north_T_J2_5" />
    </person>
    <person id="ped_473" depart="1893.00">
        <walk edges="EL_north_T_J2_5 EL_north_T_J3_5 J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L" />
    </person>
    <person id="ped_474" depart="1897.00">
        <walk edges="J0_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_0_J4_1.L" />
    </person>
    <person id="ped_475" depart="1901.00">
        <walk edges="J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_476" depart="1905.00">
        <walk edges="J2_1_J3_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="ped_477" depart="1909.00">
        <walk edges="J2_3_J2_2 J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="ped_478" depart="1913.00">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J4_0 J4_1_J4_0.L" />
    </person>
    <person id="ped_479" depart="1917.00">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J6_2 J5_2_J6_2.L J6_1_J6_2.L J6_1_J6_2" />
    </person>
    <person id="ped_480" depart="1921.00">
        <walk edges="J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J5_2_J5_1 J5_2_J6_2" />
    </person>
    <person id="ped_481" depart="1925.00">
        <walk edges="J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J2_4_J3_4.L J2_4_J3_4" />
    </person>
    <person id="ped_482" depart="1929.00">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L" />
    </person>
    <person id="ped_483" depart="1933.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J5_1_J4_1" />
    </person>
    <person id="ped_484" depart="1937.00">
        <walk edges="J2_4_J3_4 J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_2_J3_3.L J3_2_J3_3 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_485" depart="1941.00">
        <walk edges="J5_5_J6_5 J5_5_J5_4 J5_4_J5_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="ped_486" depart="1945.00">
        <walk edges="J1_4_J1_5 J1_3_J1_4 J1_2_J1_3 J2_2_J1_2.L J2_2_J1_2" />
    </person>
    <person id="ped_487" depart="1949.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_0_J3_1 J3_0_J3_1.L J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J5_3_J4_3" />
    </person>
    <person id="ped_488" depart="1953.00">
        <walk edges="J1_2_J1_1 J1_3_J1_2 J1_4_J1_3 J1_5_J1_4 J2_5_J1_5 EL_north_T_J2_5.L" />
    </person>
    <person id="ped_489" depart="1957.00">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J3_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_490" depart="1961.00">
        <walk edges="J5_5_J6_5 J5_5_J5_4 J5_4_J5_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L" />
    </person>
    <person id="ped_491" depart="1965.00">
        <walk edges="J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_3_J6_4.L J6_3_J6_4 J6_2_J6_3 J6_1_J6_2.L" />
    </person>
    <person id="ped_492" depart="1969.00">
        <walk edges="J6_4_J6_5 J6_4_J5_4 J6_4_J5_4.L J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_5_J3_4.L J3_5_J3_4" />
    </person>
    <person id="ped_493" depart="1973.00">
        <walk edges="J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_4_J3_3.L J3_4_J3_3 J3_4_J2_4 J3_4_J2_4.L" />
    </person>
    <person id="ped_494" depart="1977.00">
        <walk edges="J5_0_J6_0 J5_1_J5_0 J5_2_J5_1 J5_3_J5_2 J4_3_J5_3 J4_3_J3_3" />
    </person>
    <person id="ped_495" depart="1981.00">
        <walk edges="J0_4_J1_4 J0_4_J1_4.L J1_5_J1_4 J2_5_J1_5" />
    </person>
    <person id="ped_496" depart="1985.00">
        <walk edges="J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L" />
    </person>
    <person id="ped_497" depart="1989.00">
        <walk edges="J5_0_J6_0 J5_1_J5_0 J5_2_J5_1 J5_3_J5_2" />
    </person>
    <person id="ped_498" depart="1993.00">
        <walk edges="J5_2_J6_2.L J5_2_J6_2 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_499" depart="1997.00">
        <walk edges="J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_500" depart="2001.00">
        <walk edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </person>
    <person id="ped_501" depart="2005.00">
        <walk edges="J1_1_J2_1 J1_1_J1_2 J1_2_J1_3 J2_3_J1_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5" />
    </person>
    <person id="ped_502" depart="2009.00">
        <walk edges="J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3 J6_3_J6_4 J6_3_J6_4.L" />
    </person>
    <person id="ped_503" depart="2013.00">
        <walk edges="J1_0_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J3_4 J3_3_J3_4.L J4_4_J3_4.L J4_4_J3_4" />
    </person>
    <person id="ped_504" depart="2017.00">
        <walk edges="J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4 J6_4_J5_4.L" />
    </person>
    <person id="ped_505" depart="2021.00">
        <walk edges="J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_3_J3_4.L J3_3_J3_4" />
    </person>
    <person id="ped_506" depart="2025.00">
        <walk edges="J1_5_J1_4 J1_4_J0_4 J1_4_J0_4.L J0_4_J0_3" />
    </person>
    <person id="ped_507" depart="2029.00">
        <walk edges="J3_0_EL_south_T J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J2_2_J3_2.L" />
    </person>
    <person id="ped_508" depart="2033.00">
        <walk edges="J1_4_J0_4 J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3 J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2" />
    </person>
    <person id="ped_509" depart="2037.00">
        <walk edges="J4_0_J5_0 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L" />
    </person>
    <person id="ped_510" depart="2041.00">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_511" depart="2045.00">
        <walk edges="J5_1_J4_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_512" depart="2049.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J3_4" />
    </person>
    <person id="ped_513" depart="2053.00">
        <walk edges="J3_2_J2_2 J3_2_J2_2.L J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_514" depart="2057.00">
        <walk edges="J3_0_J3_1.L J3_0_J3_1 J3_0_EL_south_T EL_south_T_J2_0 J2_0_J1_0" />
    </person>
    <person id="ped_515" depart="2061.00">
        <walk edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </person>
    <person id="ped_516" depart="2065.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J1_3 J1_3_J0_3 J0_2_J0_3" />
    </person>
    <person id="ped_517" depart="2069.00">
        <walk edges="J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </person>
    <person id="ped_518" depart="2073.00">
        <walk edges="J5_4_J4_4.L J4_3_J4_4.L J4_3_J4_4 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_519" depart="2077.00">
        <walk edges="J4_3_J5_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J3_1_J4_1" />
    </person>
    <person id="ped_520" depart="2081.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_1_J1_2" />
    </person>
    <person id="ped_521" depart="2085.00">
        <walk edges="J2_0_J2_1.L J2_0_J2_1 EL_south_T_J2_0 J3_0_EL_south_T J4_0_J3_0 J4_0_J4_1" />
    </person>
    <person id="ped_522" depart="2089.00">
        <walk edges="J1_3_J1_4 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J2_0_J1_0 J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0" />
    </person>
    <person id="ped_523" depart="2093.00">
        <walk edges="J1_0_J1_1 J1_2_J1_1 J1_3_J1_2" />
    </person>
    <person id="ped_524" depart="2097.00">
        <walk edges="J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J1_4_J1_3 J1_5_J1_4 J0_5_J1_5" />
    </person>
    <person id="ped_525" depart="2101.00">
        <walk edges="J4_3_J4_4 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_526" depart="2105.00">
        <walk edges="J0_4_J0_5 J0_4_J1_4 J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3" />
    </person>
    <person id="ped_527" depart="2109.00">
        <walk edges="J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_528" depart="2113.00">
        <walk edges="J2_3_J3_3 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4 J3_5_J4_5" />
    </person>
    <person id="ped_529" depart="2117.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J2_4_J1_4" />
    </person>
    <person id="ped_530" depart="2121.00">
        <walk edges="J4_5_J5_5 J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T J2_5_J2_4 J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J0_4_J1_4.L J0_4_J1_4 J0_3_J0_4" />
    </person>
    <person id="ped_531" depart="2125.00">
        <walk edges="J4_1_J5_1 J3_1_J4_1 J2_1_J3_1" />
    </person>
    <person id="ped_532" depart="2129.00">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_533" depart="2133.00">
        <walk edges="J5_2_J5_1 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_534" depart="2137.00">
        <walk edges="J0_4_J0_3 J0_4_J1_4 J0_4_J1_4.L J1_4_J2_4 J1_4_J2_4.L J2_3_J2_4.L" />
    </person>
    <person id="ped_535" depart="2141.00">
        <walk edges="J3_0_J4_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4 EL_north_T_J3_5 J2_5_EL_north_T" />
    </person>
    <person id="ped_536" depart="2145.00">
        <walk edges="J4_1_J5_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_537" depart="2149.00">
        <walk edges="J1_4_J2_4 J1_4_J2_4.L J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J6_4_J5_4.L J6_4_J5_4" />
    </person>
    <person id="ped_538" depart="2153.00">
        <walk edges="J6_5_J6_4 J6_4_J6_3 J5_3_J6_3 J5_2_J5_3 J5_2_J4_2 J5_2_J4_2.L" />
    </person>
    <person id="ped_539" depart="2157.00">
        <walk edges="J5_0_J5_1 J5_2_J5_1 J5_3_J5_2 J4_3_J5_3 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5" />
    </person>
    <person id="ped_540" depart="2161.00">
        <walk edges="J0_1_J1_1 J1_2_J1_1 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_541" depart="2165.00">
        <walk edges="J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_542" depart="2169.00">
        <walk edges="J5_3_J5_2 J5_4_J5_3 J5_5_J5_4 J4_5_J5_5 J3_5_J4_5 EL_north_T_J3_5" />
    </person>
    <person id="ped_543" depart="2173.00">
        <walk edges="J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J0_4 J1_4_J0_4.L J0_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_544" depart="2177.00">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_545" depart="2181.00">
        <walk edges="J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_546" depart="2185.00">
        <walk edges="J3_3_J3_2 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J5_4" />
    </person>
    <person id="ped_547" depart="2189.00">
        <walk edges="J4_3_J4_2.L J4_2_J3_2 J4_2_J3_2.L J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L" />
    </person>
    <person id="ped_548" depart="2193.00">
        <walk edges="J5_4_J4_4.L J5_4_J4_4 J5_4_J5_3 J5_3_J5_2 J5_2_J4_2" />
    </person>
    <person id="ped_549" depart="2197.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J3_2" />
    </person>
    <person id="ped_550" depart="2201.00">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_551" depart="2205.00">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J1_4_J0_4.L J1_4_J0_4 J1_4_J1_5" />
    </person>
    <person id="ped_552" depart="2209.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J4_4 J4_5_J4_4.L J3_4_J4_4.L" />
    </person>
    <person id="ped_553" depart="2213.00">
        <walk edges="EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J5_4_J5_5 J5_3_J5_4 J5_2_J5_3 J5_2_J6_2 J5_2_J6_2.L" />
    </person>
    <person id="ped_554" depart="2217.00">
        <walk edges="J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4 J1_5_J0_5 J2_5_J1_5" />
    </person>
    <person id="ped_555" depart="2221.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </person>
    <person id="ped_556" depart="2225.00">
        <walk edges="J5_4_J4_4.L J4_3_J4_4.L J4_3_J4_4 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_557" depart="2229.00">
        <walk edges="J4_0_J4_1.L J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J4_4 J4_3_J4_4.L J4_4_J4_5 J4_4_J4_5.L J5_5_J4_5.L" />
    </person>
    <person id="ped_558" depart="2233.00">
        <walk edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_0_J4_1.L J4_0_J4_1 J5_0_J4_0" />
    </person>
    <person id="ped_559" depart="2237.00">
        <walk edges="J4_5_J3_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_3_J3_4.L" />
    </person>
    <person id="ped_560" depart="2241.00">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J6_5_J5_5" />
    </person>
    <person id="ped_561" depart="2245.00">
        <walk edges="J4_0_J5_0 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J1_4_J2_4.L" />
    </person>
    <person id="ped_562" depart="2249.00">
        <walk edges="J3_1_J3_0.L J3_0_EL_south_T EL_south_T_J2_0 J2_1_J2_0.L J2_1_J2_0" />
    </person>
    <person id="ped_563" depart="2253.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_EL_south_T J2_0_EL_south_T J1_0_J2_0.L" />
    </person>
    <person id="ped_564" depart="2257.00">
        <walk edges="J0_0_J0_1 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L" />
    </person>
    <person id="ped_565" depart="2261.00">
        <walk edges="J1_5_J1_4 J1_5_J2_5 J2_5_EL_north_T EL_north_T_J3_5" />
    </person>
    <person id="ped_566" depart="2265.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1" />
    </person>
    <person id="ped_567" depart="2269.00">
        <walk edges="J6_1_J6_2 J6_1_J6_2.L J6_3_J6_2" />
    </person>
    <person id="ped_568" depart="2273.00">
        <walk edges="J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </person>
    <person id="ped_569" depart="2277.00">
        <walk edges="J3_5_J4_5 J4_5_J5_5 J5_4_J5_5 J6_4_J5_4.L J6_4_J5_4 J6_3_J6_4.L J6_3_J6_4 J6_2_J6_3 J6_1_J6_2.L" />
    </person>
    <person id="ped_570" depart="2281.00">
        <walk edges="J4_4_J5_4 J4_4_J5_4.L J5_4_J5_3 J5_2_J5_3 J5_2_J6_2" />
    </person>
    <person id="ped_571" depart="2285.00">
        <walk edges="J0_4_J0_3 J1_4_J0_4.L J1_4_J0_4 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4" />
    </person>
    <person id="ped_572" depart="2289.00">
        <walk edges="J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_3_J1_3 J1_4_J1_3 J1_5_J1_4" />
    </person>
    <person id="ped_573" depart="2293.00">
        <walk edges="J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </person>
    <person id="ped_574" depart="2297.00">
        <walk edges="J0_5_J1_5 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5" />
    </person>
    <person id="ped_575" depart="2301.00">
        <walk edges="J6_2_J6_3 J6_2_J5_2 J6_2_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2" />
    </person>
    <person id="ped_576" depart="2305.00">
        <walk edges="J5_5_J6_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J4_1_J5_1 J4_0_J4_1.L J4_0_J4_1 J4_0_J3_0" />
    </person>
    <person id="ped_577" depart="2309.00">
        <walk edges="J2_3_J2_4 J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_578" depart="2313.00">
        <walk edges="J6_3_J6_4 J6_3_J5_3 J5_4_J5_3" />
    </person>
    <person id="ped_579" depart="2317.00">
        <walk edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4" />
    </person>
    <person id="ped_580" depart="2321.00">
        <walk edges="J2_2_J3_2.L J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_581" depart="2325.00">
        <walk edges="J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J2_3 J2_3_J1_3" />
    </person>
    <person id="ped_582" depart="2329.00">
        <walk edges="J2_3_J2_2.L J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J6_2_J5_2.L J6_2_J5_2 J6_2_J6_3" />
    </person>
    <person id="ped_583" depart="2333.00">
        <walk edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_3_J1_4 J1_2_J1_3 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_584" depart="2337.00">
        <walk edges="J1_0_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1 J4_0_J4_1.L J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="ped_585" depart="2341.00">
        <walk edges="J6_1_J6_2.L J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_586" depart="2345.00">
        <walk edges="J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_587" depart="2349.00">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_588" depart="2353.00">
        <walk edges="J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </person>
    <person id="ped_589" depart="2357.00">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_590" depart="2361.00">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1" />
    </person>
    <person id="ped_591" depart="2365.00">
        <walk edges="J1_4_J2_4.L J1_4_J2_4 J1_3_J1_4 J1_2_J1_3 J1_1_J1_2" />
    </person>
    <person id="ped_592" depart="2369.00">
        <walk edges="J0_2_J0_3 J1_3_J0_3 J1_4_J1_3 J1_5_J1_4 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L" />
    </person>
    <person id="ped_593" depart="2373.00">
        <walk edges="J1_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J4_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_594" depart="2377.00">
        <walk edges="J5_2_J5_3 J5_1_J5_2 J5_0_J5_1 J4_0_J5_0 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T" />
    </person>
    <person id="ped_595" depart="2381.00">
        <walk edges="J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J6_1_J5_1" />
    </person>
    <person id="ped_596" depart="2385.00">
        <walk edges="J2_4_J2_5.L J2_4_J2_5 J2_4_J1_4 J2_4_J1_4.L J1_4_J1_3 J1_3_J0_3 J0_2_J0_3 J0_1_J0_2" />
    </person>
    <person id="ped_597" depart="2389.00">
        <walk edges="J0_2_J1_2.L J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L" />
    </person>
    <person id="ped_598" depart="2393.00">
        <walk edges="J4_3_J5_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L" />
    </person>
    <person id="ped_599" depart="2397.00">
        <walk edges="J6_4_J5_4 J6_4_J5_4.L J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4" />
    </person>
    <person id="ped_600" depart="2401.00">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_EL_south_T EL_south_T_J3_0" />
    </person>
    <person id="ped_601" depart="2405.00">
        <walk edges="J2_4_J2_3.L J2_3_J1_3 J1_2_J1_3 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_602" depart="2409.00">
        <walk edges="J6_1_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_603" depart="2413.00">
        <walk edges="J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J4_0 J4_1_J4_0.L J3_0_J4_0.L J3_0_J4_0" />
    </person>
    <person id="ped_604" depart="2417.00">
        <walk edges="J6_1_J6_2 J6_1_J6_2.L J6_2_J5_2 J6_2_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_605" depart="2421.00">
        <walk edges="J4_2_J3_2 J4_3_J4_2.L J4_3_J4_2 J4_3_J5_3 J5_3_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J6_5" />
    </person>
    <person id="ped_606" depart="2425.00">
        <walk edges="J2_4_J1_4 J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J3_2 J3_3_J3_2.L" />
    </person>
    <person id="ped_607" depart="2429.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_3_J4_4 J4_3_J4_4.L J4_4_J4_5 J4_4_J4_5.L" />
    </person>
    <person id="ped_608" depart="2433.00">
        <walk edges="J1_5_J1_4 J1_4_J0_4 J1_4_J0_4.L J0_4_J0_3" />
    </person>
    <person id="ped_609" depart="2437.00">
        <walk edges="J4_5_J5_5 J4_4_J4_5.L J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L" />
    </person>
    <person id="ped_610" depart="2441.00">
        <walk edges="J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J3_0_J4_0 J3_0_J4_0.L" />
    </person>
    <person id="ped_611" depart="2445.00">
        <walk edges="J5_4_J4_4 J5_4_J4_4.L J4_3_J4_4.L J4_3_J4_4 J4_3_J3_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J2_2_J1_2.L" />
    </person>
    <person id="ped_612" depart="2449.00">
        <walk edges="J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J5_2_J5_1 J5_3_J5_2" />
    </person>
    <person id="ped_613" depart="2453.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_2_J5_3" />
    </person>
    <person id="ped_614" depart="2457.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J2_2_J2_3" />
    </person>
    <person id="ped_615" depart="2461.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_3_J5_2" />
    </person>
    <person id="ped_616" depart="2465.00">
        <walk edges="J3_0_J4_0.L J4_0_J4_1 J4_0_J4_1.L J4_1_J5_1 J5_2_J5_1 J5_3_J5_2 J5_4_J5_3 J5_5_J5_4 J6_5_J5_5" />
    </person>
    <person id="ped_617" depart="2469.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2" />
    </person>
    <person id="ped_618" depart="2473.00">
        <walk edges="J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </person>
    <person id="ped_619" depart="2477.00">
        <walk edges="J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J2_2_J2_3.L J2_2_J2_3" />
    </person>
    <person id="ped_620" depart="2481.00">
        <walk edges="J3_4_J3_3.L J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_1_J2_0" />
    </person>
    <person id="ped_621" depart="2485.00">
        <walk edges="J5_2_J6_2 J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_622" depart="2489.00">
        <walk edges="J6_3_J5_3 J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2 J6_0_J6_1 J5_0_J6_0" />
    </person>
    <person id="ped_623" depart="2493.00">
        <walk edges="J3_3_J3_2 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_624" depart="2497.00">
        <walk edges="J0_1_J0_2 J0_2_J0_3 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J3_3_J3_4 J3_3_J3_4.L J3_4_J3_5 J3_4_J3_5.L" />
    </person>
    <person id="ped_625" depart="2501.00">
        <walk edges="J5_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L" />
    </person>
    <person id="ped_626" depart="2505.00">
        <walk edges="J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J6_1_J5_1" />
    </person>
    <person id="ped_627" depart="2509.00">
        <walk edges="J4_4_J3_4.L J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J4_2_J3_2.L" />
    </person>
    <person id="ped_628" depart="2513.00">
        <walk edges="J5_4_J6_4 J5_3_J5_4 J5_2_J5_3 J5_1_J5_2 J5_0_J5_1 J4_0_J5_0" />
    </person>
    <person id="ped_629" depart="2517.00">
        <walk edges="J6_2_J5_2 J6_2_J5_2.L J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J4_5_J5_5 J3_5_J4_5 EL_north_T_J3_5" />
    </person>
    <person id="ped_630" depart="2521.00">
        <walk edges="J4_5_J3_5.L J3_5_EL_north_T J2_5_EL_north_T J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L" />
    </person>
    <person id="ped_631" depart="2525.00">
        <walk edges="J6_4_J5_4.L J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L" />
    </person>
    <person id="ped_632" depart="2529.00">
        <walk edges="J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4 J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5" />
    </person>
    <person id="ped_633" depart="2533.00">
        <walk edges="J2_4_J3_4 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 EL_south_T_J2_0 EL_south_T_J3_0 EL_south_T_J3_0.L" />
    </person>
    <person id="ped_634" depart="2537.00">
        <walk edges="J6_3_J6_4.L J5_4_J6_4.L J5_4_J6_4 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J1_4_J2_4.L J1_4_J2_4 J0_4_J1_4.L J0_4_J1_4 J0_3_J0_4" />
    </person>
    <person id="ped_635" depart="2541.00">
        <walk edges="J3_3_J3_4.L J3_3_J3_4 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J5_2_J4_2.L" />
    </person>
    <person id="ped_636" depart="2545.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4" />
    </person>
    <person id="ped_637" depart="2549.00">
        <walk edges="J0_5_J1_5 J1_4_J1_5 J1_3_J1_4 J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_0_J4_1.L J4_0_J4_1" />
    </person>
    <person id="ped_638" depart="2553.00">
        <walk edges="J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1" />
    </person>
    <person id="ped_639" depart="2557.00">
        <walk edges="J4_3_J4_2 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_640" depart="2561.00">
        <walk edges="J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_0_J4_1.L J4_0_J4_1 J5_0_J4_0" />
    </person>
    <person id="ped_641" depart="2565.00">
        <walk edges="J1_0_J1_1 J2_0_J1_0 EL_south_T_J2_0 J3_0_EL_south_T J4_0_J3_0 J4_0_J4_1" />
    </person>
    <person id="ped_642" depart="2569.00">
        <walk edges="J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L J0_4_J1_4.L" />
    </person>
    <person id="ped_643" depart="2573.00">
        <walk edges="J5_4_J4_4.L J4_3_J4_4.L J4_3_J4_4 J4_3_J3_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J2_2_J1_2.L" />
    </person>
    <person id="ped_644" depart="2577.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J2_4_J2_3" />
    </person>
    <person id="ped_645" depart="2581.00">
        <walk edges="J6_4_J6_5 J6_4_J5_4 J6_4_J5_4.L J5_5_J5_4" />
    </person>
    <person id="ped_646" depart="2585.00">
        <walk edges="J6_0_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_4_J6_3 J5_4_J6_4.L J5_4_J6_4" />
    </person>
    <person id="ped_647" depart="2589.00">
        <walk edges="J5_2_J5_1 J6_1_J5_1 J6_0_J6_1" />
    </person>
    <person id="ped_648" depart="2593.00">
        <walk edges="J6_4_J6_5 J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5" />
    </person>
    <person id="ped_649" depart="2597.00">
        <walk edges="J6_2_J5_2.L J5_2_J5_3 J4_3_J5_3 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_650" depart="2601.00">
        <walk edges="J5_1_J5_2 J5_2_J4_2 J5_2_J4_2.L J4_3_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_651" depart="2605.00">
        <walk edges="EL_north_T_J3_5 J3_5_J4_5 J4_5_J5_5 J5_4_J5_5 J5_3_J5_4 J5_2_J5_3 J5_1_J5_2 J5_0_J5_1 J6_0_J5_0" />
    </person>
    <person id="ped_652" depart="2609.00">
        <walk edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J3_4 J3_3_J3_4.L J3_4_J3_5 J3_4_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5" />
    </person>
    <person id="ped_653" depart="2613.00">
        <walk edges="J6_3_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_654" depart="2617.00">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_655" depart="2621.00">
        <walk edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_656" depart="2625.00">
        <walk edges="J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J4_3_J3_3" />
    </person>
    <person id="ped_657" depart="2629.00">
        <walk edges="J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J1_5_J2_5" />
    </person>
    <person id="ped_658" depart="2633.00">
        <walk edges="J0_4_J1_4 J0_4_J1_4.L J1_4_J1_3 J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1" />
    </person>
    <person id="ped_659" depart="2637.00">
        <walk edges="J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="ped_660" depart="2641.00">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1 J3_1_J4_1 J4_0_J4_1.L J4_0_J4_1 J5_0_J4_0" />
    </person>
    <person id="ped_661" depart="2645.00">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4" />
    </person>
    <person id="ped_662" depart="2649.00">
        <walk edges="J6_0_J5_0 J5_0_J4_0 J4_0_J3_0 J3_0_EL_south_T" />
    </person>
    <person id="ped_663" depart="2653.00">
        <walk edges="J6_3_J5_3 J5_2_J5_3 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1" />
    </person>
    <person id="ped_664" depart="2657.00">
        <walk edges="J1_2_J1_1 J1_3_J1_2 J1_4_J1_3 J1_5_J1_4 J1_5_J0_5" />
    </person>
    <person id="ped_665" depart="2661.00">
        <walk edges="J0_5_J1_5 J1_5_J2_5 J2_5_EL_north_T EL_north_T_J3_5 J3_5_J4_5" />
    </person>
    <person id="ped_666" depart="2665.00">
        <walk edges="J5_1_J5_0 J5_1_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J6_5" />
    </person>
    <person id="ped_667" depart="2669.00">
        <walk edges="J3_0_J4_0.L J4_0_J4_1 J4_0_J4_1.L J4_1_J5_1 J5_2_J5_1" />
    </person>
    <person id="ped_668" depart="2673.00">
        <walk edges="J4_2_J5_2 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1 J3_0_J4_0.L J3_0_J4_0" />
    </person>
    <person id="ped_669" depart="2677.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J2_4_J3_4.L" />
    </person>
    <person id="ped_670" depart="2681.00">
        <walk edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J2_2_J3_2.L J2_2_J3_2 J2_1_J2_2.L" />
    </person>
    <person id="ped_671" depart="2685.00">
        <walk edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_672" depart="2689.00">
        <walk edges="J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3" />
    </person>
    <person id="ped_673" depart="2693.00">
        <walk edges="J0_4_J1_4 J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J2_2_J2_3.L J2_2_J2_3" />
    </person>
    <person id="ped_674" depart="2697.00">
        <walk edges="J3_1_J3_2 J4_1_J3_1 J5_1_J4_1 J6_1_J5_1 J6_2_J6_1 J6_3_J6_2" />
    </person>
    <person id="ped_675" depart="2701.00">
        <walk edges="J2_2_J2_3 J2_2_J2_3.L J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4" />
    </person>
    <person id="ped_676" depart="2705.00">
        <walk edges="J2_4_J3_4 J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_677" depart="2709.00">
        <walk edges="J4_0_J5_0 J4_0_J4_1 J4_0_J4_1.L J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </person>
    <person id="ped_678" depart="2713.00">
        <walk edges="J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </person>
    <person id="ped_679" depart="2717.00">
        <walk edges="J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4" />
    </person>
    <person id="ped_680" depart="2721.00">
        <walk edges="J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 EL_south_T_J2_0 EL_south_T_J3_0 EL_south_T_J3_0.L" />
    </person>
    <person id="ped_681" depart="2725.00">
        <walk edges="J6_4_J6_3 J6_4_J5_4 J6_4_J5_4.L J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_5_J3_4.L" />
    </person>
    <person id="ped_682" depart="2729.00">
        <walk edges="J3_3_J3_2 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_683" depart="2733.00">
        <walk edges="J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J2_4 J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L" />
    </person>
    <person id="ped_684" depart="2737.00">
        <walk edges="J6_4_J5_4.L J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_685" depart="2741.00">
        <walk edges="J6_2_J5_2.L J5_1_J5_2 J5_0_J5_1 J4_0_J5_0 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_686" depart="2745.00">
        <walk edges="J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_687" depart="2749.00">
        <walk edges="J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_688" depart="2753.00">
        <walk edges="J4_4_J3_4.L J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_689" depart="2757.00">
        <walk edges="J1_0_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J5_1 J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J6_5" />
    </person>
    <person id="ped_690" depart="2761.00">
        <walk edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5" />
    </person>
    <person id="ped_691" depart="2765.00">
        <walk edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L J2_5_EL_north_T J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L" />
    </person>
    <person id="ped_692" depart="2769.00">
        <walk edges="J0_3_J0_4 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J6_1_J5_1" />
    </person>
    <person id="ped_693" depart="2773.00">
        <walk edges="J6_3_J6_4.L J6_3_J6_4 J6_2_J6_3 J5_2_J6_2.L J5_2_J6_2 J4_2_J5_2.L J4_2_J5_2 J4_2_J4_1" />
    </person>
    <person id="ped_694" depart="2777.00">
        <walk edges="J1_3_J1_2 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J6_3 J6_3_J6_4" />
    </person>
    <person id="ped_695" depart="2781.00">
        <walk edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_3_J3_4.L J3_4_J4_4" />
    </person>
    <person id="ped_696" depart="2785.00">
        <walk edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J6_3_J5_3" />
    </person>
    <person id="ped_697" depart="2789.00">
        <walk edges="J2_5_J1_5 J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_698" depart="2793.00">
        <walk edges="J2_2_J3_2.L J3_3_J3_2.L J3_3_J3_2 J3_3_J3_4 J3_3_J3_4.L J3_4_J4_4 J3_4_J4_4.L" />
    </person>
    <person id="ped_699" depart="2797.00">
        <walk edges="J5_4_J5_5 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_700" depart="2801.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_EL_south_T" />
    </person>
    <person id="ped_701" depart="2805.00">
        <walk edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J5_4" />
    </person>
    <person id="ped_702" depart="2809.00">
        <walk edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J5_1" />
    </person>
    <person id="ped_703" depart="2813.00">
        <walk edges="J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_704" depart="2817.00">
        <walk edges="J3_2_J4_2 J3_2_J4_2.L J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L" />
    </person>
    <person id="ped_705" depart="2821.00">
        <walk edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J6_5" />
    </person>
    <person id="ped_706" depart="2825.00">
        <walk edges="J5_2_J5_3 J4_3_J5_3 J4_4_J4_3.L J4_4_J4_3 J4_4_J3_4" />
    </person>
    <person id="ped_707" depart="2829.00">
        <walk edges="J4_4_J3_4 J4_4_J4_3 J4_4_J4_3.L J4_3_J5_3 J5_2_J5_3" />
    </person>
    <person id="ped_708" depart="2833.00">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 EL_south_T_J2_0 EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0" />
    </person>
    <person id="ped_709" depart="2837.00">
        <walk edges="EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1 J4_0_J4_1.L J4_1_J5_1 J5_2_J5_1 J5_3_J5_2 J5_4_J5_3 J5_5_J5_4 J6_5_J5_5" />
    </person>
    <person id="ped_710" depart="2841.00">
        <walk edges="J1_2_J1_1 J1_2_J1_3 J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4 J2_5_EL_north_T" />
    </person>
    <person id="ped_711" depart="2845.00">
        <walk edges="J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="ped_712" depart="2849.00">
        <walk edges="J0_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L" />
    </person>
    <person id="ped_713" depart="2853.00">
        <walk edges="J4_0_J4_1.L J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_714" depart="2857.00">
        <walk edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J6_5" />
    </person>
    <person id="ped_715" depart="2861.00">
        <walk edges="J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J1_3 J0_3_J1_3 J0_3_J0_4" />
    </person>
    <person id="ped_716" depart="2865.00">
        <walk edges="J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J5_1 J5_0_J5_1" />
    </person>
    <person id="ped_717" depart="2869.00">
        <walk edges="J5_4_J6_4.L J5_4_J6_4 J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_718" depart="2873.00">
        <walk edges="J1_2_J2_2.L J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3" />
    </person>
    <person id="ped_719" depart="2877.00">
        <walk edges="J5_5_J4_5.L J5_5_J4_5 J5_4_J5_5 J6_4_J5_4.L J6_4_J5_4 J6_4_J6_3 J6_3_J6_2" />
    </person>
    <person id="ped_720" depart="2881.00">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_721" depart="2885.00">
        <walk edges="J1_4_J2_4 J1_4_J2_4.L J3_4_J2_4.L" />
    </person>
    <person id="ped_722" depart="2889.00">
        <walk edges="J2_1_J2_0 J2_1_J3_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L" />
    </person>
    <person id="ped_723" depart="2893.00">
        <walk edges="J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4 J4_5_J3_5.L J4_5_J3_5" />
    </person>
    <person id="ped_724" depart="2897.00">
        <walk edges="J4_1_J4_2 J5_1_J4_1 J6_1_J5_1 J6_1_J6_2 J6_1_J6_2.L" />
    </person>
    <person id="ped_725" depart="2901.00">
        <walk edges="J2_3_J2_2 J2_3_J3_3 J3_3_J3_4 J3_3_J3_4.L J4_4_J3_4.L" />
    </person>
    <person id="ped_726" depart="2905.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_727" depart="2909.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L" />
    </person>
    <person id="ped_728" depart="2913.00">
        <walk edges="J5_1_J6_1 J5_2_J5_1 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_729" depart="2917.00">
        <walk edges="J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0" />
    </person>
    <person id="ped_730" depart="2921.00">
        <walk edges="J5_0_J5_1 J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T" />
    </person>
    <person id="ped_731" depart="2925.00">
        <walk edges="J4_4_J5_4 J4_3_J4_4.L J4_3_J4_4 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </person>
    <person id="ped_732" depart="2929.00">
        <walk edges="J6_2_J6_3 J6_3_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_4_J2_3.L" />
    </person>
    <person id="ped_733" depart="2933.00">
        <walk edges="J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_734" depart="2937.00">
        <walk edges="J4_4_J4_5.L J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_3_J3_3 J2_3_J3_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_735" depart="2941.00">
        <walk edges="J4_5_J4_4.L J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_5_J6_4" />
    </person>
    <person id="ped_736" depart="2945.00">
        <walk edges="J6_1_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_737" depart="2949.00">
        <walk edges="J0_5_J0_4.L J0_5_J0_4 J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T" />
    </person>
    <person id="ped_738" depart="2953.00">
        <walk edges="J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2.L J4_3_J4_2 J4_3_J5_3 J5_3_J6_3" />
    </person>
    <person id="ped_739" depart="2957.00">
        <walk edges="J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_2_J3_3.L J3_2_J3_3 J3_2_J4_2" />
    </person>
    <person id="ped_740" depart="2961.00">
        <walk edges="EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J5_1 J5_1_J5_2 J5_2_J5_3" />
    </person>
    <person id="ped_741" depart="2965.00">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </person>
    <person id="ped_742" depart="2969.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="ped_743" depart="2973.00">
        <walk edges="J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J6_5" />
    </person>
    <person id="ped_744" depart="2977.00">
        <walk edges="J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </person>
    <person id="ped_745" depart="2981.00">
        <walk edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_4_J6_4 J5_4_J6_4.L" />
    </person>
    <person id="ped_746" depart="2985.00">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J6_5" />
    </person>
    <person id="ped_747" depart="2989.00">
        <walk edges="J4_3_J5_3 J3_3_J4_3 J3_3_J2_3 J2_3_J1_3 J1_4_J1_3 J1_4_J0_4 J1_4_J0_4.L" />
    </person>
    <person id="ped_748" depart="2993.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </person>
    <person id="ped_749" depart="2997.00">
        <walk edges="J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1" />
    </person>
    <person id="ped_750" depart="3001.00">
        <walk edges="J0_4_J1_4 J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3" />
    </person>
    <person id="ped_751" depart="3005.00">
        <walk edges="J3_1_J2_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L" />
    </person>
    <person id="ped_752" depart="3009.00">
        <walk edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J2_1 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_753" depart="3013.00">
        <walk edges="J4_0_J5_0 J5_0_J5_1 J5_1_J5_2 J6_2_J5_2.L" />
    </person>
    <person id="ped_754" depart="3017.00">
        <walk edges="J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L J6_2_J5_2 J6_2_J6_1 J6_1_J6_0" />
    </person>
    <person id="ped_755" depart="3021.00">
        <walk edges="J3_4_J2_4.L J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J5_0_J5_1" />
    </person>
    <person id="ped_756" depart="3025.00">
        <walk edges="J1_4_J0_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4" />
    </person>
    <person id="ped_757" depart="3029.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </person>
    <person id="ped_758" depart="3033.00">
        <walk edges="J5_0_J6_0 J4_0_J5_0 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J1_3_J2_3" />
    </person>
    <person id="ped_759" depart="3037.00">
        <walk edges="J6_3_J6_4 J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_760" depart="3041.00">
        <walk edges="J3_4_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L" />
    </person>
    <person id="ped_761" depart="3045.00">
        <walk edges="J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_762" depart="3049.00">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_1_J3_2.L" />
    </person>
    <person id="ped_763" depart="3053.00">
        <walk edges="J3_4_J2_4.L J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J5_2_J4_2.L" />
    </person>
    <person id="ped_764" depart="3057.00">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J1_4_J1_3" />
    </person>
    <person id="ped_765" depart="3061.00">
        <walk edges="EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1 J4_0_J4_1.L J4_1_J4_2" />
    </person>
    <person id="ped_766" depart="3065.00">
        <walk edges="J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J4_0_J4_1.L" />
    </person>
    <person id="ped_767" depart="3069.00">
        <walk edges="J3_3_J3_2 J3_3_J3_4 J3_3_J3_4.L J4_4_J3_4.L J4_4_J3_4" />
    </person>
    <person id="ped_768" depart="3073.00">
        <walk edges="EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J1_3 J1_3_J1_2 J0_2_J1_2.L" />
    </person>
    <person id="ped_769" depart="3077.00">
        <walk edges="J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J1_4_J1_3 J1_5_J1_4" />
    </person>
    <person id="ped_770" depart="3081.00">
        <walk edges="J0_5_J0_4.L J1_4_J0_4.L J1_4_J0_4 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_5_J6_4" />
    </person>
    <person id="ped_771" depart="3085.00">
        <walk edges="J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_3_J4_4 J4_3_J4_4.L" />
    </person>
    <person id="ped_772" depart="3089.00">
        <walk edges="J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_0_J3_1.L J3_0_J3_1 J3_0_EL_south_T EL_south_T_J2_0" />
    </person>
    <person id="ped_773" depart="3093.00">
        <walk edges="J0_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_774" depart="3097.00">
        <walk edges="J6_2_J5_2 J6_2_J5_2.L J5_2_J5_3 J5_3_J4_3" />
    </person>
    <person id="ped_775" depart="3101.00">
        <walk edges="J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2" />
    </person>
    <person id="ped_776" depart="3105.00">
        <walk edges="J6_3_J6_2 J6_2_J5_2 J6_2_J5_2.L J4_2_J5_2.L" />
    </person>
    <person id="ped_777" depart="3109.00">
        <walk edges="J0_1_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_778" depart="3113.00">
        <walk edges="J6_4_J6_3 J5_3_J6_3 J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_779" depart="3117.00">
        <walk edges="J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J0_4 J1_4_J0_4.L J0_4_J0_3" />
    </person>
    <person id="ped_780" depart="3121.00">
        <walk edges="J2_0_J1_0 J0_0_J1_0" />
    </person>
    <person id="ped_781" depart="3125.00">
        <walk edges="J4_3_J4_4 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1 J5_0_J5_1" />
    </person>
    <person id="ped_782" depart="3129.00">
        <walk edges="J2_3_J3_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L J2_5_EL_north_T J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5" />
    </person>
    <person id="ped_783" depart="3133.00">
        <walk edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_0_J4_1.L" />
    </person>
    <person id="ped_784" depart="3137.00">
        <walk edges="J5_4_J6_4 J5_4_J6_4.L J6_4_J6_3 J6_3_J6_2 J6_2_J6_1" />
    </person>
    <person id="ped_785" depart="3141.00">
        <walk edges="J2_5_EL_north_T J3_5_EL_north_T J4_5_J3_5.L" />
    </person>
    <person id="ped_786" depart="3145.00">
        <walk edges="J3_2_J3_1.L J4_1_J3_1 J5_1_J4_1 J6_1_J5_1 J6_2_J6_1" />
    </person>
    <person id="ped_787" depart="3149.00">
        <walk edges="EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J3_4 J3_3_J3_4.L J3_4_J3_5 J3_4_J3_5.L J4_5_J3_5.L J4_5_J3_5" />
    </person>
    <person id="ped_788" depart="3153.00">
        <walk edges="J3_3_J3_4.L J3_3_J3_4 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3 J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2" />
    </person>
    <person id="ped_789" depart="3157.00">
        <walk edges="J1_2_J2_2 J1_2_J1_3 J1_3_J1_4 J1_4_J1_5" />
    </person>
    <person id="ped_790" depart="3161.00">
        <walk edges="J4_0_J4_1 J4_0_J4_1.L J3_1_J4_1 J3_1_J3_2" />
    </person>
    <person id="ped_791" depart="3165.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </person>
    <person id="ped_792" depart="3169.00">
        <walk edges="J2_3_J2_4.L J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3" />
    </person>
    <person id="ped_793" depart="3173.00">
        <walk edges="J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_3_J3_4.L" />
    </person>
    <person id="ped_794" depart="3177.00">
        <walk edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1" />
    </person>
    <person id="ped_795" depart="3181.00">
        <walk edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L EL_south_T_J3_0.L" />
    </person>
    <person id="ped_796" depart="3185.00">
        <walk edges="J1_4_J0_4.L J1_4_J0_4 J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J5_1_J6_1" />
    </person>
    <person id="ped_797" depart="3189.00">
        <walk edges="J2_5_J2_4 J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_3_J1_4 J1_2_J1_3 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_798" depart="3193.00">
        <walk edges="J5_2_J5_3 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_799" depart="3197.00">
        <walk edges="J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1 J5_1_J4_1 J6_1_J5_1" />
    </person>
    <person id="ped_800" depart="3201.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1" />
    </person>
    <person id="ped_801" depart="3205.00">
        <walk edges="J0_4_J1_4 J0_4_J1_4.L J1_4_J2_4 J1_4_J2_4.L J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3" />
    </person>
    <person id="ped_802" depart="3209.00">
        <walk edges="J1_3_J1_4 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3 J6_2_J6_3 J6_1_J6_2.L" />
    </person>
    <person id="ped_803" depart="3213.00">
        <walk edges="J6_0_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J3_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_804" depart="3217.00">
        <walk edges="J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_1_J6_1" />
    </person>
    <person id="ped_805" depart="3221.00">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0" />
    </person>
    <person id="ped_806" depart="3225.00">
        <walk edges="J2_3_J2_4 J2_3_J2_4.L J1_4_J2_4.L J1_4_J2_4 J0_4_J1_4.L J0_4_J1_4 J0_5_J0_4.L J0_5_J0_4" />
    </person>
    <person id="ped_807" depart="3229.00">
        <walk edges="J4_0_J3_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L" />
    </person>
    <person id="ped_808" depart="3233.00">
        <walk edges="J5_2_J6_2.L J5_2_J6_2 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2" />
    </person>
    <person id="ped_809" depart="3237.00">
        <walk edges="J2_5_J2_4 J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_0_J4_1.L" />
    </person>
    <person id="ped_810" depart="3241.00">
        <walk edges="J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_0_J3_1.L J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L" />
    </person>
    <person id="ped_811" depart="3245.00">
        <walk edges="J3_2_J3_1.L J3_2_J3_1 J4_2_J3_2.L J4_2_J3_2 J4_2_J4_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_812" depart="3249.00">
        <walk edges="J6_1_J5_1 J5_2_J5_1 J5_2_J4_2" />
    </person>
    <person id="ped_813" depart="3253.00">
        <walk edges="EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_814" depart="3257.00">
        <walk edges="J0_5_J1_5 J1_4_J1_5 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L" />
    </person>
    <person id="ped_815" depart="3261.00">
        <walk edges="J6_3_J6_4.L J6_4_J5_4 J6_4_J5_4.L J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J1_5" />
    </person>
    <person id="ped_816" depart="3265.00">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="ped_817" depart="3269.00">
        <walk edges="J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J0_4 J1_4_J0_4.L J0_5_J0_4.L" />
    </person>
    <person id="ped_818" depart="3273.00">
        <walk edges="J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J1_4_J2_4.L" />
    </person>
    <person id="ped_819" depart="3277.00">
        <walk edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J3_4 J3_3_J3_4.L J4_4_J3_4.L J4_4_J3_4" />
    </person>
    <person id="ped_820" depart="3281.00">
        <walk edges="EL_north_T_J3_5 J3_5_J4_5 J4_5_J5_5 J5_4_J5_5 J5_3_J5_4 J5_2_J5_3 J5_2_J6_2" />
    </person>
    <person id="ped_821" depart="3285.00">
        <walk edges="J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0" />
    </person>
    <person id="ped_822" depart="3289.00">
        <walk edges="J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J4_4_J3_4.L" />
    </person>
    <person id="ped_823" depart="3293.00">
        <walk edges="EL_north_T_J3_5 J2_5_EL_north_T J2_5_J2_4 J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J2_2 J2_3_J2_2.L J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_824" depart="3297.00">
        <walk edges="J6_1_J6_2.L J5_2_J6_2.L J5_2_J6_2 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2" />
    </person>
    <person id="ped_825" depart="3301.00">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_1_J1_1" />
    </person>
    <person id="ped_826" depart="3305.00">
        <walk edges="EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L" />
    </person>
    <person id="ped_827" depart="3309.00">
        <walk edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_828" depart="3313.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J6_5_J5_5" />
    </person>
    <person id="ped_829" depart="3317.00">
        <walk edges="J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J3_3_J2_3 J3_3_J4_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_830" depart="3321.00">
        <walk edges="J4_3_J5_3 J5_4_J5_3 J6_4_J5_4.L J6_4_J5_4" />
    </person>
    <person id="ped_831" depart="3325.00">
        <walk edges="J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L J2_3_J2_4" />
    </person>
    <person id="ped_832" depart="3329.00">
        <walk edges="J4_3_J3_3 J3_3_J2_3 J2_4_J2_3.L" />
    </person>
    <person id="ped_833" depart="3333.00">
        <walk edges="J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0" />
    </person>
    <person id="ped_834" depart="3337.00">
        <walk edges="J5_3_J5_4 J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J4_0_J4_1.L J4_0_J4_1" />
    </person>
    <person id="ped_835" depart="3341.00">
        <walk edges="J1_0_J0_0 J1_0_J1_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L" />
    </person>
    <person id="ped_836" depart="3345.00">
        <walk edges="J3_0_J4_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2" />
    </person>
    <person id="ped_837" depart="3349.00">
        <walk edges="J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4 EL_north_T_J2_5.L EL_north_T_J2_5" />
    </person>
    <person id="ped_838" depart="3353.00">
        <walk edges="J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4 EL_north_T_J3_5 EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5" />
    </person>
    <person id="ped_839" depart="3357.00">
        <walk edges="J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1 J4_0_J4_1.L J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J4_4" />
    </person>
    <person id="ped_840" depart="3361.00">
        <walk edges="J1_4_J0_4 J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_841" depart="3365.00">
        <walk edges="J0_1_J1_1 J1_2_J1_1 J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J3_4" />
    </person>
    <person id="ped_842" depart="3369.00">
        <walk edges="J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J6_3_J5_3" />
    </person>
    <person id="ped_843" depart="3373.00">
        <walk edges="J2_3_J1_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1 J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_844" depart="3377.00">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_3_J5_2 J5_4_J5_3" />
    </person>
    <person id="ped_845" depart="3381.00">
        <walk edges="J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1 J3_0_J3_1.L J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_846" depart="3385.00">
        <walk edges="J5_0_J5_1 J5_2_J5_1 J5_3_J5_2 J4_3_J5_3 J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J2_4_J3_4.L J2_4_J3_4" />
    </person>
    <person id="ped_847" depart="3389.00">
        <walk edges="EL_north_T_J3_5 J3_4_J3_5.L J3_4_J3_5 J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L J5_3_J4_3" />
    </person>
    <person id="ped_848" depart="3393.00">
        <walk edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J6_5" />
    </person>
    <person id="ped_849" depart="3397.00">
        <walk edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J0_4 J0_4_J1_4" />
    </person>
    <person id="ped_850" depart="3401.00">
        <walk edges="J4_1_J4_2 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_851" depart="3405.00">
        <walk edges="J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_4_J5_3" />
    </person>
    <person id="ped_852" depart="3409.00">
        <walk edges="J6_4_J6_3 J5_4_J6_4.L J5_4_J6_4 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J1_4_J2_4.L J1_4_J2_4 J1_3_J1_4" />
    </person>
    <person id="ped_853" depart="3413.00">
        <walk edges="J5_4_J6_4 J5_4_J6_4.L J6_4_J6_3 J6_3_J6_2" />
    </person>
    <person id="ped_854" depart="3417.00">
        <walk edges="J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J2_1_J2_0" />
    </person>
    <person id="ped_855" depart="3421.00">
        <walk edges="J4_0_J4_1 J4_0_J4_1.L J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J2_4_J3_4.L" />
    </person>
    <person id="ped_856" depart="3425.00">
        <walk edges="J6_3_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5" />
    </person>
    <person id="ped_857" depart="3429.00">
        <walk edges="J1_2_J0_2 J1_2_J1_1 J2_1_J1_1 J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_858" depart="3433.00">
        <walk edges="J6_3_J6_4.L J5_4_J6_4.L J5_4_J6_4 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J1_4_J2_4.L J1_4_J2_4 J0_4_J1_4.L" />
    </person>
    <person id="ped_859" depart="3437.00">
        <walk edges="J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_860" depart="3441.00">
        <walk edges="J5_2_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J1_4_J2_4.L" />
    </person>
    <person id="ped_861" depart="3445.00">
        <walk edges="J1_1_J1_2 J1_0_J1_1 J2_0_J1_0 J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0" />
    </person>
    <person id="ped_862" depart="3449.00">
        <walk edges="J2_2_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L J2_5_EL_north_T" />
    </person>
    <person id="ped_863" depart="3453.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J3_4 J3_3_J3_4.L J3_4_J4_4" />
    </person>
    <person id="ped_864" depart="3457.00">
        <walk edges="J3_1_J2_1 J3_1_J3_0 J3_1_J3_0.L J3_0_EL_south_T J2_0_EL_south_T J1_0_J2_0.L" />
    </person>
    <person id="ped_865" depart="3461.00">
        <walk edges="J2_3_J3_3 J3_3_J3_4 J3_3_J3_4.L J3_4_J4_4" />
    </person>
    <person id="ped_866" depart="3465.00">
        <walk edges="J3_0_J4_0.L J3_0_J4_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1" />
    </person>
    <person id="ped_867" depart="3469.00">
        <walk edges="J4_2_J4_1 J4_2_J5_2 J4_2_J5_2.L J6_2_J5_2.L J6_2_J5_2" />
    </person>
    <person id="ped_868" depart="3473.00">
        <walk edges="J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_3_J3_3 J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="ped_869" depart="3477.00">
        <walk edges="J1_1_J0_1 J1_2_J1_1 J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J4_5" />
    </person>
    <person id="ped_870" depart="3481.00">
        <walk edges="J3_5_J4_5 J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J0_2" />
    </person>
    <person id="ped_871" depart="3485.00">
        <walk edges="J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </person>
    <person id="ped_872" depart="3489.00">
        <walk edges="J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_873" depart="3493.00">
        <walk edges="J2_2_J1_2 J2_2_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_874" depart="3497.00">
        <walk edges="J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_4_J3_3.L" />
    </person>
    <person id="ped_875" depart="3501.00">
        <walk edges="J5_2_J6_2.L J5_2_J6_2 J5_2_J5_3 J5_3_J5_4 J5_4_J6_4" />
    </person>
    <person id="ped_876" depart="3505.00">
        <walk edges="J4_5_J3_5.L J4_5_J3_5 J4_4_J4_5.L J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1 J3_0_J4_0.L" />
    </person>
    <person id="ped_877" depart="3509.00">
        <walk edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J5_1_J5_0 J6_0_J5_0" />
    </person>
    <person id="ped_878" depart="3513.00">
        <walk edges="J6_2_J6_3 J6_3_J5_3 J5_4_J5_3 J4_4_J5_4.L" />
    </person>
    <person id="ped_879" depart="3517.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_3_J3_4 J3_3_J3_4.L J4_4_J3_4.L" />
    </person>
    <person id="ped_880" depart="3521.00">
        <walk edges="J2_3_J1_3 J1_2_J1_3" />
    </person>
    <person id="ped_881" depart="3525.00">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1 J3_1_J3_0" />
    </person>
    <person id="ped_882" depart="3529.00">
        <walk edges="J6_4_J6_5 J6_4_J5_4 J6_4_J5_4.L J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J3_5 J3_4_J3_5.L" />
    </person>
    <person id="ped_883" depart="3533.00">
        <walk edges="J5_1_J5_0 J5_2_J5_1 J5_3_J5_2 J5_3_J4_3" />
    </person>
    <person id="ped_884" depart="3537.00">
        <walk edges="J6_4_J6_3 J6_3_J6_2 J6_2_J5_2" />
    </person>
    <person id="ped_885" depart="3541.00">
        <walk edges="J1_0_J2_0 J1_0_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J4_1_J3_1" />
    </person>
    <person id="ped_886" depart="3545.00">
        <walk edges="J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_887" depart="3549.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J2_4 J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </person>
    <person id="ped_888" depart="3553.00">
        <walk edges="J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5" />
    </person>
    <person id="ped_889" depart="3557.00">
        <walk edges="J3_3_J3_4 J3_3_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J5_5_J5_4" />
    </person>
    <person id="ped_890" depart="3561.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J0_2_J1_2.L" />
    </person>
    <person id="ped_891" depart="3565.00">
        <walk edges="J6_1_J6_2.L J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J4_0_J4_1.L J4_0_J4_1" />
    </person>
    <person id="ped_892" depart="3569.00">
        <walk edges="J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L J0_4_J1_4.L" />
    </person>
    <person id="ped_893" depart="3573.00">
        <walk edges="J0_4_J0_5 J0_3_J0_4 J1_3_J0_3" />
    </person>
    <person id="ped_894" depart="3577.00">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="ped_895" depart="3581.00">
        <walk edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_896" depart="3585.00">
        <walk edges="J6_2_J5_2.L J5_2_J5_3 J4_3_J5_3" />
    </person>
    <person id="ped_897" depart="3589.00">
        <walk edges="J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_2" />
    </person>
    <person id="ped_898" depart="3593.00">
        <walk edges="J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_4_J1_3" />
    </person>
    <person id="ped_899" depart="3597.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_2_J4_2" />
    </person>
</routes>
