<routes>
    <person id="initped_0" depart="0.00" departPos="random">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </person>
    <person id="initped_1" depart="0.00" departPos="random">
        <walk edges="J3_1_J3_2 J3_1_J2_1 J3_1_J2_1.L J1_1_J2_1.L" />
    </person>
    <person id="initped_10" depart="0.00" departPos="random">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_0_J1_1" />
    </person>
    <person id="initped_11" depart="0.00" departPos="random">
        <walk edges="J5_1_J5_2.L J5_1_J5_2 J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J2_0_J2_1.L" />
    </person>
    <person id="initped_12" depart="0.00" departPos="random">
        <walk edges="J2_1_J2_2 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1 J5_0_J5_1.L" />
    </person>
    <person id="initped_13" depart="0.00" departPos="random">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </person>
    <person id="initped_14" depart="0.00" departPos="random">
        <walk edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J4_3_J3_3.L J4_3_J3_3" />
    </person>
    <person id="initped_15" depart="0.00" departPos="random">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="initped_16" depart="0.00" departPos="random">
        <walk edges="J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="initped_17" depart="0.00" departPos="random">
        <walk edges="J2_3_J3_3 J3_3_J4_3 J4_2_J4_3" />
    </person>
    <person id="initped_18" depart="0.00" departPos="random">
        <walk edges="J3_2_J4_2 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J3_0_J4_0" />
    </person>
    <person id="initped_19" depart="0.00" departPos="random">
        <walk edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1.L J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1 J1_0_J2_0.L" />
    </person>
    <person id="initped_2" depart="0.00" departPos="random">
        <walk edges="J3_2_J3_3.L J3_2_J3_3 J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1" />
    </person>
    <person id="initped_20" depart="0.00" departPos="random">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J2_1_J3_1.L J2_1_J3_1 J2_1_J2_2 J2_1_J2_2.L" />
    </person>
    <person id="initped_21" depart="0.00" departPos="random">
        <walk edges="J3_1_J4_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J2_3_J3_3 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="initped_22" depart="0.00" departPos="random">
        <walk edges="J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J0_1_J1_1.L J0_1_J1_1 J0_2_J0_1.L J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="initped_23" depart="0.00" departPos="random">
        <walk edges="J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J4_2_J4_1" />
    </person>
    <person id="initped_24" depart="0.00" departPos="random">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </person>
    <person id="initped_25" depart="0.00" departPos="random">
        <walk edges="J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="initped_26" depart="0.00" departPos="random">
        <walk edges="J1_3_J2_3 J2_2_J2_3.L J2_2_J2_3 J3_2_J2_2.L" />
    </person>
    <person id="initped_27" depart="0.00" departPos="random">
        <walk edges="J1_1_J1_0 J0_1_J1_1.L J0_1_J1_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </person>
    <person id="initped_28" depart="0.00" departPos="random">
        <walk edges="J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </person>
    <person id="initped_29" depart="0.00" departPos="random">
        <walk edges="J3_2_J3_3.L J3_3_J4_3 J4_2_J4_3" />
    </person>
    <person id="initped_3" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1.L J2_1_J3_1.L J2_1_J3_1 J2_1_J1_1" />
    </person>
    <person id="initped_30" depart="0.00" departPos="random">
        <walk edges="J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J2_2_J3_2.L J2_2_J3_2 J2_3_J2_2.L J2_3_J2_2" />
    </person>
    <person id="initped_31" depart="0.00" departPos="random">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J1_2_J1_1 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L" />
    </person>
    <person id="initped_32" depart="0.00" departPos="random">
        <walk edges="J2_1_J1_1 J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </person>
    <person id="initped_33" depart="0.00" departPos="random">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2" />
    </person>
    <person id="initped_34" depart="0.00" departPos="random">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_0_J3_1.L" />
    </person>
    <person id="initped_35" depart="0.00" departPos="random">
        <walk edges="J5_1_J4_1 J3_1_J4_1 J3_0_J3_1.L" />
    </person>
    <person id="initped_36" depart="0.00" departPos="random">
        <walk edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </person>
    <person id="initped_37" depart="0.00" departPos="random">
        <walk edges="J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1" />
    </person>
    <person id="initped_38" depart="0.00" departPos="random">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_2_J5_1" />
    </person>
    <person id="initped_39" depart="0.00" departPos="random">
        <walk edges="J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="initped_4" depart="0.00" departPos="random">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="initped_40" depart="0.00" departPos="random">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </person>
    <person id="initped_41" depart="0.00" departPos="random">
        <walk edges="J0_1_J1_1.L J0_1_J1_1 J0_2_J0_1.L J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="initped_42" depart="0.00" departPos="random">
        <walk edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </person>
    <person id="initped_43" depart="0.00" departPos="random">
        <walk edges="J5_3_J5_2 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L" />
    </person>
    <person id="initped_44" depart="0.00" departPos="random">
        <walk edges="J3_0_J2_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J2_2_J3_2.L J2_2_J3_2" />
    </person>
    <person id="initped_45" depart="0.00" departPos="random">
        <walk edges="J4_0_J3_0 J5_0_J4_0 J5_0_J5_1" />
    </person>
    <person id="initped_46" depart="0.00" departPos="random">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="initped_47" depart="0.00" departPos="random">
        <walk edges="J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1" />
    </person>
    <person id="initped_48" depart="0.00" departPos="random">
        <walk edges="J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="initped_5" depart="0.00" departPos="random">
        <walk edges="J5_3_J5_2 J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="initped_6" depart="0.00" departPos="random">
        <walk edges="J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L" />
    </person>
    <person id="initped_7" depart="0.00" departPos="random">
        <walk edges="J3_3_J2_3.L J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_2_J4_2" />
    </person>
    <person id="initped_8" depart="0.00" departPos="random">
        <walk edges="J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </person>
    <person id="initped_9" depart="0.00" departPos="random">
        <walk edges="J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_0" depart="1.00">
        <walk edges="J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </person>
    <person id="ped_1" depart="7.25">
        <walk edges="J5_1_J5_0 J5_2_J5_1 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </person>
    <person id="ped_2" depart="13.50">
        <walk edges="J3_0_J2_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_3" depart="19.75">
        <walk edges="J1_1_J1_0 J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_4" depart="26.00">
        <walk edges="J3_2_J3_1.L J3_2_J3_1 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_5" depart="32.25">
        <walk edges="J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_0_J2_1.L" />
    </person>
    <person id="ped_6" depart="38.50">
        <walk edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_1" />
    </person>
    <person id="ped_7" depart="44.75">
        <walk edges="J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_8" depart="51.00">
        <walk edges="J1_1_J0_1 J1_1_J1_0 J0_0_J1_0" />
    </person>
    <person id="ped_9" depart="57.25">
        <walk edges="J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1.L J0_2_J0_1" />
    </person>
    <person id="ped_10" depart="63.50">
        <walk edges="J0_1_J0_2 J0_2_J0_3 J0_3_J1_3 J2_3_J1_3" />
    </person>
    <person id="ped_11" depart="69.75">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J4_2_J5_2 J4_2_J5_2.L" />
    </person>
    <person id="ped_12" depart="76.00">
        <walk edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </person>
    <person id="ped_13" depart="82.25">
        <walk edges="J2_3_J3_3 J3_2_J3_3.L J3_2_J3_3 J3_2_J4_2" />
    </person>
    <person id="ped_14" depart="88.50">
        <walk edges="J2_2_J3_2.L J2_2_J3_2 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_15" depart="94.75">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J4_2_J3_2 J4_2_J3_2.L J3_3_J3_2.L" />
    </person>
    <person id="ped_16" depart="101.00">
        <walk edges="J2_0_J3_0.L J2_0_J3_0 J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_17" depart="107.25">
        <walk edges="J2_0_J2_1 J2_0_J1_0 J1_1_J1_0 J0_1_J1_1.L J0_1_J1_1 J0_2_J0_1.L" />
    </person>
    <person id="ped_18" depart="113.50">
        <walk edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_19" depart="119.75">
        <walk edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_20" depart="126.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J1_1_J2_1 J1_1_J2_1.L" />
    </person>
    <person id="ped_21" depart="132.25">
        <walk edges="J5_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </person>
    <person id="ped_22" depart="138.50">
        <walk edges="J5_2_J5_3 J5_1_J5_2.L J5_1_J5_2 J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L" />
    </person>
    <person id="ped_23" depart="144.75">
        <walk edges="J0_2_J0_1.L J1_1_J0_1.L J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J3_2_J3_1.L J3_2_J3_1" />
    </person>
    <person id="ped_24" depart="151.00">
        <walk edges="J4_1_J5_1.L J4_1_J5_1 J4_2_J4_1 J4_3_J4_2 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_25" depart="157.25">
        <walk edges="J0_2_J1_2 J1_1_J1_2 J2_1_J1_1.L J2_1_J1_1" />
    </person>
    <person id="ped_26" depart="163.50">
        <walk edges="J5_2_J5_1 J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L" />
    </person>
    <person id="ped_27" depart="169.75">
        <walk edges="J0_3_J1_3 J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J1_2_J2_2" />
    </person>
    <person id="ped_28" depart="176.00">
        <walk edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_29" depart="182.25">
        <walk edges="J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J2_2_J3_2.L J2_2_J3_2" />
    </person>
    <person id="ped_30" depart="188.50">
        <walk edges="J1_1_J1_2 J1_0_J1_1 J2_0_J1_0 J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </person>
    <person id="ped_31" depart="194.75">
        <walk edges="J1_0_J1_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </person>
    <person id="ped_32" depart="201.00">
        <walk edges="J0_3_J1_3 J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_33" depart="207.25">
        <walk edges="J1_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J1_3_J2_3" />
    </person>
    <person id="ped_34" depart="213.50">
        <walk edges="J5_2_J5_1 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </person>
    <person id="ped_35" depart="219.75">
        <walk edges="J2_0_J2_1.L J2_0_J2_1 J3_0_J2_0 J4_0_J3_0 J5_0_J4_0" />
    </person>
    <person id="ped_36" depart="226.00">
        <walk edges="J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </person>
    <person id="ped_37" depart="232.25">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J4_3_J3_3.L J4_3_J3_3 J5_3_J4_3" />
    </person>
    <person id="ped_38" depart="238.50">
        <walk edges="J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1" />
    </person>
    <person id="ped_39" depart="244.75">
        <walk edges="J2_0_J2_1.L J1_1_J2_1.L J1_1_J2_1 J0_1_J1_1.L J0_1_J1_1 J0_2_J0_1.L" />
    </person>
    <person id="ped_40" depart="251.00">
        <walk edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_41" depart="257.25">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </person>
    <person id="ped_42" depart="263.50">
        <walk edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_3_J2_2.L" />
    </person>
    <person id="ped_43" depart="269.75">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_44" depart="276.00">
        <walk edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </person>
    <person id="ped_45" depart="282.25">
        <walk edges="J5_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </person>
    <person id="ped_46" depart="288.50">
        <walk edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </person>
    <person id="ped_47" depart="294.75">
        <walk edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_48" depart="301.00">
        <walk edges="J5_0_J4_0 J5_1_J5_0 J4_1_J5_1.L J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2" />
    </person>
    <person id="ped_49" depart="307.25">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_50" depart="313.50">
        <walk edges="J0_1_J1_1 J0_1_J1_1.L J1_2_J1_1 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L" />
    </person>
    <person id="ped_51" depart="319.75">
        <walk edges="J1_2_J1_1 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L" />
    </person>
    <person id="ped_52" depart="326.00">
        <walk edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J4_3" />
    </person>
    <person id="ped_53" depart="332.25">
        <walk edges="J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_54" depart="338.50">
        <walk edges="J1_1_J0_1.L J1_1_J0_1 J1_2_J1_1 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_55" depart="344.75">
        <walk edges="J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J4_3_J3_3.L" />
    </person>
    <person id="ped_56" depart="351.00">
        <walk edges="J3_2_J2_2.L J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1 J2_0_J1_0" />
    </person>
    <person id="ped_57" depart="357.25">
        <walk edges="J5_1_J5_0 J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L" />
    </person>
    <person id="ped_58" depart="363.50">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1.L J0_2_J0_1 J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_59" depart="369.75">
        <walk edges="J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_2_J0_1" />
    </person>
    <person id="ped_60" depart="376.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1.L J2_1_J1_1 J2_1_J2_2" />
    </person>
    <person id="ped_61" depart="382.25">
        <walk edges="J3_1_J3_0.L J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </person>
    <person id="ped_62" depart="388.50">
        <walk edges="J2_1_J2_2 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1 J5_0_J5_1.L J5_0_J5_1" />
    </person>
    <person id="ped_63" depart="394.75">
        <walk edges="J5_2_J5_3 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_64" depart="401.00">
        <walk edges="J3_3_J2_3.L J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L" />
    </person>
    <person id="ped_65" depart="407.25">
        <walk edges="J1_0_J2_0 J1_1_J1_0 J0_1_J1_1.L J0_1_J1_1 J0_1_J0_2" />
    </person>
    <person id="ped_66" depart="413.50">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J5_1_J4_1" />
    </person>
    <person id="ped_67" depart="419.75">
        <walk edges="J3_3_J3_2 J3_3_J4_3 J4_2_J4_3 J5_2_J4_2.L" />
    </person>
    <person id="ped_68" depart="426.00">
        <walk edges="J0_1_J0_0 J1_1_J0_1.L J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_69" depart="432.25">
        <walk edges="J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J3_0_J2_0 J4_0_J3_0" />
    </person>
    <person id="ped_70" depart="438.50">
        <walk edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J5_1_J4_1 J5_2_J5_1 J5_3_J5_2" />
    </person>
    <person id="ped_71" depart="444.75">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1.L J3_1_J2_1" />
    </person>
    <person id="ped_72" depart="451.00">
        <walk edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </person>
    <person id="ped_73" depart="457.25">
        <walk edges="J4_0_J5_0 J3_0_J4_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2" />
    </person>
    <person id="ped_74" depart="463.50">
        <walk edges="J4_2_J3_2 J4_2_J4_1 J5_1_J4_1" />
    </person>
    <person id="ped_75" depart="469.75">
        <walk edges="J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J3_3_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_76" depart="476.00">
        <walk edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_3_J5_2 J4_3_J5_3" />
    </person>
    <person id="ped_77" depart="482.25">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_78" depart="488.50">
        <walk edges="J4_3_J4_2 J3_2_J4_2.L J3_2_J4_2 J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_79" depart="494.75">
        <walk edges="J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_80" depart="501.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_2_J3_3" />
    </person>
    <person id="ped_81" depart="507.25">
        <walk edges="J5_3_J5_2 J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </person>
    <person id="ped_82" depart="513.50">
        <walk edges="J4_0_J3_0 J3_1_J3_0.L J3_1_J3_0 J2_1_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_83" depart="519.75">
        <walk edges="J4_0_J5_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </person>
    <person id="ped_84" depart="526.00">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J4_2_J5_2 J4_2_J5_2.L" />
    </person>
    <person id="ped_85" depart="532.25">
        <walk edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L" />
    </person>
    <person id="ped_86" depart="538.50">
        <walk edges="J0_1_J0_2 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1" />
    </person>
    <person id="ped_87" depart="544.75">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_88" depart="551.00">
        <walk edges="J3_3_J3_2 J2_3_J3_3" />
    </person>
    <person id="ped_89" depart="557.25">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1.L J4_1_J3_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </person>
    <person id="ped_90" depart="563.50">
        <walk edges="J1_2_J2_2.L J1_2_J2_2 J1_1_J1_2 J1_0_J1_1 J0_0_J1_0" />
    </person>
    <person id="ped_91" depart="569.75">
        <walk edges="J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J3_3_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_92" depart="576.00">
        <walk edges="J5_0_J5_1.L J5_1_J4_1 J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2" />
    </person>
    <person id="ped_93" depart="582.25">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_1_J5_2.L J5_1_J5_2 J5_0_J5_1.L J5_0_J5_1" />
    </person>
    <person id="ped_94" depart="588.50">
        <walk edges="J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_95" depart="594.75">
        <walk edges="J1_1_J2_1 J1_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J2_2_J2_3" />
    </person>
    <person id="ped_96" depart="601.00">
        <walk edges="J4_2_J4_1 J5_1_J4_1" />
    </person>
    <person id="ped_97" depart="607.25">
        <walk edges="J5_0_J4_0 J5_1_J5_0 J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_98" depart="613.50">
        <walk edges="J1_0_J1_1 J2_1_J1_1.L J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3" />
    </person>
    <person id="ped_99" depart="619.75">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J4_2_J4_3 J4_3_J3_3" />
    </person>
    <person id="ped_100" depart="626.00">
        <walk edges="J3_3_J3_2.L J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_101" depart="632.25">
        <walk edges="J1_3_J2_3 J0_3_J1_3 J0_2_J0_3 J0_1_J0_2 J1_1_J0_1.L" />
    </person>
    <person id="ped_102" depart="638.50">
        <walk edges="J2_2_J3_2 J2_2_J2_3 J2_2_J2_3.L J1_3_J2_3" />
    </person>
    <person id="ped_103" depart="644.75">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1" />
    </person>
    <person id="ped_104" depart="651.00">
        <walk edges="J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J2_3_J3_3" />
    </person>
    <person id="ped_105" depart="657.25">
        <walk edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </person>
    <person id="ped_106" depart="663.50">
        <walk edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J2_2_J3_2.L J2_2_J3_2" />
    </person>
    <person id="ped_107" depart="669.75">
        <walk edges="J4_3_J5_3 J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_108" depart="676.00">
        <walk edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_109" depart="682.25">
        <walk edges="J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_110" depart="688.50">
        <walk edges="J0_1_J0_0 J0_1_J1_1 J0_1_J1_1.L J1_0_J1_1" />
    </person>
    <person id="ped_111" depart="694.75">
        <walk edges="J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_1_J0_2 J0_1_J0_0" />
    </person>
    <person id="ped_112" depart="701.00">
        <walk edges="J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J1_1" />
    </person>
    <person id="ped_113" depart="707.25">
        <walk edges="J3_2_J3_1 J2_2_J3_2.L J2_2_J3_2" />
    </person>
    <person id="ped_114" depart="713.50">
        <walk edges="J3_2_J3_1.L J3_2_J3_1 J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_115" depart="719.75">
        <walk edges="J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J1_1_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_116" depart="726.00">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_117" depart="732.25">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1.L J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3 J2_3_J1_3" />
    </person>
    <person id="ped_118" depart="738.50">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_119" depart="744.75">
        <walk edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_120" depart="751.00">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L" />
    </person>
    <person id="ped_121" depart="757.25">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1.L" />
    </person>
    <person id="ped_122" depart="763.50">
        <walk edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_123" depart="769.75">
        <walk edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_124" depart="776.00">
        <walk edges="J5_1_J5_2 J5_1_J5_0 J5_0_J4_0 J4_0_J3_0" />
    </person>
    <person id="ped_125" depart="782.25">
        <walk edges="J1_0_J1_1 J2_1_J1_1.L J2_1_J1_1 J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </person>
    <person id="ped_126" depart="788.50">
        <walk edges="J3_2_J3_1 J3_2_J3_1.L J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1" />
    </person>
    <person id="ped_127" depart="794.75">
        <walk edges="J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1.L J3_1_J2_1 J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_128" depart="801.00">
        <walk edges="J4_3_J5_3 J4_2_J4_3 J4_2_J3_2 J4_2_J3_2.L" />
    </person>
    <person id="ped_129" depart="807.25">
        <walk edges="J5_1_J5_2.L J5_2_J5_3 J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </person>
    <person id="ped_130" depart="813.50">
        <walk edges="J3_2_J3_3.L J3_2_J3_3 J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L" />
    </person>
    <person id="ped_131" depart="819.75">
        <walk edges="J3_3_J4_3 J4_2_J4_3" />
    </person>
    <person id="ped_132" depart="826.00">
        <walk edges="J1_2_J0_2 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_1_J5_2.L J5_1_J5_2 J5_0_J5_1.L" />
    </person>
    <person id="ped_133" depart="832.25">
        <walk edges="J3_0_J4_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_134" depart="838.50">
        <walk edges="J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J5_1_J4_1" />
    </person>
    <person id="ped_135" depart="844.75">
        <walk edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_136" depart="851.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2 J2_2_J2_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_137" depart="857.25">
        <walk edges="J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J4_1_J4_2" />
    </person>
    <person id="ped_138" depart="863.50">
        <walk edges="J2_3_J2_2.L J2_2_J1_2 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_139" depart="869.75">
        <walk edges="J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_2_J0_1" />
    </person>
    <person id="ped_140" depart="876.00">
        <walk edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L" />
    </person>
    <person id="ped_141" depart="882.25">
        <walk edges="J2_1_J1_1.L J2_1_J1_1 J2_1_J2_2 J2_1_J2_2.L J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_142" depart="888.50">
        <walk edges="J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_143" depart="894.75">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </person>
    <person id="ped_144" depart="901.00">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J3_3_J4_3 J2_3_J3_3" />
    </person>
    <person id="ped_145" depart="907.25">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J0_2_J1_2" />
    </person>
    <person id="ped_146" depart="913.50">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1.L J3_1_J2_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_147" depart="919.75">
        <walk edges="J2_0_J2_1 J3_0_J2_0 J4_0_J3_0" />
    </person>
    <person id="ped_148" depart="926.00">
        <walk edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </person>
    <person id="ped_149" depart="932.25">
        <walk edges="J4_3_J3_3 J5_3_J4_3 J5_2_J5_3 J5_1_J5_2.L J5_1_J5_2 J5_0_J5_1.L" />
    </person>
    <person id="ped_150" depart="938.50">
        <walk edges="J1_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J3_3_J2_3.L J3_3_J2_3 J4_3_J3_3.L J4_3_J3_3" />
    </person>
    <person id="ped_151" depart="944.75">
        <walk edges="J5_2_J5_1 J5_1_J4_1 J3_1_J4_1 J3_0_J3_1.L" />
    </person>
    <person id="ped_152" depart="951.00">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_153" depart="957.25">
        <walk edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </person>
    <person id="ped_154" depart="963.50">
        <walk edges="J5_2_J5_1 J5_1_J4_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_155" depart="969.75">
        <walk edges="J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L" />
    </person>
    <person id="ped_156" depart="976.00">
        <walk edges="J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J2_3_J3_3" />
    </person>
    <person id="ped_157" depart="982.25">
        <walk edges="J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </person>
    <person id="ped_158" depart="988.50">
        <walk edges="J3_1_J2_1 J3_1_J2_1.L J2_2_J2_1.L J2_2_J2_1" />
    </person>
    <person id="ped_159" depart="994.75">
        <walk edges="J5_2_J4_2.L J5_2_J4_2 J5_2_J5_1 J5_1_J5_0" />
    </person>
    <person id="ped_160" depart="1001.00">
        <walk edges="J1_3_J2_3 J2_3_J2_2" />
    </person>
    <person id="ped_161" depart="1007.25">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J1_2_J1_1 J2_2_J1_2 J2_2_J2_3" />
    </person>
    <person id="ped_162" depart="1013.50">
        <walk edges="J4_2_J4_3 J5_2_J4_2.L J5_2_J4_2 J5_1_J5_2.L J5_1_J5_2 J5_0_J5_1.L" />
    </person>
    <person id="ped_163" depart="1019.75">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L" />
    </person>
    <person id="ped_164" depart="1026.00">
        <walk edges="J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L J3_2_J2_2.L" />
    </person>
    <person id="ped_165" depart="1032.25">
        <walk edges="J5_1_J5_0 J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_166" depart="1038.50">
        <walk edges="J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J0_1_J1_1.L J0_1_J1_1 J0_1_J0_0" />
    </person>
    <person id="ped_167" depart="1044.75">
        <walk edges="J1_1_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_168" depart="1051.00">
        <walk edges="J3_3_J2_3.L J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J2_0_J3_0.L" />
    </person>
    <person id="ped_169" depart="1057.25">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_1_J2_2 J2_1_J2_2.L J3_2_J2_2.L" />
    </person>
    <person id="ped_170" depart="1063.50">
        <walk edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J4_0_J3_0" />
    </person>
    <person id="ped_171" depart="1069.75">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J3_0_J3_1" />
    </person>
    <person id="ped_172" depart="1076.00">
        <walk edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J1_1_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_173" depart="1082.25">
        <walk edges="J3_0_J4_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_174" depart="1088.50">
        <walk edges="J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_1_J0_1" />
    </person>
    <person id="ped_175" depart="1094.75">
        <walk edges="J1_1_J2_1.L J3_1_J2_1.L J3_1_J2_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_176" depart="1101.00">
        <walk edges="J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </person>
    <person id="ped_177" depart="1107.25">
        <walk edges="J4_3_J3_3 J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_178" depart="1113.50">
        <walk edges="J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </person>
    <person id="ped_179" depart="1119.75">
        <walk edges="J5_0_J5_1.L J5_0_J5_1 J4_0_J5_0 J3_0_J4_0 J2_0_J3_0.L" />
    </person>
    <person id="ped_180" depart="1126.00">
        <walk edges="J2_0_J3_0.L J3_0_J4_0 J5_0_J4_0 J5_1_J5_0" />
    </person>
    <person id="ped_181" depart="1132.25">
        <walk edges="J1_2_J0_2 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_3_J5_2" />
    </person>
    <person id="ped_182" depart="1138.50">
        <walk edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </person>
    <person id="ped_183" depart="1144.75">
        <walk edges="J1_2_J1_1 J1_1_J1_0 J2_0_J1_0 J3_0_J2_0 J4_0_J3_0" />
    </person>
    <person id="ped_184" depart="1151.00">
        <walk edges="J1_3_J0_3 J0_3_J0_2" />
    </person>
    <person id="ped_185" depart="1157.25">
        <walk edges="J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_186" depart="1163.50">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_187" depart="1169.75">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </person>
    <person id="ped_188" depart="1176.00">
        <walk edges="J3_3_J2_3 J4_3_J3_3.L J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J5_1_J4_1" />
    </person>
    <person id="ped_189" depart="1182.25">
        <walk edges="J5_2_J5_1 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3 J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_190" depart="1188.50">
        <walk edges="J3_0_J2_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_3_J2_3 J3_3_J2_3.L" />
    </person>
    <person id="ped_191" depart="1194.75">
        <walk edges="J1_1_J1_2 J1_1_J0_1 J1_1_J0_1.L J0_2_J0_1.L" />
    </person>
    <person id="ped_192" depart="1201.00">
        <walk edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1" />
    </person>
    <person id="ped_193" depart="1207.25">
        <walk edges="J3_1_J2_1.L J3_1_J2_1 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_194" depart="1213.50">
        <walk edges="J3_1_J3_0.L J3_0_J2_0 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_195" depart="1219.75">
        <walk edges="J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_196" depart="1226.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_197" depart="1232.25">
        <walk edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_198" depart="1238.50">
        <walk edges="J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J1_3" />
    </person>
    <person id="ped_199" depart="1244.75">
        <walk edges="J3_0_J3_1 J3_0_J3_1.L J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </person>
    <person id="ped_200" depart="1251.00">
        <walk edges="J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_201" depart="1257.25">
        <walk edges="J3_3_J3_2 J4_3_J3_3.L J4_3_J3_3" />
    </person>
    <person id="ped_202" depart="1263.50">
        <walk edges="J1_1_J1_0 J2_1_J1_1.L J2_1_J1_1 J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </person>
    <person id="ped_203" depart="1269.75">
        <walk edges="J4_0_J5_0 J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_2_J1_2" />
    </person>
    <person id="ped_204" depart="1276.00">
        <walk edges="J3_0_J3_1 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_205" depart="1282.25">
        <walk edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L" />
    </person>
    <person id="ped_206" depart="1288.50">
        <walk edges="J3_2_J3_1 J2_2_J3_2.L J2_2_J3_2 J2_2_J1_2" />
    </person>
    <person id="ped_207" depart="1294.75">
        <walk edges="J5_3_J4_3 J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L" />
    </person>
    <person id="ped_208" depart="1301.00">
        <walk edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1" />
    </person>
    <person id="ped_209" depart="1307.25">
        <walk edges="J4_2_J4_1 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_210" depart="1313.50">
        <walk edges="J3_3_J3_2 J3_3_J4_3 J4_2_J4_3 J4_1_J4_2" />
    </person>
    <person id="ped_211" depart="1319.75">
        <walk edges="J4_1_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2" />
    </person>
    <person id="ped_212" depart="1326.00">
        <walk edges="J4_0_J3_0 J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1.L" />
    </person>
    <person id="ped_213" depart="1332.25">
        <walk edges="J2_1_J1_1.L J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J1_3" />
    </person>
    <person id="ped_214" depart="1338.50">
        <walk edges="J0_0_J1_0 J2_0_J1_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_215" depart="1344.75">
        <walk edges="J1_2_J1_1 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_216" depart="1351.00">
        <walk edges="J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </person>
    <person id="ped_217" depart="1357.25">
        <walk edges="J3_2_J4_2 J3_1_J3_2.L J3_1_J3_2 J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_218" depart="1363.50">
        <walk edges="J5_3_J5_2 J4_3_J5_3 J3_3_J4_3 J3_2_J3_3.L J3_2_J3_3" />
    </person>
    <person id="ped_219" depart="1369.75">
        <walk edges="J3_3_J3_2 J3_3_J4_3 J4_2_J4_3 J4_1_J4_2" />
    </person>
    <person id="ped_220" depart="1376.00">
        <walk edges="J5_2_J5_3 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_1_J0_2 J0_1_J0_0" />
    </person>
    <person id="ped_221" depart="1382.25">
        <walk edges="J3_2_J2_2.L J3_2_J2_2 J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0 J4_0_J5_0" />
    </person>
    <person id="ped_222" depart="1388.50">
        <walk edges="J2_1_J2_2.L J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_223" depart="1394.75">
        <walk edges="J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1 J5_0_J5_1.L" />
    </person>
    <person id="ped_224" depart="1401.00">
        <walk edges="J3_1_J2_1.L J2_0_J2_1.L J2_0_J2_1 J3_0_J2_0" />
    </person>
    <person id="ped_225" depart="1407.25">
        <walk edges="J5_2_J5_1 J5_1_J4_1 J3_1_J4_1 J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_226" depart="1413.50">
        <walk edges="J5_3_J5_2 J4_3_J5_3 J3_3_J4_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_227" depart="1419.75">
        <walk edges="J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </person>
    <person id="ped_228" depart="1426.00">
        <walk edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </person>
    <person id="ped_229" depart="1432.25">
        <walk edges="J1_1_J0_1 J1_2_J1_1 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J1_3" />
    </person>
    <person id="ped_230" depart="1438.50">
        <walk edges="J1_1_J0_1.L J1_1_J0_1 J1_2_J1_1 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3" />
    </person>
    <person id="ped_231" depart="1444.75">
        <walk edges="J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </person>
    <person id="ped_232" depart="1451.00">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_233" depart="1457.25">
        <walk edges="J3_2_J3_3.L J3_2_J3_3 J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0" />
    </person>
    <person id="ped_234" depart="1463.50">
        <walk edges="J2_0_J1_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_3_J4_3" />
    </person>
    <person id="ped_235" depart="1469.75">
        <walk edges="J2_0_J2_1 J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_236" depart="1476.00">
        <walk edges="J1_2_J2_2 J1_2_J1_1 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_237" depart="1482.25">
        <walk edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J4_1_J3_1.L" />
    </person>
    <person id="ped_238" depart="1488.50">
        <walk edges="J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_0_J5_1.L J5_0_J5_1" />
    </person>
    <person id="ped_239" depart="1494.75">
        <walk edges="J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J0_1_J1_1.L" />
    </person>
    <person id="ped_240" depart="1501.00">
        <walk edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_0_J5_1.L" />
    </person>
    <person id="ped_241" depart="1507.25">
        <walk edges="J5_2_J5_3 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_242" depart="1513.50">
        <walk edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2 J5_1_J5_2.L" />
    </person>
    <person id="ped_243" depart="1519.75">
        <walk edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </person>
    <person id="ped_244" depart="1526.00">
        <walk edges="J5_2_J5_3 J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3" />
    </person>
    <person id="ped_245" depart="1532.25">
        <walk edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_246" depart="1538.50">
        <walk edges="J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J1_0_J0_0" />
    </person>
    <person id="ped_247" depart="1544.75">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J3_2_J2_2.L J3_2_J2_2 J3_2_J4_2 J3_2_J4_2.L" />
    </person>
    <person id="ped_248" depart="1551.00">
        <walk edges="J2_2_J3_2.L J2_2_J3_2 J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_249" depart="1557.25">
        <walk edges="J3_1_J3_2 J3_1_J2_1 J3_1_J2_1.L J2_2_J2_1.L" />
    </person>
    <person id="ped_250" depart="1563.50">
        <walk edges="J4_1_J5_1.L J5_1_J5_0 J5_0_J4_0 J3_0_J4_0" />
    </person>
    <person id="ped_251" depart="1569.75">
        <walk edges="J4_0_J5_0 J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="ped_252" depart="1576.00">
        <walk edges="J0_3_J1_3 J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J4_3_J3_3.L J4_3_J3_3 J5_3_J4_3 J5_2_J5_3 J5_1_J5_2.L J5_1_J5_2 J5_0_J5_1.L J5_0_J5_1" />
    </person>
    <person id="ped_253" depart="1582.25">
        <walk edges="J4_1_J5_1.L J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_2_J3_1.L J3_2_J3_1" />
    </person>
    <person id="ped_254" depart="1588.50">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J1_3_J2_3" />
    </person>
    <person id="ped_255" depart="1594.75">
        <walk edges="J3_3_J2_3 J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_256" depart="1601.00">
        <walk edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J1_2" />
    </person>
    <person id="ped_257" depart="1607.25">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_3" />
    </person>
    <person id="ped_258" depart="1613.50">
        <walk edges="J5_1_J4_1 J5_2_J5_1 J5_3_J5_2 J4_3_J5_3" />
    </person>
    <person id="ped_259" depart="1619.75">
        <walk edges="J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_260" depart="1626.00">
        <walk edges="J3_2_J3_1 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_261" depart="1632.25">
        <walk edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_2_J0_1.L" />
    </person>
    <person id="ped_262" depart="1638.50">
        <walk edges="J0_2_J1_2 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J3_3_J2_3.L J3_3_J2_3" />
    </person>
    <person id="ped_263" depart="1644.75">
        <walk edges="J2_1_J2_2.L J2_3_J2_2.L J2_3_J2_2" />
    </person>
    <person id="ped_264" depart="1651.00">
        <walk edges="J4_1_J3_1 J4_1_J4_2 J4_2_J5_2 J4_2_J5_2.L" />
    </person>
    <person id="ped_265" depart="1657.25">
        <walk edges="J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2 J3_2_J3_1" />
    </person>
    <person id="ped_266" depart="1663.50">
        <walk edges="J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J0_2" />
    </person>
    <person id="ped_267" depart="1669.75">
        <walk edges="J4_2_J4_1 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J2_1_J2_2.L J2_1_J2_2" />
    </person>
    <person id="ped_268" depart="1676.00">
        <walk edges="J3_2_J3_3.L J3_3_J4_3 J5_3_J4_3" />
    </person>
    <person id="ped_269" depart="1682.25">
        <walk edges="J4_1_J3_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </person>
    <person id="ped_270" depart="1688.50">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J4_3_J3_3.L J4_3_J3_3 J4_3_J5_3" />
    </person>
    <person id="ped_271" depart="1694.75">
        <walk edges="J3_1_J3_0 J2_1_J3_1.L J2_1_J3_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L" />
    </person>
    <person id="ped_272" depart="1701.00">
        <walk edges="J3_3_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L" />
    </person>
    <person id="ped_273" depart="1707.25">
        <walk edges="J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </person>
    <person id="ped_274" depart="1713.50">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_275" depart="1719.75">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L" />
    </person>
    <person id="ped_276" depart="1726.00">
        <walk edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L" />
    </person>
    <person id="ped_277" depart="1732.25">
        <walk edges="J2_0_J1_0 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_278" depart="1738.50">
        <walk edges="J2_1_J2_0.L J3_0_J2_0 J4_0_J3_0" />
    </person>
    <person id="ped_279" depart="1744.75">
        <walk edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_280" depart="1751.00">
        <walk edges="J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_281" depart="1757.25">
        <walk edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L" />
    </person>
    <person id="ped_282" depart="1763.50">
        <walk edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1.L J2_1_J3_1 J2_0_J2_1.L" />
    </person>
    <person id="ped_283" depart="1769.75">
        <walk edges="J2_0_J3_0.L J2_0_J3_0 J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_2_J1_2" />
    </person>
    <person id="ped_284" depart="1776.00">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_1_J2_2.L J2_1_J2_2" />
    </person>
    <person id="ped_285" depart="1782.25">
        <walk edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0" />
    </person>
    <person id="ped_286" depart="1788.50">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J4_1_J4_2 J3_1_J4_1 J3_1_J3_0" />
    </person>
    <person id="ped_287" depart="1794.75">
        <walk edges="J1_1_J1_0 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L" />
    </person>
    <person id="ped_288" depart="1801.00">
        <walk edges="J5_0_J4_0 J4_0_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </person>
    <person id="ped_289" depart="1807.25">
        <walk edges="J0_1_J0_0 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_290" depart="1813.50">
        <walk edges="J5_2_J5_1 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_291" depart="1819.75">
        <walk edges="J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </person>
    <person id="ped_292" depart="1826.00">
        <walk edges="J3_1_J2_1.L J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_293" depart="1832.25">
        <walk edges="J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </person>
    <person id="ped_294" depart="1838.50">
        <walk edges="J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_295" depart="1844.75">
        <walk edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J4_1_J3_1.L J4_1_J3_1" />
    </person>
    <person id="ped_296" depart="1851.00">
        <walk edges="J3_2_J3_3.L J3_2_J3_3 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_297" depart="1857.25">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_1_J4_2" />
    </person>
    <person id="ped_298" depart="1863.50">
        <walk edges="J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2" />
    </person>
    <person id="ped_299" depart="1869.75">
        <walk edges="J2_1_J3_1.L J2_1_J3_1 J2_1_J1_1 J2_1_J1_1.L" />
    </person>
    <person id="ped_300" depart="1876.00">
        <walk edges="J5_2_J5_1 J4_2_J5_2.L J4_2_J5_2 J3_2_J4_2.L" />
    </person>
    <person id="ped_301" depart="1882.25">
        <walk edges="J2_3_J3_3 J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1.L J3_1_J2_1" />
    </person>
    <person id="ped_302" depart="1888.50">
        <walk edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_2_J2_1.L J2_2_J2_1" />
    </person>
    <person id="ped_303" depart="1894.75">
        <walk edges="J4_3_J3_3.L J4_3_J3_3 J4_3_J4_2 J4_2_J4_1" />
    </person>
    <person id="ped_304" depart="1901.00">
        <walk edges="J4_2_J5_2.L J5_2_J5_1 J5_1_J5_0 J5_0_J4_0" />
    </person>
    <person id="ped_305" depart="1907.25">
        <walk edges="J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3" />
    </person>
    <person id="ped_306" depart="1913.50">
        <walk edges="J3_0_J3_1.L J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L" />
    </person>
    <person id="ped_307" depart="1919.75">
        <walk edges="J4_2_J3_2.L J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_308" depart="1926.00">
        <walk edges="J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_309" depart="1932.25">
        <walk edges="J4_1_J3_1 J5_1_J4_1 J5_2_J5_1 J5_3_J5_2" />
    </person>
    <person id="ped_310" depart="1938.50">
        <walk edges="J2_1_J2_2.L J2_1_J2_2 J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L" />
    </person>
    <person id="ped_311" depart="1944.75">
        <walk edges="J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J5_1_J4_1 J5_2_J5_1" />
    </person>
    <person id="ped_312" depart="1951.00">
        <walk edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </person>
    <person id="ped_313" depart="1957.25">
        <walk edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_2_J3_3.L J3_2_J3_3" />
    </person>
    <person id="ped_314" depart="1963.50">
        <walk edges="J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_315" depart="1969.75">
        <walk edges="J0_2_J0_1 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L" />
    </person>
    <person id="ped_316" depart="1976.00">
        <walk edges="J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1" />
    </person>
    <person id="ped_317" depart="1982.25">
        <walk edges="J0_1_J0_2 J0_3_J0_2.L" />
    </person>
    <person id="ped_318" depart="1988.50">
        <walk edges="J1_2_J1_1 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_319" depart="1994.75">
        <walk edges="J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_320" depart="2001.00">
        <walk edges="J1_1_J1_0 J2_0_J1_0" />
    </person>
    <person id="ped_321" depart="2007.25">
        <walk edges="J1_1_J0_1.L J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L" />
    </person>
    <person id="ped_322" depart="2013.50">
        <walk edges="J4_2_J4_3 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_3_J2_2.L J2_3_J2_2" />
    </person>
    <person id="ped_323" depart="2019.75">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J4_0_J3_0 J5_0_J4_0" />
    </person>
    <person id="ped_324" depart="2026.00">
        <walk edges="J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L" />
    </person>
    <person id="ped_325" depart="2032.25">
        <walk edges="J3_1_J2_1.L J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J5_2_J4_2.L" />
    </person>
    <person id="ped_326" depart="2038.50">
        <walk edges="J2_3_J2_2.L J2_2_J1_2 J1_2_J0_2" />
    </person>
    <person id="ped_327" depart="2044.75">
        <walk edges="J0_1_J1_1.L J1_2_J1_1 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_328" depart="2051.00">
        <walk edges="J4_2_J3_2.L J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_329" depart="2057.25">
        <walk edges="J1_3_J2_3 J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J4_3_J3_3.L J4_3_J3_3 J5_3_J4_3" />
    </person>
    <person id="ped_330" depart="2063.50">
        <walk edges="J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J1_1" />
    </person>
    <person id="ped_331" depart="2069.75">
        <walk edges="J0_0_J1_0 J2_0_J1_0 J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2" />
    </person>
    <person id="ped_332" depart="2076.00">
        <walk edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J4_2_J3_2.L" />
    </person>
    <person id="ped_333" depart="2082.25">
        <walk edges="J2_0_J3_0.L J2_0_J3_0 J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J1_3_J2_3 J1_3_J0_3" />
    </person>
    <person id="ped_334" depart="2088.50">
        <walk edges="J4_3_J4_2 J3_2_J4_2.L J3_2_J4_2 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_335" depart="2094.75">
        <walk edges="J3_2_J3_1.L J3_2_J3_1 J3_2_J4_2 J3_2_J4_2.L J5_2_J4_2.L J5_2_J4_2 J5_3_J5_2" />
    </person>
    <person id="ped_336" depart="2101.00">
        <walk edges="J1_3_J0_3 J1_3_J2_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0" />
    </person>
    <person id="ped_337" depart="2107.25">
        <walk edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J5_1" />
    </person>
    <person id="ped_338" depart="2113.50">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </person>
    <person id="ped_339" depart="2119.75">
        <walk edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_340" depart="2126.00">
        <walk edges="J3_3_J4_3 J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </person>
    <person id="ped_341" depart="2132.25">
        <walk edges="J5_2_J4_2.L J3_2_J4_2.L J3_2_J4_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_342" depart="2138.50">
        <walk edges="J4_3_J3_3.L J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1.L J2_1_J3_1 J2_0_J2_1.L" />
    </person>
    <person id="ped_343" depart="2144.75">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L" />
    </person>
    <person id="ped_344" depart="2151.00">
        <walk edges="J5_1_J5_0 J4_1_J5_1.L J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_345" depart="2157.25">
        <walk edges="J4_2_J5_2 J4_1_J4_2 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L" />
    </person>
    <person id="ped_346" depart="2163.50">
        <walk edges="J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2" />
    </person>
    <person id="ped_347" depart="2169.75">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </person>
    <person id="ped_348" depart="2176.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J3_3_J4_3" />
    </person>
    <person id="ped_349" depart="2182.25">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J3_3_J2_3.L" />
    </person>
    <person id="ped_350" depart="2188.50">
        <walk edges="J0_3_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </person>
    <person id="ped_351" depart="2194.75">
        <walk edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_2_J5_1" />
    </person>
    <person id="ped_352" depart="2201.00">
        <walk edges="J4_2_J5_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_353" depart="2207.25">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L" />
    </person>
    <person id="ped_354" depart="2213.50">
        <walk edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </person>
    <person id="ped_355" depart="2219.75">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J5_1_J4_1 J5_2_J5_1 J5_3_J5_2" />
    </person>
    <person id="ped_356" depart="2226.00">
        <walk edges="J4_2_J3_2.L J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L J1_1_J2_1.L" />
    </person>
    <person id="ped_357" depart="2232.25">
        <walk edges="J3_2_J2_2.L J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L J2_0_J2_1" />
    </person>
    <person id="ped_358" depart="2238.50">
        <walk edges="J2_1_J2_2.L J2_1_J2_2 J3_1_J2_1.L J3_1_J2_1" />
    </person>
    <person id="ped_359" depart="2244.75">
        <walk edges="J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2 J3_2_J4_2.L" />
    </person>
    <person id="ped_360" depart="2251.00">
        <walk edges="J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J1_1_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_361" depart="2257.25">
        <walk edges="J4_0_J3_0 J3_0_J2_0 J2_1_J2_0.L J2_1_J2_0 J2_1_J1_1" />
    </person>
    <person id="ped_362" depart="2263.50">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_1_J4_2 J3_1_J4_1 J3_1_J3_0" />
    </person>
    <person id="ped_363" depart="2269.75">
        <walk edges="J4_0_J3_0 J3_0_J2_0 J2_1_J2_0.L J2_1_J2_0 J2_1_J1_1" />
    </person>
    <person id="ped_364" depart="2276.00">
        <walk edges="J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_365" depart="2282.25">
        <walk edges="J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1.L J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_366" depart="2288.50">
        <walk edges="J1_1_J1_0 J1_2_J1_1 J2_2_J1_2" />
    </person>
    <person id="ped_367" depart="2294.75">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J4_1_J4_2 J3_1_J4_1" />
    </person>
    <person id="ped_368" depart="2301.00">
        <walk edges="J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L" />
    </person>
    <person id="ped_369" depart="2307.25">
        <walk edges="J5_1_J5_0 J4_1_J5_1.L J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3" />
    </person>
    <person id="ped_370" depart="2313.50">
        <walk edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3" />
    </person>
    <person id="ped_371" depart="2319.75">
        <walk edges="J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0 J2_1_J2_0.L J2_0_J1_0 J0_0_J1_0" />
    </person>
    <person id="ped_372" depart="2326.00">
        <walk edges="J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2" />
    </person>
    <person id="ped_373" depart="2332.25">
        <walk edges="J5_3_J4_3 J4_3_J4_2 J4_2_J3_2" />
    </person>
    <person id="ped_374" depart="2338.50">
        <walk edges="J0_1_J0_0 J1_1_J0_1.L J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1" />
    </person>
    <person id="ped_375" depart="2344.75">
        <walk edges="J2_1_J1_1.L J2_1_J1_1 J2_1_J2_2 J2_1_J2_2.L J3_2_J2_2.L J3_2_J2_2 J3_2_J3_3 J3_2_J3_3.L" />
    </person>
    <person id="ped_376" depart="2351.00">
        <walk edges="J0_3_J0_2.L J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_1_J2_2.L" />
    </person>
    <person id="ped_377" depart="2357.25">
        <walk edges="J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_378" depart="2363.50">
        <walk edges="J4_2_J5_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L" />
    </person>
    <person id="ped_379" depart="2369.75">
        <walk edges="J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J4_1_J4_2" />
    </person>
    <person id="ped_380" depart="2376.00">
        <walk edges="J5_0_J5_1.L J5_1_J4_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </person>
    <person id="ped_381" depart="2382.25">
        <walk edges="J2_1_J2_0.L J3_0_J2_0" />
    </person>
    <person id="ped_382" depart="2388.50">
        <walk edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </person>
    <person id="ped_383" depart="2394.75">
        <walk edges="J5_3_J4_3 J3_3_J4_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_384" depart="2401.00">
        <walk edges="J3_3_J4_3 J4_2_J4_3 J4_2_J5_2 J4_2_J5_2.L" />
    </person>
    <person id="ped_385" depart="2407.25">
        <walk edges="J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J4_2 J5_2_J4_2.L J5_2_J4_2" />
    </person>
    <person id="ped_386" depart="2413.50">
        <walk edges="J3_2_J3_1 J3_2_J3_1.L J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_387" depart="2419.75">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J1_2_J2_2" />
    </person>
    <person id="ped_388" depart="2426.00">
        <walk edges="J3_1_J3_2 J3_1_J3_2.L J3_3_J3_2.L J3_3_J3_2" />
    </person>
    <person id="ped_389" depart="2432.25">
        <walk edges="J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1 J5_1_J5_2" />
    </person>
    <person id="ped_390" depart="2438.50">
        <walk edges="J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3" />
    </person>
    <person id="ped_391" depart="2444.75">
        <walk edges="J1_0_J0_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J5_3" />
    </person>
    <person id="ped_392" depart="2451.00">
        <walk edges="J1_0_J1_1 J2_0_J1_0 J2_0_J3_0 J2_0_J3_0.L J3_0_J4_0 J4_0_J5_0 J5_0_J5_1 J5_0_J5_1.L" />
    </person>
    <person id="ped_393" depart="2457.25">
        <walk edges="J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_2_J2_2 J3_2_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_394" depart="2463.50">
        <walk edges="J5_1_J4_1 J5_2_J5_1 J5_3_J5_2" />
    </person>
    <person id="ped_395" depart="2469.75">
        <walk edges="J4_2_J4_3 J4_1_J4_2 J3_1_J4_1" />
    </person>
    <person id="ped_396" depart="2476.00">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1 J4_1_J4_2 J4_2_J5_2" />
    </person>
    <person id="ped_397" depart="2482.25">
        <walk edges="J2_0_J2_1 J3_0_J2_0 J3_0_J4_0 J4_0_J5_0 J5_0_J5_1" />
    </person>
    <person id="ped_398" depart="2488.50">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L" />
    </person>
    <person id="ped_399" depart="2494.75">
        <walk edges="J4_2_J5_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_1_J1_2" />
    </person>
    <person id="ped_400" depart="2501.00">
        <walk edges="J3_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </person>
    <person id="ped_401" depart="2507.25">
        <walk edges="J0_1_J0_2 J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0" />
    </person>
    <person id="ped_402" depart="2513.50">
        <walk edges="J5_3_J4_3 J5_2_J5_3 J5_1_J5_2.L" />
    </person>
    <person id="ped_403" depart="2519.75">
        <walk edges="J3_2_J4_2 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J2_0_J3_0.L J2_0_J3_0" />
    </person>
    <person id="ped_404" depart="2526.00">
        <walk edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0 J4_0_J5_0" />
    </person>
    <person id="ped_405" depart="2532.25">
        <walk edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_406" depart="2538.50">
        <walk edges="J4_2_J3_2.L J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_407" depart="2544.75">
        <walk edges="J1_1_J2_1 J1_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J1_3" />
    </person>
    <person id="ped_408" depart="2551.00">
        <walk edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1" />
    </person>
    <person id="ped_409" depart="2557.25">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J1_1_J0_1 J1_1_J0_1.L" />
    </person>
    <person id="ped_410" depart="2563.50">
        <walk edges="J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_411" depart="2569.75">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J2_1_J3_1.L J2_1_J3_1 J2_1_J1_1" />
    </person>
    <person id="ped_412" depart="2576.00">
        <walk edges="J3_2_J3_3 J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_413" depart="2582.25">
        <walk edges="J3_2_J4_2.L J3_2_J4_2 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L J3_0_J3_1 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_414" depart="2588.50">
        <walk edges="J5_2_J4_2.L J4_1_J4_2 J3_1_J4_1" />
    </person>
    <person id="ped_415" depart="2594.75">
        <walk edges="J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J3_3_J2_3 J3_3_J2_3.L" />
    </person>
    <person id="ped_416" depart="2601.00">
        <walk edges="J2_3_J2_2.L J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_3_J5_2" />
    </person>
    <person id="ped_417" depart="2607.25">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J4_2_J4_3 J4_3_J3_3 J4_3_J3_3.L" />
    </person>
    <person id="ped_418" depart="2613.50">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_0_J5_1.L" />
    </person>
    <person id="ped_419" depart="2619.75">
        <walk edges="J2_2_J2_3 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_1_J5_2.L J5_1_J5_2 J5_0_J5_1.L" />
    </person>
    <person id="ped_420" depart="2626.00">
        <walk edges="J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J0_1_J1_1.L" />
    </person>
    <person id="ped_421" depart="2632.25">
        <walk edges="J4_0_J3_0 J5_0_J4_0 J5_0_J5_1 J5_0_J5_1.L" />
    </person>
    <person id="ped_422" depart="2638.50">
        <walk edges="J4_0_J5_0 J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J4_1" />
    </person>
    <person id="ped_423" depart="2644.75">
        <walk edges="J4_1_J3_1.L J2_1_J3_1.L J2_1_J3_1 J2_0_J2_1.L" />
    </person>
    <person id="ped_424" depart="2651.00">
        <walk edges="J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J0_1_J1_1.L J0_1_J1_1 J0_2_J0_1.L" />
    </person>
    <person id="ped_425" depart="2657.25">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </person>
    <person id="ped_426" depart="2663.50">
        <walk edges="J0_1_J1_1.L J1_2_J1_1 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2" />
    </person>
    <person id="ped_427" depart="2669.75">
        <walk edges="J3_0_J3_1.L J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J1_2_J1_1" />
    </person>
    <person id="ped_428" depart="2676.00">
        <walk edges="J2_0_J3_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L" />
    </person>
    <person id="ped_429" depart="2682.25">
        <walk edges="J1_2_J1_1 J0_2_J1_2 J0_2_J0_1 J0_2_J0_1.L" />
    </person>
    <person id="ped_430" depart="2688.50">
        <walk edges="J3_2_J4_2 J3_2_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_431" depart="2694.75">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L" />
    </person>
    <person id="ped_432" depart="2701.00">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1" />
    </person>
    <person id="ped_433" depart="2707.25">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_0_J5_1.L" />
    </person>
    <person id="ped_434" depart="2713.50">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_435" depart="2719.75">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J2_0_J2_1 J2_0_J2_1.L J3_1_J2_1.L J3_1_J2_1" />
    </person>
    <person id="ped_436" depart="2726.00">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J0_2_J1_2 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_437" depart="2732.25">
        <walk edges="J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_0_J2_1.L" />
    </person>
    <person id="ped_438" depart="2738.50">
        <walk edges="J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1 J1_1_J0_1.L J0_2_J0_1.L J0_2_J0_1" />
    </person>
    <person id="ped_439" depart="2744.75">
        <walk edges="J5_0_J5_1 J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_2_J4_3" />
    </person>
    <person id="ped_440" depart="2751.00">
        <walk edges="J3_1_J3_2.L J3_1_J3_2 J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_441" depart="2757.25">
        <walk edges="J0_1_J0_2 J1_1_J0_1.L J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1 J5_0_J5_1.L" />
    </person>
    <person id="ped_442" depart="2763.50">
        <walk edges="J2_0_J3_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </person>
    <person id="ped_443" depart="2769.75">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J1_1_J2_1.L" />
    </person>
    <person id="ped_444" depart="2776.00">
        <walk edges="J2_0_J2_1 J3_0_J2_0 J4_0_J3_0 J5_0_J4_0 J5_1_J5_0" />
    </person>
    <person id="ped_445" depart="2782.25">
        <walk edges="J5_0_J5_1 J4_0_J5_0 J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J2_1_J2_0.L J2_1_J2_0 J1_1_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_446" depart="2788.50">
        <walk edges="J4_2_J5_2.L J4_2_J5_2 J4_1_J4_2 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_447" depart="2794.75">
        <walk edges="J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L" />
    </person>
    <person id="ped_448" depart="2801.00">
        <walk edges="J5_0_J4_0 J5_1_J5_0 J5_2_J5_1 J5_3_J5_2" />
    </person>
    <person id="ped_449" depart="2807.25">
        <walk edges="J1_1_J2_1 J1_1_J2_1.L J3_1_J2_1.L J3_1_J2_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_450" depart="2813.50">
        <walk edges="J1_1_J1_2 J1_0_J1_1 J2_0_J1_0 J3_0_J2_0 J4_0_J3_0 J5_0_J4_0" />
    </person>
    <person id="ped_451" depart="2819.75">
        <walk edges="J0_1_J1_1.L J0_1_J1_1 J0_2_J0_1.L J0_2_J0_1 J0_3_J0_2.L" />
    </person>
    <person id="ped_452" depart="2826.00">
        <walk edges="J4_0_J3_0 J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0" />
    </person>
    <person id="ped_453" depart="2832.25">
        <walk edges="J5_0_J5_1.L J5_1_J5_2 J5_1_J5_2.L J5_2_J4_2 J5_2_J4_2.L J4_3_J4_2" />
    </person>
    <person id="ped_454" depart="2838.50">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_0_J1_1" />
    </person>
    <person id="ped_455" depart="2844.75">
        <walk edges="J3_3_J3_2 J3_3_J4_3 J4_2_J4_3 J5_2_J4_2.L J5_2_J4_2 J5_1_J5_2.L" />
    </person>
    <person id="ped_456" depart="2851.00">
        <walk edges="J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </person>
    <person id="ped_457" depart="2857.25">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 J1_1_J1_2 J1_0_J1_1 J2_0_J1_0 J2_0_J3_0" />
    </person>
    <person id="ped_458" depart="2863.50">
        <walk edges="J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J1_1_J2_1.L J1_1_J2_1" />
    </person>
    <person id="ped_459" depart="2869.75">
        <walk edges="J3_2_J4_2 J4_2_J3_2.L J4_2_J3_2" />
    </person>
    <person id="ped_460" depart="2876.00">
        <walk edges="J2_1_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_461" depart="2882.25">
        <walk edges="J5_0_J4_0 J5_1_J5_0 J4_1_J5_1.L J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J3_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_462" depart="2888.50">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_1_J2_2.L J2_1_J2_2 J2_0_J2_1.L" />
    </person>
    <person id="ped_463" depart="2894.75">
        <walk edges="J5_1_J5_2 J5_1_J4_1 J4_2_J4_1 J3_2_J4_2.L" />
    </person>
    <person id="ped_464" depart="2901.00">
        <walk edges="J1_3_J2_3 J2_3_J3_3 J3_2_J3_3.L J3_2_J3_3" />
    </person>
    <person id="ped_465" depart="2907.25">
        <walk edges="J0_2_J1_2 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J3_3_J2_3.L J3_3_J2_3 J4_3_J3_3.L J4_3_J3_3 J5_3_J4_3" />
    </person>
    <person id="ped_466" depart="2913.50">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_1_J3_1 J2_1_J3_1.L J3_1_J3_0 J3_1_J3_0.L J3_0_J4_0" />
    </person>
    <person id="ped_467" depart="2919.75">
        <walk edges="J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J1_1_J1_0 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_468" depart="2926.00">
        <walk edges="J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1 J3_0_J2_0 J2_0_J1_0" />
    </person>
    <person id="ped_469" depart="2932.25">
        <walk edges="J1_2_J2_2.L J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L" />
    </person>
    <person id="ped_470" depart="2938.50">
        <walk edges="J0_2_J1_2 J1_1_J1_2 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_471" depart="2944.75">
        <walk edges="J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_472" depart="2951.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J5_1_J4_1 J5_0_J5_1.L J5_0_J5_1" />
    </person>
    <person id="ped_473" depart="2957.25">
        <walk edges="J5_3_J4_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_474" depart="2963.50">
        <walk edges="J2_2_J3_2.L J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1.L" />
    </person>
    <person id="ped_475" depart="2969.75">
        <walk edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_2" />
    </person>
    <person id="ped_476" depart="2976.00">
        <walk edges="J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_477" depart="2982.25">
        <walk edges="J2_1_J2_0.L J2_1_J2_0 J3_1_J2_1.L J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_478" depart="2988.50">
        <walk edges="J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J3_0_J3_1.L J3_0_J3_1" />
    </person>
    <person id="ped_479" depart="2994.75">
        <walk edges="J3_0_J2_0 J3_1_J3_0.L J3_1_J3_0 J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J4_3_J3_3.L J4_3_J3_3" />
    </person>
    <person id="ped_480" depart="3001.00">
        <walk edges="J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L J3_1_J3_2 J3_0_J3_1.L" />
    </person>
    <person id="ped_481" depart="3007.25">
        <walk edges="J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1 J1_1_J0_1 J1_1_J0_1.L" />
    </person>
    <person id="ped_482" depart="3013.50">
        <walk edges="J4_1_J5_1.L J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_1_J0_1" />
    </person>
    <person id="ped_483" depart="3019.75">
        <walk edges="J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </person>
    <person id="ped_484" depart="3026.00">
        <walk edges="J2_2_J2_3.L J2_2_J2_3 J3_2_J2_2.L J3_2_J2_2 J3_2_J3_1 J3_2_J3_1.L J4_1_J3_1.L J4_1_J3_1 J4_1_J5_1" />
    </person>
    <person id="ped_485" depart="3032.25">
        <walk edges="J4_1_J5_1.L J4_1_J5_1 J4_2_J4_1 J4_2_J3_2" />
    </person>
    <person id="ped_486" depart="3038.50">
        <walk edges="J1_2_J1_1 J2_2_J1_2 J2_3_J2_2.L" />
    </person>
    <person id="ped_487" depart="3044.75">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J3_2 J2_2_J3_2.L J3_1_J3_2.L J3_1_J3_2" />
    </person>
    <person id="ped_488" depart="3051.00">
        <walk edges="J2_3_J3_3 J2_3_J2_2 J2_3_J2_2.L J2_2_J1_2 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_489" depart="3057.25">
        <walk edges="J3_1_J4_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J4_3" />
    </person>
    <person id="ped_490" depart="3063.50">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J5_3" />
    </person>
    <person id="ped_491" depart="3069.75">
        <walk edges="J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </person>
    <person id="ped_492" depart="3076.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J2_3 J2_2_J2_3.L J2_3_J3_3" />
    </person>
    <person id="ped_493" depart="3082.25">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J4_2_J3_2.L" />
    </person>
    <person id="ped_494" depart="3088.50">
        <walk edges="J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_0_J5_1.L" />
    </person>
    <person id="ped_495" depart="3094.75">
        <walk edges="J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </person>
    <person id="ped_496" depart="3101.00">
        <walk edges="J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </person>
    <person id="ped_497" depart="3107.25">
        <walk edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L J2_0_J3_0" />
    </person>
    <person id="ped_498" depart="3113.50">
        <walk edges="J3_2_J3_1 J3_2_J3_1.L J3_0_J3_1.L" />
    </person>
    <person id="ped_499" depart="3119.75">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J3_3_J2_3.L J3_3_J2_3 J3_2_J3_3.L J3_2_J3_3 J3_1_J3_2.L" />
    </person>
    <person id="ped_500" depart="3126.00">
        <walk edges="J0_2_J1_2 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J4_2_J4_3" />
    </person>
    <person id="ped_501" depart="3132.25">
        <walk edges="J1_1_J0_1.L J1_1_J0_1 J1_1_J1_2 J1_2_J2_2 J1_2_J2_2.L" />
    </person>
    <person id="ped_502" depart="3138.50">
        <walk edges="J1_1_J0_1 J1_2_J1_1 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J3_3_J2_3.L" />
    </person>
    <person id="ped_503" depart="3144.75">
        <walk edges="J4_2_J5_2 J4_1_J4_2 J4_1_J5_1 J4_1_J5_1.L" />
    </person>
    <person id="ped_504" depart="3151.00">
        <walk edges="J0_2_J0_1 J0_2_J1_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1" />
    </person>
    <person id="ped_505" depart="3157.25">
        <walk edges="J2_1_J2_2 J2_1_J2_2.L J1_2_J2_2.L J1_2_J2_2 J1_2_J0_2" />
    </person>
    <person id="ped_506" depart="3163.50">
        <walk edges="J5_2_J5_1 J5_1_J4_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_507" depart="3169.75">
        <walk edges="J2_3_J2_2.L J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J4_1_J4_2" />
    </person>
    <person id="ped_508" depart="3176.00">
        <walk edges="J5_3_J4_3 J5_2_J5_3 J5_1_J5_2.L J5_1_J5_2 J5_0_J5_1.L J5_0_J5_1 J4_0_J5_0 J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_509" depart="3182.25">
        <walk edges="J2_2_J3_2.L J3_1_J3_2.L J3_1_J3_2 J4_1_J3_1.L J4_1_J3_1" />
    </person>
    <person id="ped_510" depart="3188.50">
        <walk edges="J0_1_J1_1 J0_1_J1_1.L J1_2_J1_1" />
    </person>
    <person id="ped_511" depart="3194.75">
        <walk edges="J5_0_J5_1 J4_0_J5_0 J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0" />
    </person>
    <person id="ped_512" depart="3201.00">
        <walk edges="J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_3" />
    </person>
    <person id="ped_513" depart="3207.25">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J2_2_J1_2 J3_2_J2_2.L J3_2_J2_2 J4_2_J3_2.L J4_2_J3_2 J5_2_J4_2.L J5_2_J4_2 J5_3_J5_2" />
    </person>
    <person id="ped_514" depart="3213.50">
        <walk edges="J1_2_J0_2.L J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L" />
    </person>
    <person id="ped_515" depart="3219.75">
        <walk edges="J3_1_J2_1.L J2_2_J2_1.L J2_2_J2_1 J1_2_J2_2.L J1_2_J2_2" />
    </person>
    <person id="ped_516" depart="3226.00">
        <walk edges="J2_2_J3_2.L J3_2_J4_2 J3_2_J4_2.L J4_2_J5_2 J4_2_J5_2.L J5_1_J5_2.L J5_1_J5_2" />
    </person>
    <person id="ped_517" depart="3232.25">
        <walk edges="J5_2_J5_3 J5_2_J4_2 J5_2_J4_2.L J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2" />
    </person>
    <person id="ped_518" depart="3238.50">
        <walk edges="J0_1_J1_1 J0_1_J1_1.L J1_2_J1_1 J2_2_J1_2" />
    </person>
    <person id="ped_519" depart="3244.75">
        <walk edges="J3_2_J3_3.L J3_2_J3_3 J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1" />
    </person>
    <person id="ped_520" depart="3251.00">
        <walk edges="J2_1_J2_0 J2_1_J2_2 J2_1_J2_2.L J3_2_J2_2.L J3_2_J2_2 J3_3_J3_2.L J3_3_J3_2" />
    </person>
    <person id="ped_521" depart="3257.25">
        <walk edges="J4_3_J4_2 J3_2_J4_2.L J3_2_J4_2 J3_1_J3_2.L" />
    </person>
    <person id="ped_522" depart="3263.50">
        <walk edges="J5_0_J4_0 J5_1_J5_0 J4_1_J5_1.L J4_1_J5_1 J4_1_J3_1 J4_1_J3_1.L J3_2_J3_1.L J3_2_J3_1 J2_2_J3_2.L" />
    </person>
    <person id="ped_523" depart="3269.75">
        <walk edges="J2_1_J3_1.L J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L J3_3_J3_2 J4_3_J3_3.L J4_3_J3_3" />
    </person>
    <person id="ped_524" depart="3276.00">
        <walk edges="J2_1_J3_1 J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L" />
    </person>
    <person id="ped_525" depart="3282.25">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J1_2_J2_2.L J2_2_J2_1 J2_2_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_526" depart="3288.50">
        <walk edges="J1_1_J1_0 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L" />
    </person>
    <person id="ped_527" depart="3294.75">
        <walk edges="J1_2_J0_2 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J1_3" />
    </person>
    <person id="ped_528" depart="3301.00">
        <walk edges="J2_0_J3_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J2_2 J2_1_J2_2.L J2_2_J3_2" />
    </person>
    <person id="ped_529" depart="3307.25">
        <walk edges="J5_3_J5_2 J4_3_J5_3 J4_3_J3_3 J4_3_J3_3.L J3_3_J2_3" />
    </person>
    <person id="ped_530" depart="3313.50">
        <walk edges="J4_3_J4_2 J3_2_J4_2.L J3_2_J4_2 J2_2_J3_2.L J2_2_J3_2 J2_2_J2_1 J2_2_J2_1.L J1_1_J2_1.L" />
    </person>
    <person id="ped_531" depart="3319.75">
        <walk edges="J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J0_1_J1_1.L J0_1_J1_1 J0_2_J0_1.L" />
    </person>
    <person id="ped_532" depart="3326.00">
        <walk edges="J3_3_J2_3.L J2_2_J2_3.L J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2" />
    </person>
    <person id="ped_533" depart="3332.25">
        <walk edges="J1_3_J2_3 J0_3_J1_3 J0_2_J0_3 J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </person>
    <person id="ped_534" depart="3338.50">
        <walk edges="J1_1_J1_0 J0_1_J1_1.L J0_1_J1_1 J0_2_J0_1.L J0_2_J0_1 J0_3_J0_2.L J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="ped_535" depart="3344.75">
        <walk edges="J2_1_J3_1.L J3_1_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </person>
    <person id="ped_536" depart="3351.00">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_537" depart="3357.25">
        <walk edges="J5_1_J5_2.L J5_1_J5_2 J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J2_1_J2_0 J2_1_J2_0.L" />
    </person>
    <person id="ped_538" depart="3363.50">
        <walk edges="J5_0_J5_1.L J5_0_J5_1 J4_0_J5_0 J3_0_J4_0 J2_0_J3_0.L J2_0_J3_0 J1_0_J2_0.L J1_0_J2_0 J0_0_J1_0 J0_1_J0_0" />
    </person>
    <person id="ped_539" depart="3369.75">
        <walk edges="J2_0_J3_0.L J3_1_J3_0.L J3_1_J3_0 J2_1_J3_1.L J2_1_J3_1" />
    </person>
    <person id="ped_540" depart="3376.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2.L J1_2_J0_2 J1_1_J1_2 J1_0_J1_1 J2_0_J1_0 J3_0_J2_0 J4_0_J3_0 J5_0_J4_0" />
    </person>
    <person id="ped_541" depart="3382.25">
        <walk edges="J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J4_1_J3_1.L J4_1_J3_1 J4_1_J5_1" />
    </person>
    <person id="ped_542" depart="3388.50">
        <walk edges="J3_0_J3_1.L J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J0_1_J1_1.L" />
    </person>
    <person id="ped_543" depart="3394.75">
        <walk edges="J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J1_2_J1_1" />
    </person>
    <person id="ped_544" depart="3401.00">
        <walk edges="J0_1_J1_1 J0_1_J1_1.L J1_1_J1_0 J1_0_J2_0 J1_0_J2_0.L" />
    </person>
    <person id="ped_545" depart="3407.25">
        <walk edges="J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J1_1_J2_1.L J1_1_J2_1 J0_1_J1_1.L J0_1_J1_1 J0_1_J0_2" />
    </person>
    <person id="ped_546" depart="3413.50">
        <walk edges="J2_0_J3_0 J2_1_J2_0.L J2_1_J2_0 J2_2_J2_1.L" />
    </person>
    <person id="ped_547" depart="3419.75">
        <walk edges="J3_1_J2_1 J3_1_J2_1.L J2_1_J1_1 J2_1_J1_1.L J1_0_J1_1" />
    </person>
    <person id="ped_548" depart="3426.00">
        <walk edges="J3_3_J3_2.L J3_3_J3_2 J2_3_J3_3 J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_549" depart="3432.25">
        <walk edges="J4_0_J3_0 J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_550" depart="3438.50">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J2_1 J1_1_J2_1.L" />
    </person>
    <person id="ped_551" depart="3444.75">
        <walk edges="J2_0_J1_0 J2_0_J2_1 J2_0_J2_1.L J2_1_J3_1 J2_1_J3_1.L J3_2_J3_1.L J3_2_J3_1 J3_3_J3_2.L" />
    </person>
    <person id="ped_552" depart="3451.00">
        <walk edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L" />
    </person>
    <person id="ped_553" depart="3457.25">
        <walk edges="J1_2_J0_2 J1_2_J1_1 J0_1_J1_1.L J0_1_J1_1" />
    </person>
    <person id="ped_554" depart="3463.50">
        <walk edges="J0_1_J0_0 J1_1_J0_1.L J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J3_2_J3_1.L" />
    </person>
    <person id="ped_555" depart="3469.75">
        <walk edges="J3_1_J3_0.L J3_1_J3_0 J4_1_J3_1.L J4_1_J3_1 J4_2_J4_1" />
    </person>
    <person id="ped_556" depart="3476.00">
        <walk edges="J5_2_J5_3 J5_1_J5_2.L J5_1_J5_2 J4_1_J5_1.L J4_1_J5_1 J3_1_J4_1 J2_1_J3_1.L J2_1_J3_1 J2_0_J2_1.L" />
    </person>
    <person id="ped_557" depart="3482.25">
        <walk edges="J3_2_J4_2.L J4_2_J4_1 J4_1_J5_1 J4_1_J5_1.L J5_1_J5_0" />
    </person>
    <person id="ped_558" depart="3488.50">
        <walk edges="J1_2_J0_2 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J3_3_J2_3.L" />
    </person>
    <person id="ped_559" depart="3494.75">
        <walk edges="J3_2_J4_2 J3_2_J4_2.L J5_2_J4_2.L" />
    </person>
    <person id="ped_560" depart="3501.00">
        <walk edges="J4_3_J4_2 J4_2_J3_2 J4_2_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J1_1" />
    </person>
    <person id="ped_561" depart="3507.25">
        <walk edges="J3_2_J3_1.L J3_2_J3_1 J2_2_J3_2.L J2_2_J3_2 J1_2_J2_2.L J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_562" depart="3513.50">
        <walk edges="J2_2_J2_3 J2_1_J2_2.L J2_1_J2_2 J2_1_J3_1 J2_1_J3_1.L" />
    </person>
    <person id="ped_563" depart="3519.75">
        <walk edges="J0_2_J0_1 J0_2_J0_1.L J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J3_1" />
    </person>
    <person id="ped_564" depart="3526.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1.L J2_2_J2_1 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3" />
    </person>
    <person id="ped_565" depart="3532.25">
        <walk edges="J2_0_J1_0 J1_1_J1_0 J1_1_J0_1" />
    </person>
    <person id="ped_566" depart="3538.50">
        <walk edges="J1_1_J0_1.L J1_1_J0_1 J2_1_J1_1.L J2_1_J1_1 J3_1_J2_1.L J3_1_J2_1 J3_1_J3_2 J3_1_J3_2.L J3_2_J4_2" />
    </person>
    <person id="ped_567" depart="3544.75">
        <walk edges="J1_2_J1_1 J0_2_J1_2 J0_3_J0_2.L J0_3_J0_2" />
    </person>
    <person id="ped_568" depart="3551.00">
        <walk edges="J1_0_J2_0.L J2_0_J3_0 J2_0_J3_0.L J3_0_J3_1 J3_0_J3_1.L J3_1_J3_2" />
    </person>
    <person id="ped_569" depart="3557.25">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J3_1 J3_2_J3_1.L J3_1_J2_1 J3_1_J2_1.L" />
    </person>
    <person id="ped_570" depart="3563.50">
        <walk edges="J3_3_J3_2 J3_3_J3_2.L J3_2_J2_2 J3_2_J2_2.L J2_2_J1_2 J1_2_J0_2 J1_2_J0_2.L J0_2_J0_1 J0_2_J0_1.L J0_1_J0_0" />
    </person>
    <person id="ped_571" depart="3569.75">
        <walk edges="J0_2_J0_1 J1_2_J0_2.L J1_2_J0_2 J2_2_J1_2" />
    </person>
    <person id="ped_572" depart="3576.00">
        <walk edges="J0_1_J1_1.L J1_2_J1_1 J2_2_J1_2 J2_3_J2_2.L J2_3_J2_2 J2_3_J3_3" />
    </person>
    <person id="ped_573" depart="3582.25">
        <walk edges="J3_1_J3_2.L J3_2_J3_3 J3_2_J3_3.L J3_3_J2_3 J3_3_J2_3.L J2_3_J1_3" />
    </person>
    <person id="ped_574" depart="3588.50">
        <walk edges="J0_1_J0_0 J0_1_J1_1 J0_1_J1_1.L J1_1_J2_1 J1_1_J2_1.L J2_1_J2_0" />
    </person>
    <person id="ped_575" depart="3594.75">
        <walk edges="J5_0_J5_1 J4_0_J5_0 J3_0_J4_0 J3_1_J3_0.L" />
    </person>
</routes>
