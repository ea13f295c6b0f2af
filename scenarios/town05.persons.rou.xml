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
    <person id="initped_5" depart="0.00" departPos="random">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="initped_6" depart="0.00" departPos="random">
        <walk edges="J4_3_J4_4 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_1_J2_1" />
    </person>
    <person id="initped_7" depart="0.00" departPos="random">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="initped_8" depart="0.00" departPos="random">
        <walk edges="J1_4_J2_4.L J1_4_J2_4 J0_4_J1_4.L J0_4_J1_4 J0_5_J0_4.L J0_5_J0_4" />
    </person>
    <person id="initped_9" depart="0.00" departPos="random">
        <walk edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J6_2 J5_2_J6_2.L J6_1_J6_2.L J6_1_J6_2" />
    </person>
    <person id="ped_0" depart="1.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_1" depart="9.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_2" depart="17.00">
        <walk edges="J4_2_J3_2.L J3_1_J3_2.L J3_1_J3_2 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_3" depart="25.00">
        <walk edges="J1_5_J2_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J5_4_J5_5 J5_3_J5_4 J6_3_J5_3" />
    </person>
    <person id="ped_4" depart="33.00">
        <walk edges="J6_5_J6_4 J5_5_J6_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J1_3 J1_3_J0_3 J0_2_J0_3 J0_1_J0_2" />
    </person>
    <person id="ped_5" depart="41.00">
        <walk edges="J5_4_J4_4 J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J4_1_J5_1 J4_0_J4_1.L J4_0_J4_1 J4_0_J3_0" />
    </person>
    <person id="ped_6" depart="49.00">
        <walk edges="J2_4_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_7" depart="57.00">
        <walk edges="J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_8" depart="65.00">
        <walk edges="J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L" />
    </person>
    <person id="ped_9" depart="73.00">
        <walk edges="J4_0_J4_1.L J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_10" depart="81.00">
        <walk edges="EL_north_T_J2_5 J2_5_EL_north_T J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_11" depart="89.00">
        <walk edges="J6_2_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_12" depart="97.00">
        <walk edges="J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_5_J5_4" />
    </person>
    <person id="ped_13" depart="105.00">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J3_4_J2_4.L" />
    </person>
    <person id="ped_14" depart="113.00">
        <walk edges="J3_0_J3_1.L J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_15" depart="121.00">
        <walk edges="J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J4_5_J5_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2" />
    </person>
    <person id="ped_16" depart="129.00">
        <walk edges="J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J1_5" />
    </person>
    <person id="ped_17" depart="137.00">
        <walk edges="J2_5_J1_5 J1_4_J1_5 J1_3_J1_4 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J0_0_J1_0" />
    </person>
    <person id="ped_18" depart="145.00">
        <walk edges="J3_2_J3_3 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L" />
    </person>
    <person id="ped_19" depart="153.00">
        <walk edges="J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_3_J3_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_20" depart="161.00">
        <walk edges="J5_3_J6_3 J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_21" depart="169.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_22" depart="177.00">
        <walk edges="J4_0_J3_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4" />
    </person>
    <person id="ped_23" depart="185.00">
        <walk edges="J4_5_J5_5 J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T J1_5_J2_5 J0_5_J1_5 J0_4_J0_5" />
    </person>
    <person id="ped_24" depart="193.00">
        <walk edges="J1_2_J0_2 J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J5_1 J5_1_J6_1" />
    </person>
    <person id="ped_25" depart="201.00">
        <walk edges="J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_26" depart="209.00">
        <walk edges="J2_1_J1_1 J2_1_J2_0 J2_1_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0" />
    </person>
    <person id="ped_27" depart="217.00">
        <walk edges="J1_2_J1_3 J1_3_J1_4 J1_4_J1_5 J0_5_J1_5" />
    </person>
    <person id="ped_28" depart="225.00">
        <walk edges="J3_1_J3_0 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J1_2_J0_2" />
    </person>
    <person id="ped_29" depart="233.00">
        <walk edges="J5_0_J4_0 J4_0_J4_1 J4_0_J4_1.L J3_1_J4_1 J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2" />
    </person>
    <person id="ped_30" depart="241.00">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_31" depart="249.00">
        <walk edges="EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J4_4_J4_5.L J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_3_J5_3" />
    </person>
    <person id="ped_32" depart="257.00">
        <walk edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_33" depart="265.00">
        <walk edges="J5_4_J5_3 J4_3_J5_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_34" depart="273.00">
        <walk edges="J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 EL_north_T_J3_5 J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L" />
    </person>
    <person id="ped_35" depart="281.00">
        <walk edges="J6_0_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J5_2 J6_2_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_3_J3_2.L J3_3_J3_2" />
    </person>
    <person id="ped_36" depart="289.00">
        <walk edges="J4_0_J3_0 J3_0_EL_south_T EL_south_T_J2_0 J2_0_J1_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_37" depart="297.00">
        <walk edges="J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_38" depart="305.00">
        <walk edges="J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_3_J4_3" />
    </person>
    <person id="ped_39" depart="313.00">
        <walk edges="J3_2_J3_1 J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_40" depart="321.00">
        <walk edges="J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0 J6_0_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L" />
    </person>
    <person id="ped_41" depart="329.00">
        <walk edges="J2_5_J2_4 J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_3_J1_4 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J0_0_J1_0" />
    </person>
    <person id="ped_42" depart="337.00">
        <walk edges="EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L" />
    </person>
    <person id="ped_43" depart="345.00">
        <walk edges="J0_1_J1_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3" />
    </person>
    <person id="ped_44" depart="353.00">
        <walk edges="J0_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_0" />
    </person>
    <person id="ped_45" depart="361.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_46" depart="369.00">
        <walk edges="J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J3_0_J4_0 J3_0_J4_0.L" />
    </person>
    <person id="ped_47" depart="377.00">
        <walk edges="J4_4_J4_3 J4_4_J5_4 J4_4_J5_4.L J5_5_J5_4" />
    </person>
    <person id="ped_48" depart="385.00">
        <walk edges="J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L" />
    </person>
    <person id="ped_49" depart="393.00">
        <walk edges="J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J6_2_J5_2.L J6_2_J5_2 J6_1_J6_2.L J6_1_J6_2 J6_0_J6_1" />
    </person>
    <person id="ped_50" depart="401.00">
        <walk edges="J1_1_J1_2 J1_2_J1_3 J1_3_J1_4 J1_4_J2_4 J1_4_J2_4.L" />
    </person>
    <person id="ped_51" depart="409.00">
        <walk edges="J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_3_J3_3" />
    </person>
    <person id="ped_52" depart="417.00">
        <walk edges="J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4" />
    </person>
    <person id="ped_53" depart="425.00">
        <walk edges="J5_2_J6_2 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J3_2_J2_2" />
    </person>
    <person id="ped_54" depart="433.00">
        <walk edges="J5_1_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4" />
    </person>
    <person id="ped_55" depart="441.00">
        <walk edges="J3_0_J3_1.L J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L J5_4_J4_4" />
    </person>
    <person id="ped_56" depart="449.00">
        <walk edges="J4_4_J3_4 J4_5_J4_4.L J4_5_J4_4 J5_5_J4_5.L J5_5_J4_5" />
    </person>
    <person id="ped_57" depart="457.00">
        <walk edges="J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J6_1_J5_1 J6_0_J6_1" />
    </person>
    <person id="ped_58" depart="465.00">
        <walk edges="J4_5_J4_4.L J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_3_J6_4.L J6_3_J6_4" />
    </person>
    <person id="ped_59" depart="473.00">
        <walk edges="J6_4_J6_3 J5_3_J6_3 J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_60" depart="481.00">
        <walk edges="J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L" />
    </person>
    <person id="ped_61" depart="489.00">
        <walk edges="J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L J6_2_J5_2 J6_2_J6_1 J6_1_J6_0" />
    </person>
    <person id="ped_62" depart="497.00">
        <walk edges="J1_3_J2_3 J1_4_J1_3 J0_4_J1_4.L J0_4_J1_4 J0_4_J0_5" />
    </person>
    <person id="ped_63" depart="505.00">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J5_4" />
    </person>
    <person id="ped_64" depart="513.00">
        <walk edges="J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L" />
    </person>
    <person id="ped_65" depart="521.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_66" depart="529.00">
        <walk edges="J2_3_J3_3 J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J4_0" />
    </person>
    <person id="ped_67" depart="537.00">
        <walk edges="J4_1_J4_0 J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J1_3_J1_2 J1_4_J1_3 J1_4_J0_4" />
    </person>
    <person id="ped_68" depart="545.00">
        <walk edges="J4_0_J4_1.L J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5" />
    </person>
    <person id="ped_69" depart="553.00">
        <walk edges="J5_4_J5_3 J4_3_J5_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J3_2" />
    </person>
    <person id="ped_70" depart="561.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L" />
    </person>
    <person id="ped_71" depart="569.00">
        <walk edges="J2_0_EL_south_T J3_0_EL_south_T J3_1_J3_0.L J3_1_J3_0" />
    </person>
    <person id="ped_72" depart="577.00">
        <walk edges="J4_5_J3_5.L J4_5_J3_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J4_0 J4_1_J4_0.L" />
    </person>
    <person id="ped_73" depart="585.00">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_1_J3_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_74" depart="593.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3" />
    </person>
    <person id="ped_75" depart="601.00">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J3_0_J4_0.L" />
    </person>
    <person id="ped_76" depart="609.00">
        <walk edges="J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J4_5_J5_5 J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T" />
    </person>
    <person id="ped_77" depart="617.00">
        <walk edges="J5_1_J4_1 J6_1_J5_1 J6_2_J6_1 J6_2_J6_3 J6_3_J6_4" />
    </person>
    <person id="ped_78" depart="625.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L" />
    </person>
    <person id="ped_79" depart="633.00">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_3_J5_2" />
    </person>
    <person id="ped_80" depart="641.00">
        <walk edges="J5_2_J6_2.L J5_2_J6_2 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1 J3_0_EL_south_T EL_south_T_J2_0" />
    </person>
    <person id="ped_81" depart="649.00">
        <walk edges="J4_4_J4_5.L J4_4_J4_5 J4_3_J4_4.L J4_3_J4_4 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L" />
    </person>
    <person id="ped_82" depart="657.00">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L" />
    </person>
    <person id="ped_83" depart="665.00">
        <walk edges="J1_2_J0_2.L J0_2_J0_3 J0_3_J0_4 J0_4_J0_5" />
    </person>
    <person id="ped_84" depart="673.00">
        <walk edges="J5_1_J4_1 J5_2_J5_1 J6_2_J5_2.L J6_2_J5_2" />
    </person>
    <person id="ped_85" depart="681.00">
        <walk edges="J1_4_J1_3 J1_4_J2_4 J1_4_J2_4.L J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4" />
    </person>
    <person id="ped_86" depart="689.00">
        <walk edges="J6_2_J6_3 J6_3_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_87" depart="697.00">
        <walk edges="J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J3_0_J4_0" />
    </person>
    <person id="ped_88" depart="705.00">
        <walk edges="EL_south_T_J2_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_89" depart="713.00">
        <walk edges="J5_3_J5_4 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_90" depart="721.00">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_91" depart="729.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J5_3_J4_3 J6_3_J5_3" />
    </person>
    <person id="ped_92" depart="737.00">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J2_2_J1_2 J2_2_J1_2.L J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_93" depart="745.00">
        <walk edges="J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_94" depart="753.00">
        <walk edges="J3_4_J3_5 J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L J5_4_J4_4" />
    </person>
    <person id="ped_95" depart="761.00">
        <walk edges="J2_4_J3_4 J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_0_J3_1.L J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_96" depart="769.00">
        <walk edges="J4_0_J4_1 J4_0_J4_1.L J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="ped_97" depart="777.00">
        <walk edges="J6_1_J6_0 J6_1_J5_1 J5_1_J4_1 J4_2_J4_1.L J4_2_J4_1 J3_2_J4_2.L" />
    </person>
    <person id="ped_98" depart="785.00">
        <walk edges="J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </person>
    <person id="ped_99" depart="793.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L" />
    </person>
    <person id="ped_100" depart="801.00">
        <walk edges="J1_1_J0_1 J1_2_J1_1 J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L" />
    </person>
    <person id="ped_101" depart="809.00">
        <walk edges="J4_3_J4_4.L J4_3_J4_4 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L" />
    </person>
    <person id="ped_102" depart="817.00">
        <walk edges="J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_4_J6_5" />
    </person>
    <person id="ped_103" depart="825.00">
        <walk edges="J1_2_J1_1 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_2_J5_3" />
    </person>
    <person id="ped_104" depart="833.00">
        <walk edges="J5_2_J5_1 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J3_2_J2_2 J3_2_J2_2.L J2_3_J2_2.L J2_3_J2_2" />
    </person>
    <person id="ped_105" depart="841.00">
        <walk edges="J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_106" depart="849.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_107" depart="857.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J6_1_J5_1 J6_1_J6_2 J6_1_J6_2.L" />
    </person>
    <person id="ped_108" depart="865.00">
        <walk edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_1_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_109" depart="873.00">
        <walk edges="J3_4_J3_5.L J3_4_J3_5 J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4" />
    </person>
    <person id="ped_110" depart="881.00">
        <walk edges="J5_1_J4_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_111" depart="889.00">
        <walk edges="J2_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_112" depart="897.00">
        <walk edges="J0_1_J1_1 J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1" />
    </person>
    <person id="ped_113" depart="905.00">
        <walk edges="J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_114" depart="913.00">
        <walk edges="J1_2_J1_3 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_2_J4_2 J3_2_J4_2.L J4_1_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_115" depart="921.00">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 J2_3_J2_2 J2_3_J2_2.L J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_116" depart="929.00">
        <walk edges="J6_2_J6_1 J6_1_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </person>
    <person id="ped_117" depart="937.00">
        <walk edges="J3_5_J4_5 J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_118" depart="945.00">
        <walk edges="J1_2_J0_2 J1_2_J1_3 J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4 J2_5_EL_north_T" />
    </person>
    <person id="ped_119" depart="953.00">
        <walk edges="J4_4_J5_4.L J4_4_J5_4 J4_3_J4_4.L J4_3_J4_4 J4_3_J3_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L" />
    </person>
    <person id="ped_120" depart="961.00">
        <walk edges="J5_0_J4_0 J5_0_J5_1 J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J6_4" />
    </person>
    <person id="ped_121" depart="969.00">
        <walk edges="J1_2_J1_1 J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J5_4_J5_3 J5_4_J6_4" />
    </person>
    <person id="ped_122" depart="977.00">
        <walk edges="J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J2_4 J2_5_J2_4.L" />
    </person>
    <person id="ped_123" depart="985.00">
        <walk edges="J3_2_J4_2.L J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4 J5_5_J4_5.L J5_5_J4_5" />
    </person>
    <person id="ped_124" depart="993.00">
        <walk edges="J2_4_J2_5.L J2_4_J2_5 J2_4_J1_4 J2_4_J1_4.L J1_4_J0_4 J1_4_J0_4.L J0_4_J0_3" />
    </person>
    <person id="ped_125" depart="1001.00">
        <walk edges="J6_3_J6_2 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J0_3_J1_3 J0_4_J0_3 J0_5_J0_4.L" />
    </person>
    <person id="ped_126" depart="1009.00">
        <walk edges="J0_4_J1_4.L J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J4_4_J3_4.L" />
    </person>
    <person id="ped_127" depart="1017.00">
        <walk edges="J4_2_J3_2 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4 J5_5_J4_5.L" />
    </person>
    <person id="ped_128" depart="1025.00">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1 J3_1_J4_1 J4_1_J5_1 J5_1_J5_0 J6_0_J5_0" />
    </person>
    <person id="ped_129" depart="1033.00">
        <walk edges="J3_3_J3_4 J3_3_J3_4.L J3_4_J3_5 J3_4_J3_5.L EL_north_T_J3_5" />
    </person>
    <person id="ped_130" depart="1041.00">
        <walk edges="J1_1_J2_1 J2_1_J3_1 J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J5_2" />
    </person>
    <person id="ped_131" depart="1049.00">
        <walk edges="J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_3_J1_3 J1_4_J1_3 J0_4_J1_4.L J0_4_J1_4 J0_4_J0_5" />
    </person>
    <person id="ped_132" depart="1057.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4" />
    </person>
    <person id="ped_133" depart="1065.00">
        <walk edges="J1_4_J0_4.L J1_4_J0_4 J1_4_J2_4 J1_4_J2_4.L J2_3_J2_4.L J2_3_J2_4" />
    </person>
    <person id="ped_134" depart="1073.00">
        <walk edges="J6_3_J6_4.L J6_3_J6_4 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J1_2_J2_2.L" />
    </person>
    <person id="ped_135" depart="1081.00">
        <walk edges="J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_3_J3_4.L J3_3_J3_4" />
    </person>
    <person id="ped_136" depart="1089.00">
        <walk edges="J0_3_J0_2 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_137" depart="1097.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J6_2 J5_2_J6_2.L" />
    </person>
    <person id="ped_138" depart="1105.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J6_1_J5_1" />
    </person>
    <person id="ped_139" depart="1113.00">
        <walk edges="J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_140" depart="1121.00">
        <walk edges="J4_1_J4_0 J4_1_J5_1 J5_1_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J6_5" />
    </person>
    <person id="ped_141" depart="1129.00">
        <walk edges="J2_1_J2_2 J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J5_2_J5_1" />
    </person>
    <person id="ped_142" depart="1137.00">
        <walk edges="J4_0_J5_0 J4_1_J4_0.L J4_1_J4_0 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5 J3_4_J3_5.L J3_5_EL_north_T" />
    </person>
    <person id="ped_143" depart="1145.00">
        <walk edges="J0_0_J0_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4 J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L" />
    </person>
    <person id="ped_144" depart="1153.00">
        <walk edges="EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1" />
    </person>
    <person id="ped_145" depart="1161.00">
        <walk edges="J4_5_J4_4.L J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L" />
    </person>
    <person id="ped_146" depart="1169.00">
        <walk edges="J1_0_J0_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J2_3_J1_3 J2_4_J2_3.L" />
    </person>
    <person id="ped_147" depart="1177.00">
        <walk edges="J5_5_J6_5 J4_5_J5_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L" />
    </person>
    <person id="ped_148" depart="1185.00">
        <walk edges="J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_149" depart="1193.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J2_2_J3_2.L" />
    </person>
    <person id="ped_150" depart="1201.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_EL_south_T EL_south_T_J3_0 EL_south_T_J3_0.L J4_0_J3_0 J4_1_J4_0.L J4_1_J4_0" />
    </person>
    <person id="ped_151" depart="1209.00">
        <walk edges="J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L" />
    </person>
    <person id="ped_152" depart="1217.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2.L" />
    </person>
    <person id="ped_153" depart="1225.00">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J1_1 J1_2_J1_1" />
    </person>
    <person id="ped_154" depart="1233.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2" />
    </person>
    <person id="ped_155" depart="1241.00">
        <walk edges="J0_3_J0_2.L J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L" />
    </person>
    <person id="ped_156" depart="1249.00">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J1_4_J1_3 J0_4_J1_4.L J0_4_J1_4" />
    </person>
    <person id="ped_157" depart="1257.00">
        <walk edges="J0_5_J1_5 J1_4_J1_5 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_4_J4_4 J3_4_J4_4.L J4_3_J4_4.L" />
    </person>
    <person id="ped_158" depart="1265.00">
        <walk edges="J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_159" depart="1273.00">
        <walk edges="J4_5_J3_5 J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_EL_south_T" />
    </person>
    <person id="ped_160" depart="1281.00">
        <walk edges="J4_1_J5_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J3_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_161" depart="1289.00">
        <walk edges="J1_4_J0_4 J1_4_J1_3 J1_2_J1_3 J2_2_J1_2.L" />
    </person>
    <person id="ped_162" depart="1297.00">
        <walk edges="J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4" />
    </person>
    <person id="ped_163" depart="1305.00">
        <walk edges="J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_164" depart="1313.00">
        <walk edges="J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J0_3_J1_3 J0_4_J0_3 J0_5_J0_4.L" />
    </person>
    <person id="ped_165" depart="1321.00">
        <walk edges="J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_166" depart="1329.00">
        <walk edges="J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J4_0" />
    </person>
    <person id="ped_167" depart="1337.00">
        <walk edges="EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1" />
    </person>
    <person id="ped_168" depart="1345.00">
        <walk edges="J3_1_J2_1 J4_1_J3_1 J5_1_J4_1 J5_2_J5_1 J5_3_J5_2 J5_4_J5_3 J5_5_J5_4" />
    </person>
    <person id="ped_169" depart="1353.00">
        <walk edges="J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J4_5_J5_5" />
    </person>
    <person id="ped_170" depart="1361.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3" />
    </person>
    <person id="ped_171" depart="1369.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_2_J3_1.L J3_2_J3_1" />
    </person>
    <person id="ped_172" depart="1377.00">
        <walk edges="J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L" />
    </person>
    <person id="ped_173" depart="1385.00">
        <walk edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_4_J1_3 J1_4_J0_4" />
    </person>
    <person id="ped_174" depart="1393.00">
        <walk edges="J3_4_J3_5 J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3 J4_4_J4_3.L J5_3_J4_3 J6_3_J5_3" />
    </person>
    <person id="ped_175" depart="1401.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_176" depart="1409.00">
        <walk edges="J4_1_J4_2.L J4_1_J4_2 J4_1_J3_1 J3_1_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_177" depart="1417.00">
        <walk edges="J6_2_J5_2.L J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_178" depart="1425.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_179" depart="1433.00">
        <walk edges="J6_3_J6_4.L J6_3_J6_4 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J3_3_J3_2" />
    </person>
    <person id="ped_180" depart="1441.00">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1 J3_1_J4_1 J4_0_J4_1.L J4_0_J4_1 J5_0_J4_0" />
    </person>
    <person id="ped_181" depart="1449.00">
        <walk edges="J4_4_J3_4.L J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_182" depart="1457.00">
        <walk edges="J6_5_J5_5 J6_4_J6_5 J6_3_J6_4.L J6_3_J6_4 J6_2_J6_3 J6_1_J6_2.L" />
    </person>
    <person id="ped_183" depart="1465.00">
        <walk edges="J3_0_J3_1.L J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1" />
    </person>
    <person id="ped_184" depart="1473.00">
        <walk edges="J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J0_4 J1_4_J0_4.L J0_4_J0_3" />
    </person>
    <person id="ped_185" depart="1481.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_186" depart="1489.00">
        <walk edges="J3_1_J3_0 J3_1_J2_1 J2_2_J2_1.L J2_2_J2_1" />
    </person>
    <person id="ped_187" depart="1497.00">
        <walk edges="J2_4_J3_4 J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L" />
    </person>
    <person id="ped_188" depart="1505.00">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3 J6_2_J6_3" />
    </person>
    <person id="ped_189" depart="1513.00">
        <walk edges="J1_5_J0_5 J1_4_J1_5 J1_3_J1_4 J1_2_J1_3 J1_1_J1_2" />
    </person>
    <person id="ped_190" depart="1521.00">
        <walk edges="J2_4_J2_3.L J2_4_J2_3 J2_4_J3_4 J2_4_J3_4.L J4_4_J3_4.L J4_4_J3_4 J5_4_J4_4.L" />
    </person>
    <person id="ped_191" depart="1529.00">
        <walk edges="J3_5_J4_5 J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J4_3_J3_3" />
    </person>
    <person id="ped_192" depart="1537.00">
        <walk edges="J5_2_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5" />
    </person>
    <person id="ped_193" depart="1545.00">
        <walk edges="J3_3_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L" />
    </person>
    <person id="ped_194" depart="1553.00">
        <walk edges="J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L" />
    </person>
    <person id="ped_195" depart="1561.00">
        <walk edges="J1_0_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L" />
    </person>
    <person id="ped_196" depart="1569.00">
        <walk edges="J3_1_J3_0 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J6_3" />
    </person>
    <person id="ped_197" depart="1577.00">
        <walk edges="J1_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4 J2_5_EL_north_T EL_north_T_J3_5" />
    </person>
    <person id="ped_198" depart="1585.00">
        <walk edges="J2_2_J3_2.L J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4" />
    </person>
    <person id="ped_199" depart="1593.00">
        <walk edges="J1_1_J1_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_200" depart="1601.00">
        <walk edges="J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L EL_north_T_J2_5.L" />
    </person>
    <person id="ped_201" depart="1609.00">
        <walk edges="J5_0_J4_0 J5_0_J5_1 J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J6_4" />
    </person>
    <person id="ped_202" depart="1617.00">
        <walk edges="J0_1_J1_1 J1_2_J1_1 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3" />
    </person>
    <person id="ped_203" depart="1625.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_1_J4_1 J4_1_J5_1 J5_2_J5_1 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5" />
    </person>
    <person id="ped_204" depart="1633.00">
        <walk edges="J0_5_J0_4.L J0_4_J1_4 J0_4_J1_4.L J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J5_3_J4_3" />
    </person>
    <person id="ped_205" depart="1641.00">
        <walk edges="J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3" />
    </person>
    <person id="ped_206" depart="1649.00">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_4_J6_4" />
    </person>
    <person id="ped_207" depart="1657.00">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_208" depart="1665.00">
        <walk edges="J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4 J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L" />
    </person>
    <person id="ped_209" depart="1673.00">
        <walk edges="J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_4_J2_4 J3_4_J2_4.L" />
    </person>
    <person id="ped_210" depart="1681.00">
        <walk edges="J3_4_J3_5.L J3_5_J4_5 J4_5_J5_5 J5_5_J5_4" />
    </person>
    <person id="ped_211" depart="1689.00">
        <walk edges="J0_3_J0_4 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J6_2_J5_2.L J6_2_J5_2 J6_2_J6_1" />
    </person>
    <person id="ped_212" depart="1697.00">
        <walk edges="J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J5_4_J5_5 J5_3_J5_4" />
    </person>
    <person id="ped_213" depart="1705.00">
        <walk edges="J5_2_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L" />
    </person>
    <person id="ped_214" depart="1713.00">
        <walk edges="EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J5_0 J5_0_J6_0 J6_0_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_5_J6_4" />
    </person>
    <person id="ped_215" depart="1721.00">
        <walk edges="J4_1_J4_0.L J4_1_J4_0 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J5_3" />
    </person>
    <person id="ped_216" depart="1729.00">
        <walk edges="J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1" />
    </person>
    <person id="ped_217" depart="1737.00">
        <walk edges="J1_4_J1_5 J1_3_J1_4 J2_3_J1_3 J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3" />
    </person>
    <person id="ped_218" depart="1745.00">
        <walk edges="J4_4_J5_4.L J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J6_0_J5_0" />
    </person>
    <person id="ped_219" depart="1753.00">
        <walk edges="J3_5_J4_5 J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0" />
    </person>
    <person id="ped_220" depart="1761.00">
        <walk edges="J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J4_0 J4_1_J4_0.L" />
    </person>
    <person id="ped_221" depart="1769.00">
        <walk edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_222" depart="1777.00">
        <walk edges="J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_0_J4_1.L J4_0_J4_1 J5_0_J4_0" />
    </person>
    <person id="ped_223" depart="1785.00">
        <walk edges="EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J3_4 J3_3_J3_4.L J3_4_J3_5" />
    </person>
    <person id="ped_224" depart="1793.00">
        <walk edges="J5_2_J6_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_0_J0_1" />
    </person>
    <person id="ped_225" depart="1801.00">
        <walk edges="J1_2_J0_2 J1_3_J1_2 J1_4_J1_3 J1_5_J1_4 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J6_5_J5_5" />
    </person>
    <person id="ped_226" depart="1809.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L" />
    </person>
    <person id="ped_227" depart="1817.00">
        <walk edges="EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_228" depart="1825.00">
        <walk edges="J0_1_J0_2 J0_2_J0_3 J1_3_J0_3 J1_4_J1_3 J1_5_J1_4" />
    </person>
    <person id="ped_229" depart="1833.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_0_J3_1 J3_0_J3_1.L J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J5_2" />
    </person>
    <person id="ped_230" depart="1841.00">
        <walk edges="J3_1_J3_0 J3_1_J2_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L" />
    </person>
    <person id="ped_231" depart="1849.00">
        <walk edges="J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_2_J5_2" />
    </person>
    <person id="ped_232" depart="1857.00">
        <walk edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2" />
    </person>
    <person id="ped_233" depart="1865.00">
        <walk edges="J0_1_J0_0 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L" />
    </person>
    <person id="ped_234" depart="1873.00">
        <walk edges="J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5 J3_4_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5" />
    </person>
    <person id="ped_235" depart="1881.00">
        <walk edges="J3_3_J2_3 J4_3_J3_3 J5_3_J4_3 J6_3_J5_3 J6_3_J6_4 J6_3_J6_4.L" />
    </person>
    <person id="ped_236" depart="1889.00">
        <walk edges="J3_1_J4_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4" />
    </person>
    <person id="ped_237" depart="1897.00">
        <walk edges="J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J3_4_J2_4.L" />
    </person>
    <person id="ped_238" depart="1905.00">
        <walk edges="J5_0_J4_0 J4_0_J4_1 J4_0_J4_1.L J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L" />
    </person>
    <person id="ped_239" depart="1913.00">
        <walk edges="J3_5_J4_5 J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L" />
    </person>
    <person id="ped_240" depart="1921.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_241" depart="1929.00">
        <walk edges="J4_4_J3_4.L J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_242" depart="1937.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L" />
    </person>
    <person id="ped_243" depart="1945.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J3_4 J3_3_J3_4.L J3_4_J4_4 J3_4_J4_4.L" />
    </person>
    <person id="ped_244" depart="1953.00">
        <walk edges="J3_4_J2_4.L J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3" />
    </person>
    <person id="ped_245" depart="1961.00">
        <walk edges="J1_3_J1_2 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J6_3 J6_4_J6_3" />
    </person>
    <person id="ped_246" depart="1969.00">
        <walk edges="J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_4_J4_4 J3_4_J4_4.L J4_4_J4_3" />
    </person>
    <person id="ped_247" depart="1977.00">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_4_J4_3.L" />
    </person>
    <person id="ped_248" depart="1985.00">
        <walk edges="J1_1_J2_1 J2_1_J2_2 J2_1_J2_2.L J3_2_J2_2.L" />
    </person>
    <person id="ped_249" depart="1993.00">
        <walk edges="J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_250" depart="2001.00">
        <walk edges="J6_2_J6_1 J6_2_J5_2 J6_2_J5_2.L J5_2_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_251" depart="2009.00">
        <walk edges="J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_4_J6_4" />
    </person>
    <person id="ped_252" depart="2017.00">
        <walk edges="J3_4_J2_4.L J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J6_1_J5_1" />
    </person>
    <person id="ped_253" depart="2025.00">
        <walk edges="J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J6_4_J5_4.L" />
    </person>
    <person id="ped_254" depart="2033.00">
        <walk edges="J4_4_J5_4 J4_3_J4_4.L J4_3_J4_4 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_255" depart="2041.00">
        <walk edges="J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J4_4 J4_5_J4_4.L J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L" />
    </person>
    <person id="ped_256" depart="2049.00">
        <walk edges="J1_5_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J5_1" />
    </person>
    <person id="ped_257" depart="2057.00">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 J1_2_J1_3 J2_3_J1_3 J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4 J2_4_J3_4.L" />
    </person>
    <person id="ped_258" depart="2065.00">
        <walk edges="J4_3_J4_4 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_259" depart="2073.00">
        <walk edges="J2_5_J1_5 J2_5_J2_4 J2_5_J2_4.L J1_4_J2_4.L J1_4_J2_4" />
    </person>
    <person id="ped_260" depart="2081.00">
        <walk edges="J4_3_J4_4 J4_3_J5_3 J5_2_J5_3 J5_2_J6_2 J5_2_J6_2.L" />
    </person>
    <person id="ped_261" depart="2089.00">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3" />
    </person>
    <person id="ped_262" depart="2097.00">
        <walk edges="J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J5_4_J5_5 J5_3_J5_4 J5_2_J5_3 J5_1_J5_2 J5_1_J6_1" />
    </person>
    <person id="ped_263" depart="2105.00">
        <walk edges="J5_1_J5_2 J5_1_J4_1 J4_2_J4_1.L J4_2_J4_1" />
    </person>
    <person id="ped_264" depart="2113.00">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J4_1 J4_1_J5_1 J5_1_J5_0" />
    </person>
    <person id="ped_265" depart="2121.00">
        <walk edges="J1_2_J2_2.L J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J3_4 J3_3_J3_4.L J4_4_J3_4.L" />
    </person>
    <person id="ped_266" depart="2129.00">
        <walk edges="J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3" />
    </person>
    <person id="ped_267" depart="2137.00">
        <walk edges="J4_0_J3_0 J4_0_J4_1 J4_0_J4_1.L J4_1_J5_1 J6_1_J5_1" />
    </person>
    <person id="ped_268" depart="2145.00">
        <walk edges="J5_0_J6_0 J4_0_J5_0 J4_1_J4_0.L J4_1_J4_0 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_269" depart="2153.00">
        <walk edges="J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J5_4_J4_4.L J5_4_J4_4" />
    </person>
    <person id="ped_270" depart="2161.00">
        <walk edges="J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T" />
    </person>
    <person id="ped_271" depart="2169.00">
        <walk edges="J6_1_J6_2 J6_1_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1" />
    </person>
    <person id="ped_272" depart="2177.00">
        <walk edges="J5_1_J5_2 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5" />
    </person>
    <person id="ped_273" depart="2185.00">
        <walk edges="J2_4_J3_4 J2_4_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_2_J3_3.L J3_2_J3_3 J3_2_J4_2" />
    </person>
    <person id="ped_274" depart="2193.00">
        <walk edges="J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_275" depart="2201.00">
        <walk edges="J0_4_J0_3 J0_2_J0_3" />
    </person>
    <person id="ped_276" depart="2209.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1 J2_0_J2_1.L" />
    </person>
    <person id="ped_277" depart="2217.00">
        <walk edges="J2_1_J2_0 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4" />
    </person>
    <person id="ped_278" depart="2225.00">
        <walk edges="J4_5_J3_5 J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_3_J3_4.L" />
    </person>
    <person id="ped_279" depart="2233.00">
        <walk edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_3_J2_2.L" />
    </person>
    <person id="ped_280" depart="2241.00">
        <walk edges="J5_5_J4_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2 J4_2_J5_2.L J4_2_J5_2 J4_1_J4_2.L" />
    </person>
    <person id="ped_281" depart="2249.00">
        <walk edges="J4_3_J4_4 J5_3_J4_3 J6_3_J5_3 J6_2_J6_3 J6_1_J6_2.L J6_1_J6_2" />
    </person>
    <person id="ped_282" depart="2257.00">
        <walk edges="J4_5_J3_5 J4_5_J3_5.L J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1" />
    </person>
    <person id="ped_283" depart="2265.00">
        <walk edges="J0_5_J0_4.L J0_4_J1_4 J0_4_J1_4.L J1_4_J2_4 J1_4_J2_4.L J2_4_J3_4 J2_4_J3_4.L" />
    </person>
    <person id="ped_284" depart="2273.00">
        <walk edges="J4_0_J4_1.L J4_0_J4_1 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0" />
    </person>
    <person id="ped_285" depart="2281.00">
        <walk edges="J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_286" depart="2289.00">
        <walk edges="J0_3_J0_2.L J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_287" depart="2297.00">
        <walk edges="J5_4_J5_3 J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_2_J0_3" />
    </person>
    <person id="ped_288" depart="2305.00">
        <walk edges="J4_3_J4_4 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </person>
    <person id="ped_289" depart="2313.00">
        <walk edges="J5_5_J5_4 J5_4_J5_3 J4_3_J5_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_290" depart="2321.00">
        <walk edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_291" depart="2329.00">
        <walk edges="J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5" />
    </person>
    <person id="ped_292" depart="2337.00">
        <walk edges="J3_3_J3_4.L J4_4_J3_4.L J4_4_J3_4 J4_4_J4_5 J4_4_J4_5.L" />
    </person>
    <person id="ped_293" depart="2345.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_294" depart="2353.00">
        <walk edges="J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_295" depart="2361.00">
        <walk edges="J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2.L" />
    </person>
    <person id="ped_296" depart="2369.00">
        <walk edges="J2_0_J1_0 J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J2_5_J2_4.L J2_5_J2_4 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J5_5_J4_5.L J5_5_J4_5 J6_5_J5_5" />
    </person>
    <person id="ped_297" depart="2377.00">
        <walk edges="J6_4_J6_3 J5_4_J6_4.L J5_4_J6_4 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4 J2_4_J3_4.L J2_4_J3_4 J1_4_J2_4.L J1_4_J2_4 J0_4_J1_4.L J0_4_J1_4" />
    </person>
    <person id="ped_298" depart="2385.00">
        <walk edges="J2_0_EL_south_T J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_299" depart="2393.00">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_4_J3_3.L J3_4_J3_3 J3_5_J3_4.L J3_5_J3_4 EL_north_T_J3_5 J2_5_EL_north_T" />
    </person>
    <person id="ped_300" depart="2401.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_301" depart="2409.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J2_4_J3_4.L J2_4_J3_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_302" depart="2417.00">
        <walk edges="J5_4_J6_4.L J5_4_J6_4 J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_303" depart="2425.00">
        <walk edges="J5_5_J6_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2 J4_2_J5_2.L" />
    </person>
    <person id="ped_304" depart="2433.00">
        <walk edges="J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_305" depart="2441.00">
        <walk edges="J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J1_3 J1_3_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_306" depart="2449.00">
        <walk edges="J0_2_J0_3 J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J2_1_J1_1 J2_1_J3_1" />
    </person>
    <person id="ped_307" depart="2457.00">
        <walk edges="J6_1_J6_0 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J6_5 J6_5_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L" />
    </person>
    <person id="ped_308" depart="2465.00">
        <walk edges="J2_2_J1_2.L J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J6_4_J5_4.L" />
    </person>
    <person id="ped_309" depart="2473.00">
        <walk edges="J0_3_J0_2 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_2_J3_3.L J3_2_J3_3 J4_2_J3_2.L" />
    </person>
    <person id="ped_310" depart="2481.00">
        <walk edges="J5_1_J5_2 J5_2_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_311" depart="2489.00">
        <walk edges="J4_1_J5_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J4_3_J4_4 J4_3_J4_4.L J4_4_J4_5 J4_4_J4_5.L" />
    </person>
    <person id="ped_312" depart="2497.00">
        <walk edges="J1_5_J1_4 J1_4_J1_3 J2_3_J1_3 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J5_0_J5_1" />
    </person>
    <person id="ped_313" depart="2505.00">
        <walk edges="J4_2_J5_2 J4_2_J4_3 J4_2_J4_3.L J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_314" depart="2513.00">
        <walk edges="J2_0_J2_1.L J2_1_J3_1 J4_1_J3_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L" />
    </person>
    <person id="ped_315" depart="2521.00">
        <walk edges="J0_1_J1_1 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_316" depart="2529.00">
        <walk edges="J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J3_3_J4_3 J3_3_J2_3 J2_3_J1_3" />
    </person>
    <person id="ped_317" depart="2537.00">
        <walk edges="J3_5_J4_5 J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J0_5 J0_5_J0_4 J0_5_J0_4.L J0_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </person>
    <person id="ped_318" depart="2545.00">
        <walk edges="J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J3_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_319" depart="2553.00">
        <walk edges="J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4 J6_3_J6_4.L J6_4_J5_4 J6_4_J5_4.L J5_4_J4_4 J5_4_J4_4.L J4_4_J3_4 J4_4_J3_4.L J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J2_4_J1_4.L" />
    </person>
    <person id="ped_320" depart="2561.00">
        <walk edges="J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T" />
    </person>
    <person id="ped_321" depart="2569.00">
        <walk edges="J3_1_J3_2.L J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_322" depart="2577.00">
        <walk edges="J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3" />
    </person>
    <person id="ped_323" depart="2585.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J1_3" />
    </person>
    <person id="ped_324" depart="2593.00">
        <walk edges="J0_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J6_3" />
    </person>
    <person id="ped_325" depart="2601.00">
        <walk edges="J3_0_J3_1.L J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </person>
    <person id="ped_326" depart="2609.00">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J1_1" />
    </person>
    <person id="ped_327" depart="2617.00">
        <walk edges="J5_4_J6_4 J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5" />
    </person>
    <person id="ped_328" depart="2625.00">
        <walk edges="J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L" />
    </person>
    <person id="ped_329" depart="2633.00">
        <walk edges="J5_5_J5_4 J4_5_J5_5 J3_5_J4_5 J3_5_J3_4 J3_5_J3_4.L" />
    </person>
    <person id="ped_330" depart="2641.00">
        <walk edges="J4_3_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_331" depart="2649.00">
        <walk edges="EL_north_T_J3_5 J3_5_J4_5 J4_5_J5_5 J5_4_J5_5 J5_3_J5_4 J5_2_J5_3 J5_1_J5_2 J5_0_J5_1 J6_0_J5_0" />
    </person>
    <person id="ped_332" depart="2657.00">
        <walk edges="J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2.L J0_2_J1_2 J0_2_J0_1" />
    </person>
    <person id="ped_333" depart="2665.00">
        <walk edges="J5_0_J4_0 J5_1_J5_0 J5_2_J5_1 J5_3_J5_2 J4_3_J5_3 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5" />
    </person>
    <person id="ped_334" depart="2673.00">
        <walk edges="EL_south_T_J2_0 J3_0_EL_south_T J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_4_J3_3.L" />
    </person>
    <person id="ped_335" depart="2681.00">
        <walk edges="J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J5_1 J5_1_J6_1 J6_1_J6_0" />
    </person>
    <person id="ped_336" depart="2689.00">
        <walk edges="J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_337" depart="2697.00">
        <walk edges="J6_3_J6_4.L J6_3_J6_4 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1" />
    </person>
    <person id="ped_338" depart="2705.00">
        <walk edges="J3_4_J4_4.L J3_4_J4_4 J3_3_J3_4.L J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_339" depart="2713.00">
        <walk edges="J6_3_J5_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J1_2_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_340" depart="2721.00">
        <walk edges="J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2.L J4_3_J4_2 J4_3_J5_3 J5_3_J6_3" />
    </person>
    <person id="ped_341" depart="2729.00">
        <walk edges="J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J6_4_J5_4.L" />
    </person>
    <person id="ped_342" depart="2737.00">
        <walk edges="J5_3_J6_3 J5_2_J5_3 J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1 J3_0_EL_south_T EL_south_T_J2_0" />
    </person>
    <person id="ped_343" depart="2745.00">
        <walk edges="J1_2_J0_2 J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2.L" />
    </person>
    <person id="ped_344" depart="2753.00">
        <walk edges="J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_345" depart="2761.00">
        <walk edges="J1_4_J1_5 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_4_J4_4" />
    </person>
    <person id="ped_346" depart="2769.00">
        <walk edges="J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5 J4_5_J5_5 J5_5_J5_4 J5_4_J5_3" />
    </person>
    <person id="ped_347" depart="2777.00">
        <walk edges="J5_2_J6_2.L J5_2_J6_2 J5_2_J5_3 J5_3_J5_4 J5_4_J5_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L" />
    </person>
    <person id="ped_348" depart="2785.00">
        <walk edges="J2_1_J1_1 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J4_5 J4_4_J4_5.L" />
    </person>
    <person id="ped_349" depart="2793.00">
        <walk edges="J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J4_3_J3_3 J4_4_J4_3.L" />
    </person>
    <person id="ped_350" depart="2801.00">
        <walk edges="J5_3_J4_3 J4_3_J3_3 J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3 J2_4_J1_4" />
    </person>
    <person id="ped_351" depart="2809.00">
        <walk edges="EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J1_5 J1_5_J1_4 J1_4_J0_4" />
    </person>
    <person id="ped_352" depart="2817.00">
        <walk edges="J4_0_J5_0 J4_1_J4_0.L J4_1_J4_0 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2 J4_4_J4_3.L J4_4_J4_3 J3_4_J4_4.L J3_4_J4_4" />
    </person>
    <person id="ped_353" depart="2825.00">
        <walk edges="J1_3_J1_4 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L J2_5_J2_4 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J4_5_J3_5.L J4_5_J3_5" />
    </person>
    <person id="ped_354" depart="2833.00">
        <walk edges="J0_0_J0_1 J1_1_J0_1 J1_1_J1_2" />
    </person>
    <person id="ped_355" depart="2841.00">
        <walk edges="J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_356" depart="2849.00">
        <walk edges="J6_1_J5_1 J5_1_J5_2 J5_2_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J2_3 J2_4_J2_3.L" />
    </person>
    <person id="ped_357" depart="2857.00">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_1_J4_2.L J4_1_J4_2 J3_1_J4_1" />
    </person>
    <person id="ped_358" depart="2865.00">
        <walk edges="J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J6_3_J5_3" />
    </person>
    <person id="ped_359" depart="2873.00">
        <walk edges="J3_2_J3_3 J3_2_J3_3.L J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L" />
    </person>
    <person id="ped_360" depart="2881.00">
        <walk edges="J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_4_J5_3 J5_4_J6_4 J5_4_J6_4.L" />
    </person>
    <person id="ped_361" depart="2889.00">
        <walk edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J0_2_J1_2.L J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_362" depart="2897.00">
        <walk edges="J0_2_J1_2.L J1_2_J1_3 J2_3_J1_3 J2_3_J2_4" />
    </person>
    <person id="ped_363" depart="2905.00">
        <walk edges="J3_0_EL_south_T J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3 J0_5_J0_4.L J0_5_J0_4" />
    </person>
    <person id="ped_364" depart="2913.00">
        <walk edges="J5_3_J5_4 J5_3_J4_3 J4_3_J3_3 J3_4_J3_3.L J3_4_J3_3" />
    </person>
    <person id="ped_365" depart="2921.00">
        <walk edges="J6_2_J6_3 J6_2_J5_2 J6_2_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2" />
    </person>
    <person id="ped_366" depart="2929.00">
        <walk edges="J5_1_J5_0 J4_1_J5_1 J3_1_J4_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_367" depart="2937.00">
        <walk edges="J0_1_J0_2 J0_2_J0_3 J1_3_J0_3 J1_4_J1_3 J1_4_J1_5" />
    </person>
    <person id="ped_368" depart="2945.00">
        <walk edges="J2_5_J2_4.L J2_4_J1_4 J2_4_J1_4.L J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_369" depart="2953.00">
        <walk edges="J6_1_J6_2 J5_1_J6_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1" />
    </person>
    <person id="ped_370" depart="2961.00">
        <walk edges="J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_371" depart="2969.00">
        <walk edges="J5_3_J5_4 J4_3_J5_3 J3_3_J4_3 J3_3_J3_2 J3_3_J3_2.L J2_2_J3_2.L J2_2_J3_2" />
    </person>
    <person id="ped_372" depart="2977.00">
        <walk edges="J3_3_J2_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1" />
    </person>
    <person id="ped_373" depart="2985.00">
        <walk edges="J4_0_J4_1.L J3_1_J4_1 J2_1_J3_1" />
    </person>
    <person id="ped_374" depart="2993.00">
        <walk edges="J2_0_EL_south_T J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5" />
    </person>
    <person id="ped_375" depart="3001.00">
        <walk edges="J1_4_J1_5 J1_4_J1_3 J1_3_J1_2 J0_2_J1_2.L" />
    </person>
    <person id="ped_376" depart="3009.00">
        <walk edges="J5_2_J6_2 J5_2_J5_3 J4_3_J5_3 J4_3_J4_4" />
    </person>
    <person id="ped_377" depart="3017.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_378" depart="3025.00">
        <walk edges="J5_4_J6_4.L J5_4_J6_4 J5_4_J5_3 J4_3_J5_3 J3_3_J4_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_379" depart="3033.00">
        <walk edges="J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J1_1_J2_1" />
    </person>
    <person id="ped_380" depart="3041.00">
        <walk edges="J6_0_J6_1 J5_0_J6_0 J4_0_J5_0 J3_0_J4_0.L J3_0_J4_0 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_4_J0_3" />
    </person>
    <person id="ped_381" depart="3049.00">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_382" depart="3057.00">
        <walk edges="J4_1_J4_2 J5_1_J4_1 J6_1_J5_1 J6_0_J6_1" />
    </person>
    <person id="ped_383" depart="3065.00">
        <walk edges="J4_4_J4_5.L J4_4_J4_5 J5_4_J4_4.L J5_4_J4_4 J6_4_J5_4.L J6_4_J5_4 J6_3_J6_4.L J6_3_J6_4" />
    </person>
    <person id="ped_384" depart="3073.00">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J4_3_J3_3 J4_3_J4_4 J4_3_J4_4.L J4_4_J5_4" />
    </person>
    <person id="ped_385" depart="3081.00">
        <walk edges="J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J0_3_J1_3 J0_2_J0_3 J0_2_J0_1" />
    </person>
    <person id="ped_386" depart="3089.00">
        <walk edges="J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J5_4_J6_4" />
    </person>
    <person id="ped_387" depart="3097.00">
        <walk edges="J0_0_J0_1 J1_1_J0_1 J1_2_J1_1 J1_2_J1_3 J1_3_J1_4 J1_4_J1_5" />
    </person>
    <person id="ped_388" depart="3105.00">
        <walk edges="J3_3_J3_4.L J3_3_J3_4 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J4_0_J4_1.L J4_0_J4_1" />
    </person>
    <person id="ped_389" depart="3113.00">
        <walk edges="J3_4_J2_4 J3_4_J4_4 J3_4_J4_4.L J4_4_J5_4 J4_4_J5_4.L J5_4_J6_4 J5_4_J6_4.L" />
    </person>
    <person id="ped_390" depart="3121.00">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J3_3_J2_3 J3_3_J4_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_391" depart="3129.00">
        <walk edges="J3_4_J2_4 J3_4_J3_3 J3_4_J3_3.L J3_3_J4_3 J4_3_J5_3 J5_3_J5_2 J5_2_J5_1" />
    </person>
    <person id="ped_392" depart="3137.00">
        <walk edges="J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J3_3_J2_3 J3_3_J4_3 J4_3_J5_3 J5_2_J5_3 J5_1_J5_2 J6_1_J5_1" />
    </person>
    <person id="ped_393" depart="3145.00">
        <walk edges="J5_3_J5_2 J4_3_J5_3 J4_4_J4_3.L J4_4_J4_3 J4_4_J3_4 J4_4_J3_4.L" />
    </person>
    <person id="ped_394" depart="3153.00">
        <walk edges="J6_1_J5_1 J5_1_J4_1 J4_2_J4_1.L" />
    </person>
    <person id="ped_395" depart="3161.00">
        <walk edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J6_2_J5_2.L J6_2_J5_2 J6_3_J6_2" />
    </person>
    <person id="ped_396" depart="3169.00">
        <walk edges="J4_1_J4_0 J4_2_J4_1.L J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2 J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_397" depart="3177.00">
        <walk edges="J6_5_J6_4 J5_5_J6_5 J5_5_J4_5 J5_5_J4_5.L J4_5_J3_5 J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J2_4" />
    </person>
    <person id="ped_398" depart="3185.00">
        <walk edges="J6_1_J6_2.L J6_1_J6_2 J6_1_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </person>
    <person id="ped_399" depart="3193.00">
        <walk edges="J1_4_J1_5 J2_4_J1_4.L J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_3_J3_4.L" />
    </person>
    <person id="ped_400" depart="3201.00">
        <walk edges="J4_2_J4_3.L J4_2_J4_3 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_401" depart="3209.00">
        <walk edges="J3_5_J3_4 J3_5_J3_4.L J3_4_J3_3 J3_4_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_0_J3_1.L" />
    </person>
    <person id="ped_402" depart="3217.00">
        <walk edges="EL_south_T_J3_0 J2_0_EL_south_T J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_403" depart="3225.00">
        <walk edges="J2_4_J2_3 J2_4_J3_4 J2_4_J3_4.L J3_4_J4_4 J3_4_J4_4.L J4_3_J4_4.L J4_3_J4_4" />
    </person>
    <person id="ped_404" depart="3233.00">
        <walk edges="J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J5_1 J5_1_J6_1 J6_1_J6_2 J6_1_J6_2.L J6_2_J6_3 J6_3_J6_4" />
    </person>
    <person id="ped_405" depart="3241.00">
        <walk edges="J2_3_J3_3 J2_3_J1_3 J1_4_J1_3 J0_4_J1_4.L" />
    </person>
    <person id="ped_406" depart="3249.00">
        <walk edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1 J3_1_J4_1 J4_1_J5_1 J5_1_J6_1 J6_1_J6_0" />
    </person>
    <person id="ped_407" depart="3257.00">
        <walk edges="J5_3_J5_2 J4_2_J5_2.L J4_2_J5_2 J4_2_J4_1 J4_2_J4_1.L" />
    </person>
    <person id="ped_408" depart="3265.00">
        <walk edges="J0_2_J0_3 J0_2_J1_2 J0_2_J1_2.L J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_1_J4_2.L" />
    </person>
    <person id="ped_409" depart="3273.00">
        <walk edges="EL_south_T_J3_0 J2_0_EL_south_T J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_4_J2_3.L J2_4_J2_3 J1_4_J2_4.L" />
    </person>
    <person id="ped_410" depart="3281.00">
        <walk edges="J0_2_J1_2.L J2_2_J1_2.L J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J4_2_J4_3" />
    </person>
    <person id="ped_411" depart="3289.00">
        <walk edges="J5_2_J5_1 J4_1_J5_1 J3_1_J4_1 J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_412" depart="3297.00">
        <walk edges="J6_5_J6_4 J6_4_J6_3 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3" />
    </person>
    <person id="ped_413" depart="3305.00">
        <walk edges="J5_3_J5_4 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_3_J1_2" />
    </person>
    <person id="ped_414" depart="3313.00">
        <walk edges="J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_4_J4_3.L J4_4_J4_3 J4_5_J4_4.L J4_5_J4_4" />
    </person>
    <person id="ped_415" depart="3321.00">
        <walk edges="J4_5_J4_4 J4_5_J4_4.L J4_4_J3_4 J4_4_J3_4.L J2_4_J3_4.L J2_4_J3_4 J2_4_J2_3" />
    </person>
    <person id="ped_416" depart="3329.00">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J1_1_J2_1 J0_1_J1_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_417" depart="3337.00">
        <walk edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_418" depart="3345.00">
        <walk edges="J1_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_419" depart="3353.00">
        <walk edges="J1_0_J0_0 J1_0_J1_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1" />
    </person>
    <person id="ped_420" depart="3361.00">
        <walk edges="J3_0_J3_1.L J3_0_J3_1 EL_south_T_J3_0.L EL_south_T_J3_0 J2_0_EL_south_T" />
    </person>
    <person id="ped_421" depart="3369.00">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J2_2_J3_2.L J2_2_J3_2 J2_1_J2_2.L J2_1_J2_2" />
    </person>
    <person id="ped_422" depart="3377.00">
        <walk edges="J5_4_J5_3 J4_4_J5_4.L J4_4_J5_4 J3_4_J4_4.L J3_4_J4_4 J3_4_J3_5 J3_4_J3_5.L" />
    </person>
    <person id="ped_423" depart="3385.00">
        <walk edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3" />
    </person>
    <person id="ped_424" depart="3393.00">
        <walk edges="J5_4_J6_4.L J5_4_J6_4 J5_4_J5_3 J4_3_J5_3 J3_3_J4_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_425" depart="3401.00">
        <walk edges="J4_3_J5_3 J4_3_J4_2 J4_3_J4_2.L J4_2_J4_1 J4_2_J4_1.L J4_1_J3_1 J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_426" depart="3409.00">
        <walk edges="J1_1_J2_1 J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_427" depart="3417.00">
        <walk edges="J5_2_J5_3 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_428" depart="3425.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1" />
    </person>
    <person id="ped_429" depart="3433.00">
        <walk edges="J0_5_J0_4 J0_5_J0_4.L J0_4_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_2_J4_3.L J4_2_J4_3 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_430" depart="3441.00">
        <walk edges="J0_2_J0_3 J1_3_J0_3 J1_4_J1_3 J2_4_J1_4.L J2_4_J1_4 J2_5_J2_4.L" />
    </person>
    <person id="ped_431" depart="3449.00">
        <walk edges="J4_5_J4_4 J3_5_J4_5 EL_north_T_J3_5 J2_5_EL_north_T J1_5_J2_5 J0_5_J1_5 J0_4_J0_5" />
    </person>
    <person id="ped_432" depart="3457.00">
        <walk edges="J1_0_J1_1 J1_1_J1_2 J2_2_J1_2.L" />
    </person>
    <person id="ped_433" depart="3465.00">
        <walk edges="J5_3_J4_3 J5_4_J5_3 J5_5_J5_4" />
    </person>
    <person id="ped_434" depart="3473.00">
        <walk edges="J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_435" depart="3481.00">
        <walk edges="EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0 J3_0_J4_0.L J4_0_J4_1" />
    </person>
    <person id="ped_436" depart="3489.00">
        <walk edges="J6_1_J6_2 J6_1_J5_1 J5_1_J4_1 J4_2_J4_1.L" />
    </person>
    <person id="ped_437" depart="3497.00">
        <walk edges="J4_4_J4_3 J4_4_J4_3.L J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_2_J1_3 J0_2_J1_2.L" />
    </person>
    <person id="ped_438" depart="3505.00">
        <walk edges="J4_0_J4_1.L J4_1_J5_1 J5_2_J5_1 J6_2_J5_2.L" />
    </person>
    <person id="ped_439" depart="3513.00">
        <walk edges="J1_5_J2_5 J2_5_EL_north_T EL_north_T_J3_5 J3_5_J4_5" />
    </person>
    <person id="ped_440" depart="3521.00">
        <walk edges="J2_3_J2_2 J2_3_J3_3 J3_3_J4_3 J4_3_J5_3 J5_3_J5_4" />
    </person>
    <person id="ped_441" depart="3529.00">
        <walk edges="J4_2_J5_2 J4_2_J4_3 J4_2_J4_3.L J3_3_J4_3 J3_4_J3_3.L J3_4_J3_3 J3_4_J2_4" />
    </person>
    <person id="ped_442" depart="3537.00">
        <walk edges="J4_5_J3_5.L J3_5_EL_north_T EL_north_T_J2_5 EL_north_T_J2_5.L J2_5_J2_4 J2_5_J2_4.L J2_4_J2_3 J2_4_J2_3.L J1_3_J2_3" />
    </person>
    <person id="ped_443" depart="3545.00">
        <walk edges="J2_4_J2_5.L J2_4_J2_5 J2_3_J2_4.L J2_3_J2_4 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 EL_south_T_J2_0 EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J4_0" />
    </person>
    <person id="ped_444" depart="3553.00">
        <walk edges="J6_4_J6_5 J6_3_J6_4.L J6_3_J6_4 J5_3_J6_3 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_445" depart="3561.00">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J2_4 J2_3_J2_4.L J2_4_J2_5 J2_4_J2_5.L" />
    </person>
    <person id="ped_446" depart="3569.00">
        <walk edges="EL_south_T_J3_0 EL_south_T_J3_0.L J3_0_J3_1 J3_0_J3_1.L J4_1_J3_1 J4_2_J4_1.L J4_2_J4_1 J4_3_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_447" depart="3577.00">
        <walk edges="J3_2_J2_2.L J2_2_J1_2 J2_2_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_448" depart="3585.00">
        <walk edges="J5_5_J6_5 J5_5_J5_4 J5_4_J5_3 J5_3_J5_2 J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </person>
    <person id="ped_449" depart="3593.00">
        <walk edges="J1_5_J0_5 J2_5_J1_5 EL_north_T_J2_5.L EL_north_T_J2_5 J3_5_EL_north_T J3_4_J3_5.L J3_4_J3_5 J3_3_J3_4.L J3_3_J3_4 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_1_J4_1" />
    </person>
</routes>
