<routes>
    <person id="initped_0" depart="0.00" departPos="random">
        <walk edges="J1_4_J0_3 J1_4_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </person>
    <person id="initped_1" depart="0.00" departPos="random">
        <walk edges="J3_2_J3_3 J3_2_RB_E RB_S_RB_E RB_W_RB_S J1_2_RB_W J0_2_J1_2.L" />
    </person>
    <person id="initped_10" depart="0.00" departPos="random">
        <walk edges="RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </person>
    <person id="initped_11" depart="0.00" departPos="random">
        <walk edges="J4_2_J4_1 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2" />
    </person>
    <person id="initped_12" depart="0.00" departPos="random">
        <walk edges="J1_0_J1_1 J1_0_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_4" />
    </person>
    <person id="initped_13" depart="0.00" departPos="random">
        <walk edges="J1_3_J2_3 J2_3_RB_N RB_E_RB_N J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_1_J4_2.L J4_1_J4_2" />
    </person>
    <person id="initped_14" depart="0.00" departPos="random">
        <walk edges="J1_1_J0_1 J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </person>
    <person id="initped_15" depart="0.00" departPos="random">
        <walk edges="J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="initped_16" depart="0.00" departPos="random">
        <walk edges="J2_4_J3_4 J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="initped_17" depart="0.00" departPos="random">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1 J1_1_J2_1" />
    </person>
    <person id="initped_18" depart="0.00" departPos="random">
        <walk edges="J3_2_J4_2.L J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="initped_19" depart="0.00" departPos="random">
        <walk edges="J1_3_J2_3 J2_3_RB_N RB_E_RB_N J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_1_J4_2.L J4_1_J4_2 J3_0_J4_1" />
    </person>
    <person id="initped_2" depart="0.00" departPos="random">
        <walk edges="J2_4_J2_3.L J2_3_RB_N RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="initped_20" depart="0.00" departPos="random">
        <walk edges="J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="initped_21" depart="0.00" departPos="random">
        <walk edges="J4_1_J3_0 J4_2_J4_1 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="initped_22" depart="0.00" departPos="random">
        <walk edges="J1_2_J1_1 J1_2_RB_W RB_W_RB_S J2_1_RB_S J2_1_J3_1 J3_0_J3_1" />
    </person>
    <person id="initped_23" depart="0.00" departPos="random">
        <walk edges="J2_4_J2_3 J2_4_J3_4 J3_3_J3_4 J4_3_J3_3" />
    </person>
    <person id="initped_24" depart="0.00" departPos="random">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_3_J1_2" />
    </person>
    <person id="initped_25" depart="0.00" departPos="random">
        <walk edges="RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2 J1_4_J1_3 J0_3_J1_4" />
    </person>
    <person id="initped_26" depart="0.00" departPos="random">
        <walk edges="J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J3_4_J2_4.L" />
    </person>
    <person id="initped_27" depart="0.00" departPos="random">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </person>
    <person id="initped_28" depart="0.00" departPos="random">
        <walk edges="J0_2_J0_1 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </person>
    <person id="initped_29" depart="0.00" departPos="random">
        <walk edges="J3_4_J3_3 J3_2_J3_3 J3_1_J3_2 J3_0_J3_1" />
    </person>
    <person id="initped_3" depart="0.00" departPos="random">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_N_RB_W J2_3_RB_N" />
    </person>
    <person id="initped_30" depart="0.00" departPos="random">
        <walk edges="J4_3_J3_3 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="initped_31" depart="0.00" departPos="random">
        <walk edges="J3_3_J2_3 J3_3_J3_2 J3_2_J3_1 J3_1_J2_1" />
    </person>
    <person id="initped_32" depart="0.00" departPos="random">
        <walk edges="J3_0_J4_1 J3_1_J3_0 J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N J2_3_J1_3" />
    </person>
    <person id="initped_33" depart="0.00" departPos="random">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="initped_34" depart="0.00" departPos="random">
        <walk edges="J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </person>
    <person id="initped_35" depart="0.00" departPos="random">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J3_3_J2_3" />
    </person>
    <person id="initped_36" depart="0.00" departPos="random">
        <walk edges="J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </person>
    <person id="initped_37" depart="0.00" departPos="random">
        <walk edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2" />
    </person>
    <person id="initped_38" depart="0.00" departPos="random">
        <walk edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </person>
    <person id="initped_39" depart="0.00" departPos="random">
        <walk edges="J0_1_J1_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3" />
    </person>
    <person id="initped_4" depart="0.00" departPos="random">
        <walk edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </person>
    <person id="initped_40" depart="0.00" departPos="random">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J0_1_J1_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_3_J1_4" />
    </person>
    <person id="initped_41" depart="0.00" departPos="random">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_4_J3_3" />
    </person>
    <person id="initped_42" depart="0.00" departPos="random">
        <walk edges="J1_0_J0_1 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="initped_43" depart="0.00" departPos="random">
        <walk edges="J2_0_J3_0 J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </person>
    <person id="initped_44" depart="0.00" departPos="random">
        <walk edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S J2_1_RB_S" />
    </person>
    <person id="initped_5" depart="0.00" departPos="random">
        <walk edges="J0_2_J1_2.L J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="initped_6" depart="0.00" departPos="random">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_1_J3_1 J3_1_J4_1 J4_1_J4_2 J4_1_J4_2.L" />
    </person>
    <person id="initped_7" depart="0.00" departPos="random">
        <walk edges="J0_3_J1_4 J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2" />
    </person>
    <person id="initped_8" depart="0.00" departPos="random">
        <walk edges="J3_1_J4_1 J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="initped_9" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1 J2_0_J3_0" />
    </person>
    <person id="ped_0" depart="1.00">
        <walk edges="J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_J2_1" />
    </person>
    <person id="ped_1" depart="7.90">
        <walk edges="J1_0_J0_1 J1_0_J1_1 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J3_3_J3_2" />
    </person>
    <person id="ped_2" depart="14.79">
        <walk edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_J1_1" />
    </person>
    <person id="ped_3" depart="21.69">
        <walk edges="RB_W_J1_2.L J1_1_J1_2 J1_1_J2_1" />
    </person>
    <person id="ped_4" depart="28.59">
        <walk edges="J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N J2_3_J1_3" />
    </person>
    <person id="ped_5" depart="35.48">
        <walk edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </person>
    <person id="ped_6" depart="42.38">
        <walk edges="J1_1_J1_0 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_7" depart="49.28">
        <walk edges="J0_3_J0_2 J0_2_J0_3 J1_2_J0_2.L" />
    </person>
    <person id="ped_8" depart="56.17">
        <walk edges="J0_1_J1_0 J1_1_J0_1 J1_2_J1_1 J1_2_RB_W" />
    </person>
    <person id="ped_9" depart="63.07">
        <walk edges="J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_10" depart="69.97">
        <walk edges="J2_0_J2_1.L J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2 J1_4_J1_3 J0_3_J1_4" />
    </person>
    <person id="ped_11" depart="76.86">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_12" depart="83.76">
        <walk edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_13" depart="90.66">
        <walk edges="J1_4_J1_3 J2_3_J1_3 J2_3_RB_N RB_E_RB_N J3_2_RB_E" />
    </person>
    <person id="ped_14" depart="97.55">
        <walk edges="J2_3_J3_3 J3_2_J3_3" />
    </person>
    <person id="ped_15" depart="104.45">
        <walk edges="J4_3_J4_2 J4_1_J4_2.L J4_1_J4_2 J3_0_J4_1" />
    </person>
    <person id="ped_16" depart="111.34">
        <walk edges="J1_0_J1_1 J1_2_J1_1 J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_17" depart="118.24">
        <walk edges="J1_1_J1_2 J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="ped_18" depart="125.14">
        <walk edges="J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_19" depart="132.03">
        <walk edges="J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </person>
    <person id="ped_20" depart="138.93">
        <walk edges="J2_0_J1_0 J2_1_J2_0.L J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J3_2_J3_3 J4_3_J3_3" />
    </person>
    <person id="ped_21" depart="145.83">
        <walk edges="J1_0_J0_1 J1_0_J1_1 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J3_3_J3_2 J3_4_J3_3" />
    </person>
    <person id="ped_22" depart="152.72">
        <walk edges="J0_3_J0_2.L J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_E_RB_N J3_2_RB_E" />
    </person>
    <person id="ped_23" depart="159.62">
        <walk edges="J3_3_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="ped_24" depart="166.52">
        <walk edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N J2_3_RB_N" />
    </person>
    <person id="ped_25" depart="173.41">
        <walk edges="J0_2_J1_2.L J1_2_RB_W RB_N_RB_W RB_E_RB_N J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_26" depart="180.31">
        <walk edges="J2_3_RB_N J3_3_J2_3" />
    </person>
    <person id="ped_27" depart="187.21">
        <walk edges="J0_1_J1_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J0_3_J1_4 J1_4_J2_4" />
    </person>
    <person id="ped_28" depart="194.10">
        <walk edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_29" depart="201.00">
        <walk edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E J3_2_RB_E J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_30" depart="207.90">
        <walk edges="J4_3_J3_4 J3_3_J4_3 J3_2_J3_3 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_31" depart="214.79">
        <walk edges="J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_32" depart="221.69">
        <walk edges="J1_1_J1_2 J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_4_J3_3" />
    </person>
    <person id="ped_33" depart="228.59">
        <walk edges="J1_3_J1_4 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0" />
    </person>
    <person id="ped_34" depart="235.48">
        <walk edges="J3_4_J3_3 J2_4_J3_4 J1_4_J2_4" />
    </person>
    <person id="ped_35" depart="242.38">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_36" depart="249.28">
        <walk edges="J3_0_J4_1 J3_1_J3_0 J2_1_J3_1 J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_37" depart="256.17">
        <walk edges="J0_3_J1_3 J0_3_J1_4 J2_4_J1_4" />
    </person>
    <person id="ped_38" depart="263.07">
        <walk edges="J2_0_J1_0 J3_0_J2_0 J4_1_J3_0 J4_1_J4_2" />
    </person>
    <person id="ped_39" depart="269.97">
        <walk edges="J2_3_RB_N J2_3_J3_3 J3_3_J3_2" />
    </person>
    <person id="ped_40" depart="276.86">
        <walk edges="RB_W_J1_2 RB_W_J1_2.L J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_41" depart="283.76">
        <walk edges="J2_0_J2_1.L J2_1_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_42" depart="290.66">
        <walk edges="J3_4_J2_4 J3_4_J2_4.L J1_4_J2_4" />
    </person>
    <person id="ped_43" depart="297.55">
        <walk edges="RB_S_J2_1 RB_W_RB_S J1_2_RB_W J0_2_J1_2.L J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_44" depart="304.45">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_45" depart="311.34">
        <walk edges="J4_3_J3_3 J3_2_J3_3 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_46" depart="318.24">
        <walk edges="RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J3_4_J2_4.L" />
    </person>
    <person id="ped_47" depart="325.14">
        <walk edges="RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_1_J3_1 J3_1_J3_0 J3_0_J4_1" />
    </person>
    <person id="ped_48" depart="332.03">
        <walk edges="J1_1_J0_1 J2_1_J1_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_49" depart="338.93">
        <walk edges="J2_1_J3_1 J2_1_RB_S RB_W_RB_S J1_2_RB_W J0_2_J1_2.L J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_50" depart="345.83">
        <walk edges="J3_1_J3_0 J3_2_J3_1 J3_3_J3_2 J2_3_J3_3" />
    </person>
    <person id="ped_51" depart="352.72">
        <walk edges="J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_52" depart="359.62">
        <walk edges="J0_3_J1_4 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </person>
    <person id="ped_53" depart="366.52">
        <walk edges="J2_1_RB_S J2_1_J1_1 J1_0_J1_1 J1_0_J0_1" />
    </person>
    <person id="ped_54" depart="373.41">
        <walk edges="J2_1_J3_1 J2_1_RB_S RB_S_RB_E J3_2_RB_E J3_2_J3_3 J3_3_J3_4" />
    </person>
    <person id="ped_55" depart="380.31">
        <walk edges="J3_3_J3_2 J3_3_J2_3 J2_3_J2_4" />
    </person>
    <person id="ped_56" depart="387.21">
        <walk edges="J1_2_J0_2 J1_1_J1_2" />
    </person>
    <person id="ped_57" depart="394.10">
        <walk edges="J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2 J0_3_J1_3" />
    </person>
    <person id="ped_58" depart="401.00">
        <walk edges="J3_1_J3_0 J3_0_J2_0 J1_0_J2_0.L J1_0_J2_0 J0_1_J1_0" />
    </person>
    <person id="ped_59" depart="407.90">
        <walk edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_60" depart="414.79">
        <walk edges="J3_3_J3_2 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J1_1_J1_2" />
    </person>
    <person id="ped_61" depart="421.69">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_62" depart="428.59">
        <walk edges="J3_4_J2_4 J3_4_J3_3 J3_3_J3_2 J3_2_J3_1" />
    </person>
    <person id="ped_63" depart="435.48">
        <walk edges="J0_1_J0_2 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_64" depart="442.38">
        <walk edges="J1_2_J0_2 J1_3_J1_2 J1_3_J1_4" />
    </person>
    <person id="ped_65" depart="449.28">
        <walk edges="J2_4_J3_4 J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_66" depart="456.17">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </person>
    <person id="ped_67" depart="463.07">
        <walk edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </person>
    <person id="ped_68" depart="469.97">
        <walk edges="J3_1_J4_1 J2_1_J3_1 RB_S_J2_1.L RB_S_J2_1" />
    </person>
    <person id="ped_69" depart="476.86">
        <walk edges="J3_4_J4_3 J2_4_J3_4 J1_4_J2_4 J1_3_J1_4" />
    </person>
    <person id="ped_70" depart="483.76">
        <walk edges="J4_2_J3_2.L J3_2_RB_E RB_S_RB_E RB_W_RB_S J1_2_RB_W J1_1_J1_2" />
    </person>
    <person id="ped_71" depart="490.66">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L RB_S_J2_1.L RB_S_J2_1" />
    </person>
    <person id="ped_72" depart="497.55">
        <walk edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N J2_3_RB_N J1_3_J2_3" />
    </person>
    <person id="ped_73" depart="504.45">
        <walk edges="J1_3_J1_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_74" depart="511.34">
        <walk edges="RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_75" depart="518.24">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W J1_2_RB_W" />
    </person>
    <person id="ped_76" depart="525.14">
        <walk edges="J0_2_J1_2.L J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_77" depart="532.03">
        <walk edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_78" depart="538.93">
        <walk edges="J0_3_J1_4 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_E_RB_N J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_1_J4_2.L" />
    </person>
    <person id="ped_79" depart="545.83">
        <walk edges="J4_1_J3_1 J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N" />
    </person>
    <person id="ped_80" depart="552.72">
        <walk edges="J1_3_J0_3 J1_4_J1_3 J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J4_3_J3_4" />
    </person>
    <person id="ped_81" depart="559.62">
        <walk edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1 J4_1_J3_0" />
    </person>
    <person id="ped_82" depart="566.52">
        <walk edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W J1_2_RB_W J1_2_J1_1" />
    </person>
    <person id="ped_83" depart="573.41">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_84" depart="580.31">
        <walk edges="J3_4_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_0" />
    </person>
    <person id="ped_85" depart="587.21">
        <walk edges="J2_0_J3_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E J3_2_RB_E J3_2_J3_3" />
    </person>
    <person id="ped_86" depart="594.10">
        <walk edges="J3_4_J4_3 J3_4_J3_3 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </person>
    <person id="ped_87" depart="601.00">
        <walk edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J4_1_J3_1 J4_1_J3_0" />
    </person>
    <person id="ped_88" depart="607.90">
        <walk edges="J1_0_J1_1 J2_0_J1_0 J3_0_J2_0 J3_1_J3_0" />
    </person>
    <person id="ped_89" depart="614.79">
        <walk edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_90" depart="621.69">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_2_J4_3" />
    </person>
    <person id="ped_91" depart="628.59">
        <walk edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L RB_E_J3_2.L" />
    </person>
    <person id="ped_92" depart="635.48">
        <walk edges="J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S J2_1_RB_S J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_93" depart="642.38">
        <walk edges="J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </person>
    <person id="ped_94" depart="649.28">
        <walk edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_95" depart="656.17">
        <walk edges="J3_2_J3_3 J3_2_RB_E RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_96" depart="663.07">
        <walk edges="J3_3_J3_4 J3_2_J3_3 J3_2_J3_1 J3_1_J2_1" />
    </person>
    <person id="ped_97" depart="669.97">
        <walk edges="J2_0_J1_0 J1_0_J0_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_4_J0_3" />
    </person>
    <person id="ped_98" depart="676.86">
        <walk edges="J2_4_J1_4 J0_3_J1_4" />
    </person>
    <person id="ped_99" depart="683.76">
        <walk edges="J3_3_J3_4 J2_4_J3_4 J1_4_J2_4" />
    </person>
    <person id="ped_100" depart="690.66">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3" />
    </person>
    <person id="ped_101" depart="697.55">
        <walk edges="J3_4_J4_3 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4 J1_4_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_102" depart="704.45">
        <walk edges="J1_2_J0_2 J1_3_J1_2" />
    </person>
    <person id="ped_103" depart="711.34">
        <walk edges="J1_1_J0_1 J1_2_J1_1 J1_2_RB_W RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J3_4_J2_4.L J3_4_J2_4" />
    </person>
    <person id="ped_104" depart="718.24">
        <walk edges="J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_105" depart="725.14">
        <walk edges="J2_4_J3_4 J3_3_J3_4 J3_3_J4_3" />
    </person>
    <person id="ped_106" depart="732.03">
        <walk edges="J4_1_J4_2.L J4_1_J4_2 J4_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_107" depart="738.93">
        <walk edges="J1_4_J0_3 J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_3_J3_4 J4_3_J3_3" />
    </person>
    <person id="ped_108" depart="745.83">
        <walk edges="J3_3_J4_3 J3_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_109" depart="752.72">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N RB_N_J2_3" />
    </person>
    <person id="ped_110" depart="759.62">
        <walk edges="RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </person>
    <person id="ped_111" depart="766.52">
        <walk edges="J1_0_J0_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_4_J0_3" />
    </person>
    <person id="ped_112" depart="773.41">
        <walk edges="J3_4_J3_3 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_113" depart="780.31">
        <walk edges="J4_3_J3_4 J4_2_J4_3 J4_1_J4_2.L J4_1_J4_2 J3_0_J4_1" />
    </person>
    <person id="ped_114" depart="787.21">
        <walk edges="J3_1_J3_2 J2_1_J3_1 J2_1_J2_0" />
    </person>
    <person id="ped_115" depart="794.10">
        <walk edges="RB_N_J2_3 RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_116" depart="801.00">
        <walk edges="J4_3_J3_4 J3_3_J4_3 J3_2_J3_3 RB_E_J3_2.L" />
    </person>
    <person id="ped_117" depart="807.90">
        <walk edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2" />
    </person>
    <person id="ped_118" depart="814.79">
        <walk edges="J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_119" depart="821.69">
        <walk edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_120" depart="828.59">
        <walk edges="J1_3_J2_3 J2_3_RB_N RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </person>
    <person id="ped_121" depart="835.48">
        <walk edges="J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J1_2_J1_1 J1_1_J0_1 J1_0_J0_1" />
    </person>
    <person id="ped_122" depart="842.38">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J2_3_J3_3" />
    </person>
    <person id="ped_123" depart="849.28">
        <walk edges="RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_124" depart="856.17">
        <walk edges="RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_125" depart="863.07">
        <walk edges="J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_126" depart="869.97">
        <walk edges="J3_4_J3_3 J3_4_J4_3 J4_2_J4_3 J4_1_J4_2.L" />
    </person>
    <person id="ped_127" depart="876.86">
        <walk edges="J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J1_4_J2_4 J0_3_J1_4" />
    </person>
    <person id="ped_128" depart="883.76">
        <walk edges="J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J0_1_J1_0 J0_2_J0_1" />
    </person>
    <person id="ped_129" depart="890.66">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="ped_130" depart="897.55">
        <walk edges="J1_4_J2_4 J2_3_J2_4.L J2_3_J2_4 J3_3_J2_3" />
    </person>
    <person id="ped_131" depart="904.45">
        <walk edges="J3_1_J3_2 J2_1_J3_1 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_132" depart="911.34">
        <walk edges="J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_133" depart="918.24">
        <walk edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </person>
    <person id="ped_134" depart="925.14">
        <walk edges="J1_0_J0_1 J1_0_J1_1 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1" />
    </person>
    <person id="ped_135" depart="932.03">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_1_J3_1 J3_1_J4_1" />
    </person>
    <person id="ped_136" depart="938.93">
        <walk edges="RB_S_J2_1 RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2 J0_3_J1_3" />
    </person>
    <person id="ped_137" depart="945.83">
        <walk edges="J3_1_J2_1 J3_2_J3_1 J3_2_J3_3" />
    </person>
    <person id="ped_138" depart="952.72">
        <walk edges="RB_W_J1_2 RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </person>
    <person id="ped_139" depart="959.62">
        <walk edges="RB_N_J2_3.L J2_3_J3_3 J3_2_J3_3" />
    </person>
    <person id="ped_140" depart="966.52">
        <walk edges="J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L" />
    </person>
    <person id="ped_141" depart="973.41">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_142" depart="980.31">
        <walk edges="J1_4_J2_4 J1_3_J1_4 J1_2_J1_3 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_143" depart="987.21">
        <walk edges="J4_1_J4_2 J3_1_J4_1 J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_144" depart="994.10">
        <walk edges="J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1 J0_2_J0_1" />
    </person>
    <person id="ped_145" depart="1001.00">
        <walk edges="J1_0_J1_1 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J3_3_J3_2" />
    </person>
    <person id="ped_146" depart="1007.90">
        <walk edges="J4_3_J3_4 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_147" depart="1014.79">
        <walk edges="J0_1_J1_1 J0_1_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_148" depart="1021.69">
        <walk edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_149" depart="1028.59">
        <walk edges="J3_2_J3_1 J4_1_J3_1 J4_1_J3_0" />
    </person>
    <person id="ped_150" depart="1035.48">
        <walk edges="J3_0_J4_1 J3_1_J3_0 J2_1_J3_1 J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </person>
    <person id="ped_151" depart="1042.38">
        <walk edges="J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_152" depart="1049.28">
        <walk edges="J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E J2_1_RB_S" />
    </person>
    <person id="ped_153" depart="1056.17">
        <walk edges="J3_1_J4_1 J3_1_J3_2 J3_2_J3_3 J2_3_J3_3" />
    </person>
    <person id="ped_154" depart="1063.07">
        <walk edges="J3_2_J3_3 J3_2_RB_E RB_E_RB_N J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J1_4_J2_4" />
    </person>
    <person id="ped_155" depart="1069.97">
        <walk edges="J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_156" depart="1076.86">
        <walk edges="J2_0_J1_0 J2_0_J2_1 J2_0_J2_1.L J3_1_J2_1" />
    </person>
    <person id="ped_157" depart="1083.76">
        <walk edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </person>
    <person id="ped_158" depart="1090.66">
        <walk edges="J3_3_J3_2 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_159" depart="1097.55">
        <walk edges="J1_0_J1_1 J2_0_J1_0 J3_0_J2_0 J4_1_J3_0 J4_1_J4_2 J4_1_J4_2.L" />
    </person>
    <person id="ped_160" depart="1104.45">
        <walk edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J4_1_J3_0" />
    </person>
    <person id="ped_161" depart="1111.34">
        <walk edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_162" depart="1118.24">
        <walk edges="J3_1_J4_1 J2_1_J3_1 J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </person>
    <person id="ped_163" depart="1125.14">
        <walk edges="J4_3_J3_3 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J1_1_J1_2" />
    </person>
    <person id="ped_164" depart="1132.03">
        <walk edges="J0_3_J1_4 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1" />
    </person>
    <person id="ped_165" depart="1138.93">
        <walk edges="J3_3_J3_4 J3_2_J3_3 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_166" depart="1145.83">
        <walk edges="J1_3_J2_3 J1_2_J1_3 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_167" depart="1152.72">
        <walk edges="J3_0_J3_1 J3_2_J3_1" />
    </person>
    <person id="ped_168" depart="1159.62">
        <walk edges="J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_1_J4_2" />
    </person>
    <person id="ped_169" depart="1166.52">
        <walk edges="J1_4_J0_3 J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J3_4_J4_3 J4_3_J4_2 J4_2_J4_1" />
    </person>
    <person id="ped_170" depart="1173.41">
        <walk edges="J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E RB_E_J3_2" />
    </person>
    <person id="ped_171" depart="1180.31">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L RB_W_J1_2.L RB_W_J1_2" />
    </person>
    <person id="ped_172" depart="1187.21">
        <walk edges="J0_3_J0_2.L J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W J2_3_RB_N" />
    </person>
    <person id="ped_173" depart="1194.10">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2" />
    </person>
    <person id="ped_174" depart="1201.00">
        <walk edges="J3_3_J3_4 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2" />
    </person>
    <person id="ped_175" depart="1207.90">
        <walk edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_176" depart="1214.79">
        <walk edges="J3_3_J3_2 J2_3_J3_3 RB_N_J2_3.L" />
    </person>
    <person id="ped_177" depart="1221.69">
        <walk edges="J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J1_4_J2_4" />
    </person>
    <person id="ped_178" depart="1228.59">
        <walk edges="J3_1_J2_1 J3_2_J3_1 J3_2_J3_3" />
    </person>
    <person id="ped_179" depart="1235.48">
        <walk edges="J1_2_J1_3 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_180" depart="1242.38">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_181" depart="1249.28">
        <walk edges="J3_3_J2_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_182" depart="1256.17">
        <walk edges="J2_0_J3_0 J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E J3_2_RB_E" />
    </person>
    <person id="ped_183" depart="1263.07">
        <walk edges="J1_2_RB_W J1_2_J1_3 J1_3_J1_4 J2_4_J1_4" />
    </person>
    <person id="ped_184" depart="1269.97">
        <walk edges="J3_1_J3_0 J2_1_J3_1 J2_1_J1_1" />
    </person>
    <person id="ped_185" depart="1276.86">
        <walk edges="J1_1_J2_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E" />
    </person>
    <person id="ped_186" depart="1283.76">
        <walk edges="J3_3_J2_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_187" depart="1290.66">
        <walk edges="J4_1_J4_2 J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </person>
    <person id="ped_188" depart="1297.55">
        <walk edges="J4_2_J4_3 J3_4_J4_3" />
    </person>
    <person id="ped_189" depart="1304.45">
        <walk edges="J2_3_J3_3 J3_3_J3_2" />
    </person>
    <person id="ped_190" depart="1311.34">
        <walk edges="J1_3_J2_3 J2_3_J3_3 J3_2_J3_3" />
    </person>
    <person id="ped_191" depart="1318.24">
        <walk edges="J2_3_RB_N J2_3_J3_3 J4_3_J3_3" />
    </person>
    <person id="ped_192" depart="1325.14">
        <walk edges="J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_193" depart="1332.03">
        <walk edges="J4_2_J4_3 J3_2_J4_2.L J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_194" depart="1338.93">
        <walk edges="J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_195" depart="1345.83">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="ped_196" depart="1352.72">
        <walk edges="J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3 J3_3_J3_4" />
    </person>
    <person id="ped_197" depart="1359.62">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2" />
    </person>
    <person id="ped_198" depart="1366.52">
        <walk edges="J3_2_RB_E J3_2_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_199" depart="1373.41">
        <walk edges="J1_2_RB_W RB_W_RB_S J2_1_RB_S" />
    </person>
    <person id="ped_200" depart="1380.31">
        <walk edges="RB_W_J1_2.L J1_1_J1_2 J1_0_J1_1" />
    </person>
    <person id="ped_201" depart="1387.21">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J3_1_J2_1" />
    </person>
    <person id="ped_202" depart="1394.10">
        <walk edges="J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J3_3_J3_2 J3_4_J3_3" />
    </person>
    <person id="ped_203" depart="1401.00">
        <walk edges="J0_3_J1_4 J0_3_J1_3 J1_3_J1_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_0_J2_1.L" />
    </person>
    <person id="ped_204" depart="1407.90">
        <walk edges="J2_1_RB_S J3_1_J2_1" />
    </person>
    <person id="ped_205" depart="1414.79">
        <walk edges="J4_3_J3_3 J3_2_J3_3 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_206" depart="1421.69">
        <walk edges="J1_1_J1_2 J1_2_RB_W RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J3_4_J2_4.L" />
    </person>
    <person id="ped_207" depart="1428.59">
        <walk edges="RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_208" depart="1435.48">
        <walk edges="J2_3_RB_N RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_209" depart="1442.38">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_1_J4_2.L J4_1_J4_2 J3_0_J4_1" />
    </person>
    <person id="ped_210" depart="1449.28">
        <walk edges="J3_1_J3_0 J2_1_J3_1 J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2 J1_4_J1_3 J0_3_J1_4" />
    </person>
    <person id="ped_211" depart="1456.17">
        <walk edges="RB_W_J1_2.L J1_3_J1_2 J1_3_J0_3" />
    </person>
    <person id="ped_212" depart="1463.07">
        <walk edges="J2_4_J3_4 J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J1_1_J1_2" />
    </person>
    <person id="ped_213" depart="1469.97">
        <walk edges="J3_1_J4_1 J2_1_J3_1 J2_1_RB_S RB_W_RB_S J1_2_RB_W J0_2_J1_2.L" />
    </person>
    <person id="ped_214" depart="1476.86">
        <walk edges="J1_4_J1_3 J1_3_J1_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_0_J2_1.L" />
    </person>
    <person id="ped_215" depart="1483.76">
        <walk edges="J1_3_J2_3 J2_3_J2_4 J2_3_J2_4.L" />
    </person>
    <person id="ped_216" depart="1490.66">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </person>
    <person id="ped_217" depart="1497.55">
        <walk edges="RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="ped_218" depart="1504.45">
        <walk edges="J2_4_J2_3.L J2_3_RB_N RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_219" depart="1511.34">
        <walk edges="J3_2_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </person>
    <person id="ped_220" depart="1518.24">
        <walk edges="J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </person>
    <person id="ped_221" depart="1525.14">
        <walk edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </person>
    <person id="ped_222" depart="1532.03">
        <walk edges="J4_1_J3_1 J4_1_J3_0 J2_0_J3_0 J1_0_J2_0.L" />
    </person>
    <person id="ped_223" depart="1538.93">
        <walk edges="J0_3_J1_4 J0_3_J1_3 J1_3_J2_3 J2_3_RB_N RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L" />
    </person>
    <person id="ped_224" depart="1545.83">
        <walk edges="J2_3_RB_N J3_3_J2_3" />
    </person>
    <person id="ped_225" depart="1552.72">
        <walk edges="RB_E_J3_2 RB_E_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_226" depart="1559.62">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="ped_227" depart="1566.52">
        <walk edges="J3_1_J3_2 J3_1_J2_1 J2_1_RB_S" />
    </person>
    <person id="ped_228" depart="1573.41">
        <walk edges="J4_1_J3_0 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3 J4_3_J3_4" />
    </person>
    <person id="ped_229" depart="1580.31">
        <walk edges="J2_0_J1_0 J2_1_J2_0.L J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_230" depart="1587.21">
        <walk edges="J3_2_J4_2.L J3_2_J4_2 J3_1_J3_2 J3_1_J3_0" />
    </person>
    <person id="ped_231" depart="1594.10">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J2_3_RB_N RB_E_RB_N RB_E_J3_2" />
    </person>
    <person id="ped_232" depart="1601.00">
        <walk edges="J2_4_J3_4 J3_4_J3_3 J3_3_J3_2" />
    </person>
    <person id="ped_233" depart="1607.90">
        <walk edges="J3_2_RB_E J3_2_J3_1 J2_1_J3_1" />
    </person>
    <person id="ped_234" depart="1614.79">
        <walk edges="J3_3_J2_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_235" depart="1621.69">
        <walk edges="J2_4_J3_4 J3_3_J3_4 J3_2_J3_3" />
    </person>
    <person id="ped_236" depart="1628.59">
        <walk edges="J3_1_J4_1 J2_1_J3_1 J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_237" depart="1635.48">
        <walk edges="J1_1_J0_1 J0_1_J0_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_238" depart="1642.38">
        <walk edges="J0_3_J1_4 J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_239" depart="1649.28">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_240" depart="1656.17">
        <walk edges="J3_3_J3_2 J3_2_J3_1 J2_1_J3_1" />
    </person>
    <person id="ped_241" depart="1663.07">
        <walk edges="J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_242" depart="1669.97">
        <walk edges="J2_4_J1_4 J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_243" depart="1676.86">
        <walk edges="J3_0_J4_1 J3_1_J3_0 J2_1_J3_1 J2_1_RB_S" />
    </person>
    <person id="ped_244" depart="1683.76">
        <walk edges="J2_0_J2_1 J2_0_J1_0 J1_0_J0_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_4_J0_3" />
    </person>
    <person id="ped_245" depart="1690.66">
        <walk edges="J0_3_J1_3 J1_3_J1_2 J1_1_J1_2" />
    </person>
    <person id="ped_246" depart="1697.55">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J3_0_J2_0" />
    </person>
    <person id="ped_247" depart="1704.45">
        <walk edges="J0_3_J0_2.L J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_E_RB_N J3_2_RB_E J4_2_J3_2.L" />
    </person>
    <person id="ped_248" depart="1711.34">
        <walk edges="J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2 J1_4_J1_3" />
    </person>
    <person id="ped_249" depart="1718.24">
        <walk edges="J2_4_J1_4 J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N J3_2_RB_E" />
    </person>
    <person id="ped_250" depart="1725.14">
        <walk edges="J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </person>
    <person id="ped_251" depart="1732.03">
        <walk edges="J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J1_0_J0_1" />
    </person>
    <person id="ped_252" depart="1738.93">
        <walk edges="J0_2_J1_2.L J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_253" depart="1745.83">
        <walk edges="J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2 J1_3_J0_3" />
    </person>
    <person id="ped_254" depart="1752.72">
        <walk edges="J3_0_J2_0 J3_0_J3_1 J3_1_J3_2 J3_2_J4_2" />
    </person>
    <person id="ped_255" depart="1759.62">
        <walk edges="RB_E_J3_2 RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_256" depart="1766.52">
        <walk edges="RB_S_J2_1 RB_W_RB_S J1_2_RB_W J0_2_J1_2.L J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_257" depart="1773.41">
        <walk edges="J4_3_J3_4 J3_3_J4_3 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2" />
    </person>
    <person id="ped_258" depart="1780.31">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J4_1_J3_1" />
    </person>
    <person id="ped_259" depart="1787.21">
        <walk edges="J2_3_RB_N RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J3_0_J2_0" />
    </person>
    <person id="ped_260" depart="1794.10">
        <walk edges="J4_2_J4_1 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_J2_3" />
    </person>
    <person id="ped_261" depart="1801.00">
        <walk edges="J1_3_J1_4 J1_3_J1_2 J1_2_J0_2" />
    </person>
    <person id="ped_262" depart="1807.90">
        <walk edges="RB_E_J3_2 RB_S_RB_E J2_1_RB_S J3_1_J2_1" />
    </person>
    <person id="ped_263" depart="1814.79">
        <walk edges="J4_3_J4_2 J3_3_J4_3 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_264" depart="1821.69">
        <walk edges="J4_2_J3_2.L J3_2_RB_E RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L" />
    </person>
    <person id="ped_265" depart="1828.59">
        <walk edges="J1_0_J1_1 J1_2_J1_1 J1_3_J1_2" />
    </person>
    <person id="ped_266" depart="1835.48">
        <walk edges="RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0 J2_0_J3_0" />
    </person>
    <person id="ped_267" depart="1842.38">
        <walk edges="J2_1_J3_1 J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_268" depart="1849.28">
        <walk edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S J2_1_RB_S J2_1_J3_1" />
    </person>
    <person id="ped_269" depart="1856.17">
        <walk edges="J2_3_J3_3 J2_3_J1_3 J1_4_J1_3" />
    </person>
    <person id="ped_270" depart="1863.07">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_271" depart="1869.97">
        <walk edges="J3_0_J3_1 J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J0_1_J1_0 J0_2_J0_1 J0_3_J0_2.L" />
    </person>
    <person id="ped_272" depart="1876.86">
        <walk edges="J3_2_J3_3 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_273" depart="1883.76">
        <walk edges="J3_3_J3_4 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L" />
    </person>
    <person id="ped_274" depart="1890.66">
        <walk edges="J3_3_J2_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </person>
    <person id="ped_275" depart="1897.55">
        <walk edges="J2_4_J2_3.L RB_N_J2_3.L RB_N_J2_3" />
    </person>
    <person id="ped_276" depart="1904.45">
        <walk edges="J0_2_J0_3 J0_2_J0_1 J0_1_J1_0" />
    </person>
    <person id="ped_277" depart="1911.34">
        <walk edges="J3_3_J3_4 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_278" depart="1918.24">
        <walk edges="J1_0_J1_1 J2_0_J1_0 J3_0_J2_0 J4_1_J3_0 J4_1_J4_2" />
    </person>
    <person id="ped_279" depart="1925.14">
        <walk edges="J2_0_J1_0 J2_1_J2_0.L J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J3_2_J3_3 J4_3_J3_3" />
    </person>
    <person id="ped_280" depart="1932.03">
        <walk edges="J4_1_J3_1 J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2" />
    </person>
    <person id="ped_281" depart="1938.93">
        <walk edges="J2_0_J1_0 J1_0_J0_1 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_282" depart="1945.83">
        <walk edges="RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </person>
    <person id="ped_283" depart="1952.72">
        <walk edges="RB_E_J3_2 RB_E_RB_N J2_3_RB_N" />
    </person>
    <person id="ped_284" depart="1959.62">
        <walk edges="J1_3_J0_3 J1_3_J1_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_1_J3_1 J3_1_J4_1" />
    </person>
    <person id="ped_285" depart="1966.52">
        <walk edges="J2_1_J2_0 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_286" depart="1973.41">
        <walk edges="J0_3_J1_3 J1_3_J1_2 J1_2_J1_1 J2_1_J1_1" />
    </person>
    <person id="ped_287" depart="1980.31">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_RB_W" />
    </person>
    <person id="ped_288" depart="1987.21">
        <walk edges="J4_3_J3_3 J3_4_J4_3 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4" />
    </person>
    <person id="ped_289" depart="1994.10">
        <walk edges="J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L" />
    </person>
    <person id="ped_290" depart="2001.00">
        <walk edges="J3_1_J3_2 J3_1_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_291" depart="2007.90">
        <walk edges="J4_1_J3_0 J3_1_J4_1 J2_1_J3_1 J2_1_RB_S RB_W_RB_S RB_W_J1_2" />
    </person>
    <person id="ped_292" depart="2014.79">
        <walk edges="J3_1_J4_1 J2_1_J3_1 J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_293" depart="2021.69">
        <walk edges="J0_1_J1_0 J1_1_J0_1 J1_2_J1_1 J1_2_RB_W" />
    </person>
    <person id="ped_294" depart="2028.59">
        <walk edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_295" depart="2035.48">
        <walk edges="J1_3_J1_2 J1_2_J1_1 J1_0_J1_1" />
    </person>
    <person id="ped_296" depart="2042.38">
        <walk edges="J4_3_J3_4 J4_2_J4_3 J4_2_J4_1 J4_1_J3_1 J3_1_J2_1" />
    </person>
    <person id="ped_297" depart="2049.28">
        <walk edges="J0_1_J1_1 J1_2_J1_1 J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_298" depart="2056.17">
        <walk edges="J1_0_J0_1 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J1_3_J0_3" />
    </person>
    <person id="ped_299" depart="2063.07">
        <walk edges="J3_3_J3_4 J3_2_J3_3 J3_2_J4_2" />
    </person>
    <person id="ped_300" depart="2069.97">
        <walk edges="J1_4_J2_4 J1_3_J1_4 J1_2_J1_3 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_301" depart="2076.86">
        <walk edges="J1_3_J1_4 J1_4_J2_4 J3_4_J2_4.L J3_4_J2_4 J4_3_J3_4" />
    </person>
    <person id="ped_302" depart="2083.76">
        <walk edges="J1_0_J0_1 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J2_3_J1_3" />
    </person>
    <person id="ped_303" depart="2090.66">
        <walk edges="RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_304" depart="2097.55">
        <walk edges="J3_4_J2_4.L J3_4_J2_4 J3_3_J3_4 J4_3_J3_3" />
    </person>
    <person id="ped_305" depart="2104.45">
        <walk edges="J3_1_J4_1 J3_1_J3_2 J3_2_J3_3 J3_3_J3_4 J2_4_J3_4" />
    </person>
    <person id="ped_306" depart="2111.34">
        <walk edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_307" depart="2118.24">
        <walk edges="RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J3_4_J2_4.L" />
    </person>
    <person id="ped_308" depart="2125.14">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_309" depart="2132.03">
        <walk edges="J4_3_J3_3 J3_4_J4_3 J2_4_J3_4 J1_4_J2_4 J0_3_J1_4" />
    </person>
    <person id="ped_310" depart="2138.93">
        <walk edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </person>
    <person id="ped_311" depart="2145.83">
        <walk edges="J3_3_J2_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2" />
    </person>
    <person id="ped_312" depart="2152.72">
        <walk edges="RB_S_J2_1 RB_S_J2_1.L J2_1_J3_1 J3_1_J4_1" />
    </person>
    <person id="ped_313" depart="2159.62">
        <walk edges="J3_3_J2_3 J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_314" depart="2166.52">
        <walk edges="J1_0_J0_1 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </person>
    <person id="ped_315" depart="2173.41">
        <walk edges="J0_2_J0_3 J1_3_J0_3 J1_4_J1_3" />
    </person>
    <person id="ped_316" depart="2180.31">
        <walk edges="J1_4_J1_3 J2_3_J1_3 J2_3_RB_N RB_E_RB_N RB_E_J3_2" />
    </person>
    <person id="ped_317" depart="2187.21">
        <walk edges="J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_0_J2_1.L" />
    </person>
    <person id="ped_318" depart="2194.10">
        <walk edges="J3_0_J2_0 J2_0_J2_1 J2_0_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_319" depart="2201.00">
        <walk edges="J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_320" depart="2207.90">
        <walk edges="J3_3_J3_4 J3_2_J3_3 J4_2_J3_2.L J4_2_J3_2 J4_2_J4_1 J4_1_J3_0" />
    </person>
    <person id="ped_321" depart="2214.79">
        <walk edges="J3_0_J4_1 J4_1_J4_2 J4_1_J4_2.L J4_2_J4_3" />
    </person>
    <person id="ped_322" depart="2221.69">
        <walk edges="J2_3_J3_3 J2_3_J2_4 J2_3_J2_4.L J3_4_J2_4.L J3_4_J2_4" />
    </person>
    <person id="ped_323" depart="2228.59">
        <walk edges="J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </person>
    <person id="ped_324" depart="2235.48">
        <walk edges="J1_4_J0_3 J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J4_3_J3_4" />
    </person>
    <person id="ped_325" depart="2242.38">
        <walk edges="J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L" />
    </person>
    <person id="ped_326" depart="2249.28">
        <walk edges="J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="ped_327" depart="2256.17">
        <walk edges="J4_2_J3_2 J4_2_J4_1 J4_1_J3_1" />
    </person>
    <person id="ped_328" depart="2263.07">
        <walk edges="J3_2_J4_2 J3_1_J3_2 J4_1_J3_1" />
    </person>
    <person id="ped_329" depart="2269.97">
        <walk edges="J3_0_J2_0 J2_0_J3_0" />
    </person>
    <person id="ped_330" depart="2276.86">
        <walk edges="J1_3_J2_3 J1_2_J1_3 J1_2_RB_W" />
    </person>
    <person id="ped_331" depart="2283.76">
        <walk edges="J1_4_J1_3 J2_3_J1_3 J2_3_RB_N" />
    </person>
    <person id="ped_332" depart="2290.66">
        <walk edges="J4_2_J4_1 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_333" depart="2297.55">
        <walk edges="J2_0_J3_0 J2_1_J2_0.L J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </person>
    <person id="ped_334" depart="2304.45">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_335" depart="2311.34">
        <walk edges="J3_1_J3_2 J4_1_J3_1 J4_2_J4_1" />
    </person>
    <person id="ped_336" depart="2318.24">
        <walk edges="RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </person>
    <person id="ped_337" depart="2325.14">
        <walk edges="J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E J3_2_RB_E J3_2_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_338" depart="2332.03">
        <walk edges="J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W J1_2_RB_W J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_339" depart="2338.93">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_340" depart="2345.83">
        <walk edges="J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </person>
    <person id="ped_341" depart="2352.72">
        <walk edges="J3_0_J2_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J4_3_J3_3" />
    </person>
    <person id="ped_342" depart="2359.62">
        <walk edges="J1_0_J0_1 J1_1_J1_0 J1_2_J1_1 J1_2_J1_3" />
    </person>
    <person id="ped_343" depart="2366.52">
        <walk edges="J0_2_J0_1 J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_E_RB_N J3_2_RB_E" />
    </person>
    <person id="ped_344" depart="2373.41">
        <walk edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_345" depart="2380.31">
        <walk edges="J3_1_J3_0 J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </person>
    <person id="ped_346" depart="2387.21">
        <walk edges="J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </person>
    <person id="ped_347" depart="2394.10">
        <walk edges="J0_3_J1_4 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </person>
    <person id="ped_348" depart="2401.00">
        <walk edges="J0_2_J0_3 J0_3_J1_3" />
    </person>
    <person id="ped_349" depart="2407.90">
        <walk edges="J1_3_J1_2 J1_3_J2_3 J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_350" depart="2414.79">
        <walk edges="J1_0_J1_1 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1" />
    </person>
    <person id="ped_351" depart="2421.69">
        <walk edges="J4_3_J3_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_352" depart="2428.59">
        <walk edges="J4_3_J3_3 J4_3_J4_2 J4_2_J4_1 J3_1_J4_1" />
    </person>
    <person id="ped_353" depart="2435.48">
        <walk edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </person>
    <person id="ped_354" depart="2442.38">
        <walk edges="RB_W_J1_2.L J1_1_J1_2 J2_1_J1_1" />
    </person>
    <person id="ped_355" depart="2449.28">
        <walk edges="J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </person>
    <person id="ped_356" depart="2456.17">
        <walk edges="J3_2_J4_2.L J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N J2_3_J1_3 J1_4_J1_3" />
    </person>
    <person id="ped_357" depart="2463.07">
        <walk edges="RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_358" depart="2469.97">
        <walk edges="J1_2_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_359" depart="2476.86">
        <walk edges="J0_2_J1_2.L J1_3_J1_2 J1_4_J1_3" />
    </person>
    <person id="ped_360" depart="2483.76">
        <walk edges="J3_4_J2_4 J3_4_J3_3 J3_3_J3_2 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </person>
    <person id="ped_361" depart="2490.66">
        <walk edges="J2_1_RB_S RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_362" depart="2497.55">
        <walk edges="J4_1_J4_2.L J4_2_J4_3 J4_3_J3_3" />
    </person>
    <person id="ped_363" depart="2504.45">
        <walk edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_364" depart="2511.34">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </person>
    <person id="ped_365" depart="2518.24">
        <walk edges="J3_2_J3_3 J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_366" depart="2525.14">
        <walk edges="J0_3_J1_3 J0_3_J1_4 J2_4_J1_4 J3_4_J2_4.L J3_4_J2_4 J4_3_J3_4" />
    </person>
    <person id="ped_367" depart="2532.03">
        <walk edges="J0_2_J1_2.L J1_2_RB_W RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_368" depart="2538.93">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_369" depart="2545.83">
        <walk edges="J2_1_J3_1 J4_1_J3_1 J4_2_J4_1" />
    </person>
    <person id="ped_370" depart="2552.72">
        <walk edges="J0_1_J1_1 J1_2_J1_1 J1_2_J1_3" />
    </person>
    <person id="ped_371" depart="2559.62">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </person>
    <person id="ped_372" depart="2566.52">
        <walk edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_W_RB_S J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_373" depart="2573.41">
        <walk edges="J4_2_J4_1 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N J2_3_RB_N J2_3_J1_3" />
    </person>
    <person id="ped_374" depart="2580.31">
        <walk edges="J1_2_J0_2 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_375" depart="2587.21">
        <walk edges="J4_2_J3_2.L J3_1_J3_2 J2_1_J3_1" />
    </person>
    <person id="ped_376" depart="2594.10">
        <walk edges="J2_4_J3_4 J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W" />
    </person>
    <person id="ped_377" depart="2601.00">
        <walk edges="J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </person>
    <person id="ped_378" depart="2607.90">
        <walk edges="J0_3_J1_4 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3" />
    </person>
    <person id="ped_379" depart="2614.79">
        <walk edges="J1_3_J2_3 J1_2_J1_3 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_380" depart="2621.69">
        <walk edges="J3_3_J3_4 J2_4_J3_4 J1_4_J2_4" />
    </person>
    <person id="ped_381" depart="2628.59">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W J1_2_RB_W J0_2_J1_2.L" />
    </person>
    <person id="ped_382" depart="2635.48">
        <walk edges="J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_3_J1_2" />
    </person>
    <person id="ped_383" depart="2642.38">
        <walk edges="J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J3_4_J2_4.L J3_4_J2_4" />
    </person>
    <person id="ped_384" depart="2649.28">
        <walk edges="J2_4_J2_3.L J2_3_RB_N RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_385" depart="2656.17">
        <walk edges="J4_1_J3_1 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_386" depart="2663.07">
        <walk edges="J0_1_J0_2 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_387" depart="2669.97">
        <walk edges="J1_1_J2_1 J1_1_J1_2 J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </person>
    <person id="ped_388" depart="2676.86">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N J1_3_J2_3" />
    </person>
    <person id="ped_389" depart="2683.76">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 J3_3_J2_3 J4_3_J3_3 J4_2_J4_3" />
    </person>
    <person id="ped_390" depart="2690.66">
        <walk edges="J2_1_RB_S RB_S_RB_E J3_2_RB_E J4_2_J3_2.L" />
    </person>
    <person id="ped_391" depart="2697.55">
        <walk edges="J1_3_J1_2 J1_2_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_392" depart="2704.45">
        <walk edges="J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_393" depart="2711.34">
        <walk edges="J3_3_J3_4 J2_4_J3_4 J1_4_J2_4 J0_3_J1_4" />
    </person>
    <person id="ped_394" depart="2718.24">
        <walk edges="J3_3_J3_4 J2_3_J3_3 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_395" depart="2725.14">
        <walk edges="J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2" />
    </person>
    <person id="ped_396" depart="2732.03">
        <walk edges="RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_3_J0_2.L" />
    </person>
    <person id="ped_397" depart="2738.93">
        <walk edges="RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N J2_3_J1_3" />
    </person>
    <person id="ped_398" depart="2745.83">
        <walk edges="J4_3_J3_3 J3_2_J3_3 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_399" depart="2752.72">
        <walk edges="J3_0_J4_1 J3_1_J3_0 J3_2_J3_1 J3_2_RB_E" />
    </person>
    <person id="ped_400" depart="2759.62">
        <walk edges="J1_3_J1_4 J1_2_J1_3 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S J2_1_RB_S J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_401" depart="2766.52">
        <walk edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_402" depart="2773.41">
        <walk edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_403" depart="2780.31">
        <walk edges="J3_4_J4_3 J3_4_J3_3 J3_3_J2_3 J2_3_J1_3" />
    </person>
    <person id="ped_404" depart="2787.21">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </person>
    <person id="ped_405" depart="2794.10">
        <walk edges="J3_2_J3_1 J3_2_J3_3 J3_3_J4_3 J4_3_J3_4" />
    </person>
    <person id="ped_406" depart="2801.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_407" depart="2807.90">
        <walk edges="J1_4_J0_3 J1_3_J1_4 J1_2_J1_3 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_408" depart="2814.79">
        <walk edges="J0_2_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_409" depart="2821.69">
        <walk edges="J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J4_3_J3_3" />
    </person>
    <person id="ped_410" depart="2828.59">
        <walk edges="J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_0_J1_1 J1_0_J0_1" />
    </person>
    <person id="ped_411" depart="2835.48">
        <walk edges="J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_0_J1_1 J1_0_J0_1" />
    </person>
    <person id="ped_412" depart="2842.38">
        <walk edges="J2_3_J2_4 J2_3_J2_4.L J3_4_J2_4.L J3_4_J2_4" />
    </person>
    <person id="ped_413" depart="2849.28">
        <walk edges="J2_0_J3_0 J2_1_J2_0.L J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J1_3_J2_3" />
    </person>
    <person id="ped_414" depart="2856.17">
        <walk edges="J0_1_J1_0 J1_1_J0_1 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E J3_2_RB_E J3_2_J3_3 J3_3_J3_4" />
    </person>
    <person id="ped_415" depart="2863.07">
        <walk edges="J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0" />
    </person>
    <person id="ped_416" depart="2869.97">
        <walk edges="J1_3_J2_3 J0_3_J1_3 J0_2_J0_3 J0_2_J0_1" />
    </person>
    <person id="ped_417" depart="2876.86">
        <walk edges="J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_1_J4_2.L J4_1_J4_2 J3_0_J4_1" />
    </person>
    <person id="ped_418" depart="2883.76">
        <walk edges="J3_1_J3_2 J3_1_J2_1 J2_1_RB_S" />
    </person>
    <person id="ped_419" depart="2890.66">
        <walk edges="RB_W_J1_2.L J1_1_J1_2 J1_0_J1_1 J1_0_J2_0" />
    </person>
    <person id="ped_420" depart="2897.55">
        <walk edges="J1_1_J1_2 J1_0_J1_1 J2_0_J1_0 J3_0_J2_0" />
    </person>
    <person id="ped_421" depart="2904.45">
        <walk edges="J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3 J1_3_J1_4" />
    </person>
    <person id="ped_422" depart="2911.34">
        <walk edges="J3_3_J3_4 J3_4_J2_4 J3_4_J2_4.L J2_4_J1_4" />
    </person>
    <person id="ped_423" depart="2918.24">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_2_J3_1 J3_2_RB_E" />
    </person>
    <person id="ped_424" depart="2925.14">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J2_4_J1_4" />
    </person>
    <person id="ped_425" depart="2932.03">
        <walk edges="RB_W_J1_2 RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J1_0_J2_0.L" />
    </person>
    <person id="ped_426" depart="2938.93">
        <walk edges="J2_3_J1_3 J2_3_RB_N RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_427" depart="2945.83">
        <walk edges="J3_4_J3_3 J2_4_J3_4 J1_4_J2_4 J0_3_J1_4 J0_3_J0_2" />
    </person>
    <person id="ped_428" depart="2952.72">
        <walk edges="J0_3_J1_4 J0_3_J1_3 J1_3_J1_2 J1_2_RB_W" />
    </person>
    <person id="ped_429" depart="2959.62">
        <walk edges="J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_430" depart="2966.52">
        <walk edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J2_0" />
    </person>
    <person id="ped_431" depart="2973.41">
        <walk edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E J3_2_RB_E" />
    </person>
    <person id="ped_432" depart="2980.31">
        <walk edges="J3_0_J3_1 J2_1_J3_1 J2_1_J1_1" />
    </person>
    <person id="ped_433" depart="2987.21">
        <walk edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </person>
    <person id="ped_434" depart="2994.10">
        <walk edges="J2_4_J1_4 J1_3_J1_4" />
    </person>
    <person id="ped_435" depart="3001.00">
        <walk edges="J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </person>
    <person id="ped_436" depart="3007.90">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_W_RB_S J1_2_RB_W" />
    </person>
    <person id="ped_437" depart="3014.79">
        <walk edges="J2_1_J3_1 J2_1_RB_S RB_S_RB_E RB_E_RB_N RB_N_J2_3" />
    </person>
    <person id="ped_438" depart="3021.69">
        <walk edges="J0_2_J0_1 J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4" />
    </person>
    <person id="ped_439" depart="3028.59">
        <walk edges="RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_440" depart="3035.48">
        <walk edges="J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1 J1_0_J1_1 J1_0_J0_1" />
    </person>
    <person id="ped_441" depart="3042.38">
        <walk edges="RB_N_J2_3.L RB_N_J2_3 RB_E_RB_N J3_2_RB_E" />
    </person>
    <person id="ped_442" depart="3049.28">
        <walk edges="RB_E_J3_2 RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L" />
    </person>
    <person id="ped_443" depart="3056.17">
        <walk edges="J0_1_J1_0 J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_4_J0_3" />
    </person>
    <person id="ped_444" depart="3063.07">
        <walk edges="J3_1_J3_2 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_2_J0_1" />
    </person>
    <person id="ped_445" depart="3069.97">
        <walk edges="RB_N_J2_3 RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_446" depart="3076.86">
        <walk edges="J3_3_J3_2 J3_2_RB_E RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </person>
    <person id="ped_447" depart="3083.76">
        <walk edges="J1_0_J0_1 J2_0_J1_0 J2_0_J2_1" />
    </person>
    <person id="ped_448" depart="3090.66">
        <walk edges="J4_1_J4_2.L J4_2_J4_3 J3_4_J4_3 J2_4_J3_4" />
    </person>
    <person id="ped_449" depart="3097.55">
        <walk edges="J0_2_J1_2 J0_1_J0_2 J1_0_J0_1 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J4_1" />
    </person>
    <person id="ped_450" depart="3104.45">
        <walk edges="J3_4_J2_4 J3_4_J2_4.L J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_N_RB_W J1_2_RB_W J1_1_J1_2 J1_0_J1_1" />
    </person>
    <person id="ped_451" depart="3111.34">
        <walk edges="RB_E_J3_2 RB_S_RB_E J2_1_RB_S J2_0_J2_1.L" />
    </person>
    <person id="ped_452" depart="3118.24">
        <walk edges="J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_E_RB_N J3_2_RB_E J3_3_J3_2" />
    </person>
    <person id="ped_453" depart="3125.14">
        <walk edges="J3_1_J2_1 J2_1_RB_S RB_W_RB_S J1_2_RB_W J0_2_J1_2.L J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2 J1_4_J0_3" />
    </person>
    <person id="ped_454" depart="3132.03">
        <walk edges="RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_455" depart="3138.93">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_2_J3_1 J3_3_J3_2 J3_4_J3_3 J3_4_J2_4" />
    </person>
    <person id="ped_456" depart="3145.83">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_457" depart="3152.72">
        <walk edges="J1_1_J2_1 RB_S_J2_1.L RB_S_J2_1 RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </person>
    <person id="ped_458" depart="3159.62">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_459" depart="3166.52">
        <walk edges="RB_E_J3_2 RB_E_J3_2.L J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_460" depart="3173.41">
        <walk edges="J0_2_J0_1 J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J3_3" />
    </person>
    <person id="ped_461" depart="3180.31">
        <walk edges="J1_0_J0_1 J2_0_J1_0 J3_0_J2_0 J3_0_J3_1" />
    </person>
    <person id="ped_462" depart="3187.21">
        <walk edges="J0_1_J1_0 J1_1_J0_1 J1_2_J1_1 J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L" />
    </person>
    <person id="ped_463" depart="3194.10">
        <walk edges="J2_1_RB_S J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_464" depart="3201.00">
        <walk edges="J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J1_3_J2_3" />
    </person>
    <person id="ped_465" depart="3207.90">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_466" depart="3214.79">
        <walk edges="RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_N_RB_W J2_3_RB_N J1_3_J2_3" />
    </person>
    <person id="ped_467" depart="3221.69">
        <walk edges="J0_2_J1_2 J0_2_J1_2.L J1_2_RB_W RB_N_RB_W RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J3_4" />
    </person>
    <person id="ped_468" depart="3228.59">
        <walk edges="J2_3_J2_4 RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0" />
    </person>
    <person id="ped_469" depart="3235.48">
        <walk edges="RB_S_J2_1 RB_S_RB_E J3_2_RB_E J4_2_J3_2.L" />
    </person>
    <person id="ped_470" depart="3242.38">
        <walk edges="J2_1_J2_0 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_471" depart="3249.28">
        <walk edges="J4_3_J3_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </person>
    <person id="ped_472" depart="3256.17">
        <walk edges="RB_E_J3_2.L RB_E_J3_2 RB_S_RB_E RB_S_J2_1 RB_S_J2_1.L J2_1_J1_1" />
    </person>
    <person id="ped_473" depart="3263.07">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_474" depart="3269.97">
        <walk edges="J2_4_J2_3 J2_4_J3_4 J3_3_J3_4 J3_3_J4_3" />
    </person>
    <person id="ped_475" depart="3276.86">
        <walk edges="J1_0_J1_1 J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1" />
    </person>
    <person id="ped_476" depart="3283.76">
        <walk edges="J2_4_J2_3.L J2_3_J1_3 J1_3_J1_2" />
    </person>
    <person id="ped_477" depart="3290.66">
        <walk edges="J3_1_J2_1 J2_1_RB_S RB_W_RB_S J1_2_RB_W J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_478" depart="3297.55">
        <walk edges="J4_1_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N J2_3_RB_N J2_4_J2_3.L" />
    </person>
    <person id="ped_479" depart="3304.45">
        <walk edges="J1_1_J1_2 J0_2_J1_2.L J0_2_J1_2 J0_2_J0_3" />
    </person>
    <person id="ped_480" depart="3311.34">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J4_1_J3_1" />
    </person>
    <person id="ped_481" depart="3318.24">
        <walk edges="J1_2_J1_1 J1_2_RB_W RB_W_RB_S RB_S_J2_1" />
    </person>
    <person id="ped_482" depart="3325.14">
        <walk edges="J3_1_J3_0 J3_2_J3_1 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N RB_N_J2_3 RB_N_J2_3.L J2_3_J2_4 J2_3_J2_4.L J2_4_J1_4" />
    </person>
    <person id="ped_483" depart="3332.03">
        <walk edges="J3_3_J2_3 J3_3_J3_2 J3_2_RB_E RB_S_RB_E J2_1_RB_S J2_0_J2_1.L" />
    </person>
    <person id="ped_484" depart="3338.93">
        <walk edges="J1_4_J2_4 J2_4_J2_3" />
    </person>
    <person id="ped_485" depart="3345.83">
        <walk edges="RB_N_J2_3.L RB_N_J2_3 RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_3_J0_2.L" />
    </person>
    <person id="ped_486" depart="3352.72">
        <walk edges="J2_1_J1_1 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S RB_W_J1_2 RB_W_J1_2.L J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </person>
    <person id="ped_487" depart="3359.62">
        <walk edges="J2_1_J2_0 RB_S_J2_1.L RB_S_J2_1 RB_W_RB_S J1_2_RB_W J0_2_J1_2.L J0_2_J1_2" />
    </person>
    <person id="ped_488" depart="3366.52">
        <walk edges="J4_1_J3_1 J4_2_J4_1 J3_2_J4_2.L" />
    </person>
    <person id="ped_489" depart="3373.41">
        <walk edges="RB_S_J2_1 RB_S_RB_E J3_2_RB_E J3_2_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_490" depart="3380.31">
        <walk edges="J1_4_J2_4 J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_491" depart="3387.21">
        <walk edges="J0_3_J1_3 J1_3_J1_2 RB_W_J1_2.L RB_W_J1_2 RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L" />
    </person>
    <person id="ped_492" depart="3394.10">
        <walk edges="J3_2_J4_2 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </person>
    <person id="ped_493" depart="3401.00">
        <walk edges="J2_4_J2_3.L J2_3_RB_N RB_N_RB_W RB_W_RB_S RB_S_J2_1 RB_S_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0" />
    </person>
    <person id="ped_494" depart="3407.90">
        <walk edges="J4_3_J3_4 J4_2_J4_3 J3_2_J4_2.L" />
    </person>
    <person id="ped_495" depart="3414.79">
        <walk edges="J3_3_J3_2 J3_1_J3_2" />
    </person>
    <person id="ped_496" depart="3421.69">
        <walk edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J3_0_J3_1" />
    </person>
    <person id="ped_497" depart="3428.59">
        <walk edges="J4_2_J3_2.L J3_2_RB_E RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_498" depart="3435.48">
        <walk edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_499" depart="3442.38">
        <walk edges="J0_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J3_0_J2_0" />
    </person>
    <person id="ped_500" depart="3449.28">
        <walk edges="J2_3_J2_4.L J2_3_J2_4 J2_3_J1_3 J0_3_J1_3" />
    </person>
    <person id="ped_501" depart="3456.17">
        <walk edges="J4_2_J4_3 J4_2_J3_2 J4_2_J3_2.L J3_2_RB_E RB_E_RB_N RB_N_RB_W RB_W_J1_2 RB_W_J1_2.L J1_2_J1_3" />
    </person>
    <person id="ped_502" depart="3463.07">
        <walk edges="J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_503" depart="3469.97">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_E_RB_N RB_E_J3_2 RB_E_J3_2.L J3_2_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_504" depart="3476.86">
        <walk edges="J3_3_J3_2 J3_2_RB_E RB_S_RB_E J2_1_RB_S J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0 J0_1_J1_0" />
    </person>
    <person id="ped_505" depart="3483.76">
        <walk edges="J1_3_J1_4 J2_3_J1_3 J2_3_RB_N RB_E_RB_N J3_2_RB_E J4_2_J3_2.L J4_2_J3_2 J4_1_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_506" depart="3490.66">
        <walk edges="J4_2_J3_2.L J3_2_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_507" depart="3497.55">
        <walk edges="J3_0_J2_0 J2_0_J1_0 J1_1_J1_0 J0_1_J1_1" />
    </person>
    <person id="ped_508" depart="3504.45">
        <walk edges="J1_3_J1_2 J1_3_J2_3 J2_3_RB_N" />
    </person>
    <person id="ped_509" depart="3511.34">
        <walk edges="J3_3_J4_3 J3_2_J3_3 J3_2_RB_E RB_S_RB_E J2_1_RB_S J2_0_J2_1.L" />
    </person>
    <person id="ped_510" depart="3518.24">
        <walk edges="J2_1_RB_S RB_W_RB_S RB_N_RB_W J2_3_RB_N J1_3_J2_3" />
    </person>
    <person id="ped_511" depart="3525.14">
        <walk edges="J2_4_J2_3 J2_4_J2_3.L J2_3_RB_N RB_E_RB_N RB_S_RB_E J2_1_RB_S J2_1_J3_1" />
    </person>
    <person id="ped_512" depart="3532.03">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_RB_S RB_S_RB_E RB_E_J3_2 RB_E_J3_2.L" />
    </person>
    <person id="ped_513" depart="3538.93">
        <walk edges="J3_1_J3_0 J3_1_J3_2 J3_2_J4_2" />
    </person>
    <person id="ped_514" depart="3545.83">
        <walk edges="J4_2_J4_1 J4_3_J4_2 J3_4_J4_3 J3_4_J2_4" />
    </person>
    <person id="ped_515" depart="3552.72">
        <walk edges="J1_2_J1_3 RB_W_J1_2.L RB_W_J1_2 RB_N_RB_W J2_3_RB_N J2_4_J2_3.L J2_4_J2_3 J3_4_J2_4.L" />
    </person>
    <person id="ped_516" depart="3559.62">
        <walk edges="J3_1_J3_2 RB_E_J3_2.L RB_E_J3_2 RB_E_RB_N J2_3_RB_N J2_4_J2_3.L J2_4_J2_3" />
    </person>
    <person id="ped_517" depart="3566.52">
        <walk edges="J3_3_J2_3 J3_2_J3_3 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_518" depart="3573.41">
        <walk edges="J2_4_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_519" depart="3580.31">
        <walk edges="J4_1_J3_0 J3_1_J4_1 J2_1_J3_1 J2_1_J1_1 J1_1_J1_2" />
    </person>
    <person id="ped_520" depart="3587.21">
        <walk edges="J1_3_J2_3 J1_3_J1_4 J1_4_J2_4 J2_4_J3_4 J3_4_J4_3" />
    </person>
    <person id="ped_521" depart="3594.10">
        <walk edges="J4_3_J3_4 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_2_J1_3" />
    </person>
</routes>
