<routes>
    <person id="initped_0" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1 J3_1_J4_1 J4_2_J4_1 J3_2_J4_2" />
    </person>
    <person id="initped_1" depart="0.00" departPos="random">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2" />
    </person>
    <person id="initped_10" depart="0.00" departPos="random">
        <walk edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J4_1_J3_1 J4_2_J4_1" />
    </person>
    <person id="initped_11" depart="0.00" departPos="random">
        <walk edges="J3_1_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </person>
    <person id="initped_12" depart="0.00" departPos="random">
        <walk edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </person>
    <person id="initped_13" depart="0.00" departPos="random">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="initped_14" depart="0.00" departPos="random">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J3_1_J3_0" />
    </person>
    <person id="initped_15" depart="0.00" departPos="random">
        <walk edges="J4_0_J3_0 J3_0_J3_1 J3_1_J2_1 J2_1_J2_2" />
    </person>
    <person id="initped_16" depart="0.00" departPos="random">
        <walk edges="J3_2_J2_2 J1_2_J2_2 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="initped_17" depart="0.00" departPos="random">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J4_0_J4_1 J3_0_J4_0 J2_0_J3_0 J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="initped_18" depart="0.00" departPos="random">
        <walk edges="J3_2_J4_2 J4_2_J4_1 J4_0_J4_1" />
    </person>
    <person id="initped_19" depart="0.00" departPos="random">
        <walk edges="J0_0_J0_1 J1_1_J0_1 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2" />
    </person>
    <person id="initped_2" depart="0.00" departPos="random">
        <walk edges="J4_1_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="initped_20" depart="0.00" departPos="random">
        <walk edges="J0_3_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_2_J4_3" />
    </person>
    <person id="initped_21" depart="0.00" departPos="random">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J2_2_J3_2 J3_2_J4_2" />
    </person>
    <person id="initped_22" depart="0.00" departPos="random">
        <walk edges="J2_2_J2_1 J3_2_J2_2 J3_3_J3_2 J3_3_J2_3" />
    </person>
    <person id="initped_23" depart="0.00" departPos="random">
        <walk edges="J0_2_J0_1 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </person>
    <person id="initped_24" depart="0.00" departPos="random">
        <walk edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </person>
    <person id="initped_25" depart="0.00" departPos="random">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3" />
    </person>
    <person id="initped_26" depart="0.00" departPos="random">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J4_1_J3_1 J4_2_J4_1 J4_2_J3_2" />
    </person>
    <person id="initped_27" depart="0.00" departPos="random">
        <walk edges="J1_2_J2_2 J3_2_J2_2 J4_2_J3_2" />
    </person>
    <person id="initped_28" depart="0.00" departPos="random">
        <walk edges="J1_2_J1_3 J0_3_J1_3" />
    </person>
    <person id="initped_29" depart="0.00" departPos="random">
        <walk edges="J0_1_J1_1 J0_2_J0_1 J0_3_J0_2" />
    </person>
    <person id="initped_3" depart="0.00" departPos="random">
        <walk edges="J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J4_2_J3_2" />
    </person>
    <person id="initped_30" depart="0.00" departPos="random">
        <walk edges="J3_1_J4_1 J4_2_J4_1 J4_3_J4_2" />
    </person>
    <person id="initped_4" depart="0.00" departPos="random">
        <walk edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </person>
    <person id="initped_5" depart="0.00" departPos="random">
        <walk edges="J3_3_J4_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J0_2_J1_2" />
    </person>
    <person id="initped_6" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1 J2_1_J3_1 J1_1_J2_1 J1_1_J0_1 J0_1_J0_2 J0_2_J0_3" />
    </person>
    <person id="initped_7" depart="0.00" departPos="random">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J4_0_J3_0 J4_1_J4_0" />
    </person>
    <person id="initped_8" depart="0.00" departPos="random">
        <walk edges="J4_3_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </person>
    <person id="initped_9" depart="0.00" departPos="random">
        <walk edges="J1_1_J2_1 J3_1_J2_1 J4_1_J3_1 J4_2_J4_1 J4_2_J4_3" />
    </person>
    <person id="ped_0" depart="1.00">
        <walk edges="J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0 J4_0_J3_0" />
    </person>
    <person id="ped_1" depart="11.00">
        <walk edges="J0_0_J0_1 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_2" depart="21.00">
        <walk edges="J2_1_J2_2 J2_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_3" depart="31.00">
        <walk edges="J1_3_J1_2 J2_3_J1_3 J3_3_J2_3" />
    </person>
    <person id="ped_4" depart="41.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2 J3_3_J4_3" />
    </person>
    <person id="ped_5" depart="51.00">
        <walk edges="J3_2_J3_3 J2_2_J3_2 J2_1_J2_2 J1_1_J2_1 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_6" depart="61.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J2_2_J3_2" />
    </person>
    <person id="ped_7" depart="71.00">
        <walk edges="J3_3_J4_3 J3_2_J3_3 J2_2_J3_2 J2_1_J2_2 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_8" depart="81.00">
        <walk edges="J3_3_J4_3 J4_3_J4_2 J4_2_J4_1 J3_1_J4_1" />
    </person>
    <person id="ped_9" depart="91.00">
        <walk edges="J4_0_J4_1 J4_1_J3_1 J3_1_J2_1 J2_1_J2_2 J1_2_J2_2" />
    </person>
    <person id="ped_10" depart="101.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2 J2_2_J1_2 J3_2_J2_2 J3_2_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_11" depart="111.00">
        <walk edges="J3_3_J4_3 J3_2_J3_3 J2_2_J3_2 J2_1_J2_2 J2_1_J1_1" />
    </person>
    <person id="ped_12" depart="121.00">
        <walk edges="J0_2_J0_1 J0_0_J0_1 J1_0_J0_0" />
    </person>
    <person id="ped_13" depart="131.00">
        <walk edges="J3_0_J4_0 J3_1_J3_0 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_14" depart="141.00">
        <walk edges="J4_2_J4_3 J4_3_J3_3 J2_3_J3_3" />
    </person>
    <person id="ped_15" depart="151.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_16" depart="161.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J2_2_J1_2 J3_2_J2_2 J3_2_J4_2 J4_2_J4_1" />
    </person>
    <person id="ped_17" depart="171.00">
        <walk edges="J4_2_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </person>
    <person id="ped_18" depart="181.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="ped_19" depart="191.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J2_1_J3_1 J2_2_J2_1 J1_2_J2_2 J1_2_J0_2" />
    </person>
    <person id="ped_20" depart="201.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2 J0_1_J0_2 J0_1_J1_1" />
    </person>
    <person id="ped_21" depart="211.00">
        <walk edges="J4_1_J4_0 J3_1_J4_1 J2_1_J3_1 J2_2_J2_1" />
    </person>
    <person id="ped_22" depart="221.00">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_23" depart="231.00">
        <walk edges="J1_2_J0_2 J0_1_J0_2 J0_0_J0_1 J1_0_J0_0" />
    </person>
    <person id="ped_24" depart="241.00">
        <walk edges="J2_1_J3_1 J2_2_J2_1 J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_25" depart="251.00">
        <walk edges="J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J4_1_J3_1" />
    </person>
    <person id="ped_26" depart="261.00">
        <walk edges="J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1 J0_0_J0_1" />
    </person>
    <person id="ped_27" depart="271.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J0_1_J1_1 J0_0_J0_1" />
    </person>
    <person id="ped_28" depart="281.00">
        <walk edges="J1_2_J1_3 J2_2_J1_2 J3_2_J2_2 J4_2_J3_2 J4_1_J4_2" />
    </person>
    <person id="ped_29" depart="291.00">
        <walk edges="J3_0_J3_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </person>
    <person id="ped_30" depart="301.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J2_2_J1_2 J3_2_J2_2 J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_31" depart="311.00">
        <walk edges="J0_1_J0_0 J0_0_J1_0 J2_0_J1_0" />
    </person>
    <person id="ped_32" depart="321.00">
        <walk edges="J3_2_J4_2 J3_3_J3_2 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_33" depart="331.00">
        <walk edges="J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_34" depart="341.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2" />
    </person>
    <person id="ped_35" depart="351.00">
        <walk edges="J2_1_J1_1 J2_1_J3_1 J3_1_J3_0 J4_0_J3_0" />
    </person>
    <person id="ped_36" depart="361.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J2_2_J1_2" />
    </person>
    <person id="ped_37" depart="371.00">
        <walk edges="J2_0_J1_0 J1_1_J1_0 J0_1_J1_1" />
    </person>
    <person id="ped_38" depart="381.00">
        <walk edges="J3_2_J4_2 J2_2_J3_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_39" depart="391.00">
        <walk edges="J2_1_J3_1 J2_1_J2_2 J3_2_J2_2 J3_3_J3_2" />
    </person>
    <person id="ped_40" depart="401.00">
        <walk edges="J0_3_J1_3 J0_2_J0_3 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </person>
    <person id="ped_41" depart="411.00">
        <walk edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_42" depart="421.00">
        <walk edges="J1_3_J0_3 J0_3_J0_2 J0_1_J0_2 J1_1_J0_1" />
    </person>
    <person id="ped_43" depart="431.00">
        <walk edges="J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_2_J4_1" />
    </person>
    <person id="ped_44" depart="441.00">
        <walk edges="J1_1_J0_1 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_45" depart="451.00">
        <walk edges="J2_1_J2_2 J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_46" depart="461.00">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_2_J1_3" />
    </person>
    <person id="ped_47" depart="471.00">
        <walk edges="J3_1_J2_1 J4_1_J3_1 J4_2_J4_1 J4_2_J4_3 J4_3_J3_3" />
    </person>
    <person id="ped_48" depart="481.00">
        <walk edges="J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_3_J1_2" />
    </person>
    <person id="ped_49" depart="491.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J2_1_J3_1 J2_2_J2_1 J1_2_J2_2 J1_2_J1_3" />
    </person>
    <person id="ped_50" depart="501.00">
        <walk edges="J1_3_J2_3 J1_2_J1_3 J2_2_J1_2 J2_1_J2_2 J2_1_J3_1" />
    </person>
    <person id="ped_51" depart="511.00">
        <walk edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_52" depart="521.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3" />
    </person>
    <person id="ped_53" depart="531.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J2_2_J1_2 J3_2_J2_2" />
    </person>
    <person id="ped_54" depart="541.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J2_2_J1_2 J3_2_J2_2 J3_2_J4_2 J4_2_J4_1" />
    </person>
    <person id="ped_55" depart="551.00">
        <walk edges="J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_56" depart="561.00">
        <walk edges="J1_0_J0_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J4_1_J3_1 J4_2_J4_1 J4_2_J4_3" />
    </person>
    <person id="ped_57" depart="571.00">
        <walk edges="J0_2_J0_1 J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="ped_58" depart="581.00">
        <walk edges="J0_2_J1_2 J1_2_J2_2 J2_1_J2_2 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="ped_59" depart="591.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J2_1_J3_1 J2_2_J2_1 J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_60" depart="601.00">
        <walk edges="J3_0_J3_1 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1 J0_2_J0_1" />
    </person>
    <person id="ped_61" depart="611.00">
        <walk edges="J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0" />
    </person>
    <person id="ped_62" depart="621.00">
        <walk edges="J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_1_J4_2" />
    </person>
    <person id="ped_63" depart="631.00">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_64" depart="641.00">
        <walk edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_65" depart="651.00">
        <walk edges="J4_1_J4_2 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1" />
    </person>
    <person id="ped_66" depart="661.00">
        <walk edges="J3_1_J4_1 J4_2_J4_1 J3_2_J4_2 J3_3_J3_2" />
    </person>
    <person id="ped_67" depart="671.00">
        <walk edges="J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </person>
    <person id="ped_68" depart="681.00">
        <walk edges="J4_2_J3_2 J4_2_J4_1 J3_1_J4_1 J3_0_J3_1 J2_0_J3_0" />
    </person>
    <person id="ped_69" depart="691.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </person>
    <person id="ped_70" depart="701.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2" />
    </person>
    <person id="ped_71" depart="711.00">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J3_2_J2_2 J3_3_J3_2 J3_3_J4_3" />
    </person>
    <person id="ped_72" depart="721.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_73" depart="731.00">
        <walk edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_74" depart="741.00">
        <walk edges="J4_1_J3_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_75" depart="751.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J4_0_J4_1 J3_0_J4_0 J2_0_J3_0" />
    </person>
    <person id="ped_76" depart="761.00">
        <walk edges="J4_2_J3_2 J2_2_J3_2 J2_1_J2_2 J1_1_J2_1 J1_0_J1_1 J0_0_J1_0" />
    </person>
    <person id="ped_77" depart="771.00">
        <walk edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_78" depart="781.00">
        <walk edges="J3_0_J4_0 J3_1_J3_0 J2_1_J3_1 J2_2_J2_1" />
    </person>
    <person id="ped_79" depart="791.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_2_J0_3 J0_3_J1_3" />
    </person>
    <person id="ped_80" depart="801.00">
        <walk edges="J1_3_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </person>
    <person id="ped_81" depart="811.00">
        <walk edges="J3_2_J3_3 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="ped_82" depart="821.00">
        <walk edges="J2_1_J3_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_83" depart="831.00">
        <walk edges="J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J2_2_J2_1" />
    </person>
    <person id="ped_84" depart="841.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J1_1_J0_1 J2_1_J1_1 J2_2_J2_1" />
    </person>
    <person id="ped_85" depart="851.00">
        <walk edges="J0_3_J0_2 J0_2_J0_1 J0_1_J1_1 J1_1_J2_1" />
    </person>
    <person id="ped_86" depart="861.00">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3" />
    </person>
    <person id="ped_87" depart="871.00">
        <walk edges="J1_3_J1_2 J1_2_J0_2 J0_1_J0_2 J0_1_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </person>
    <person id="ped_88" depart="881.00">
        <walk edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J1_2_J0_2 J1_3_J1_2 J2_3_J1_3" />
    </person>
    <person id="ped_89" depart="891.00">
        <walk edges="J4_2_J3_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </person>
    <person id="ped_90" depart="901.00">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J1_2_J1_3" />
    </person>
    <person id="ped_91" depart="911.00">
        <walk edges="J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3 J2_3_J1_3" />
    </person>
    <person id="ped_92" depart="921.00">
        <walk edges="J1_0_J0_0 J0_0_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3" />
    </person>
    <person id="ped_93" depart="931.00">
        <walk edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J2_0_J3_0" />
    </person>
    <person id="ped_94" depart="941.00">
        <walk edges="J1_3_J2_3 J2_3_J3_3 J3_3_J4_3 J4_3_J4_2" />
    </person>
    <person id="ped_95" depart="951.00">
        <walk edges="J3_2_J2_2 J4_2_J3_2 J4_1_J4_2 J4_0_J4_1 J3_0_J4_0" />
    </person>
    <person id="ped_96" depart="961.00">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_3_J1_2" />
    </person>
    <person id="ped_97" depart="971.00">
        <walk edges="J3_1_J2_1 J4_1_J3_1 J4_2_J4_1 J4_2_J4_3 J4_3_J3_3" />
    </person>
    <person id="ped_98" depart="981.00">
        <walk edges="J0_3_J0_2 J0_2_J1_2 J1_2_J2_2 J2_1_J2_2 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="ped_99" depart="991.00">
        <walk edges="J1_3_J1_2 J1_2_J0_2 J0_1_J0_2" />
    </person>
    <person id="ped_100" depart="1001.00">
        <walk edges="J0_1_J0_0 J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2" />
    </person>
    <person id="ped_101" depart="1011.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J2_2_J1_2 J3_2_J2_2" />
    </person>
    <person id="ped_102" depart="1021.00">
        <walk edges="J0_2_J0_1 J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="ped_103" depart="1031.00">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </person>
    <person id="ped_104" depart="1041.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_0_J1_1 J1_0_J2_0" />
    </person>
    <person id="ped_105" depart="1051.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_2_J3_3 J4_2_J3_2" />
    </person>
    <person id="ped_106" depart="1061.00">
        <walk edges="J0_3_J1_3 J1_2_J1_3 J2_2_J1_2 J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_107" depart="1071.00">
        <walk edges="J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </person>
    <person id="ped_108" depart="1081.00">
        <walk edges="J3_1_J2_1 J1_1_J2_1" />
    </person>
    <person id="ped_109" depart="1091.00">
        <walk edges="J4_1_J3_1 J4_2_J4_1 J3_2_J4_2 J3_3_J3_2" />
    </person>
    <person id="ped_110" depart="1101.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_0_J1_1" />
    </person>
    <person id="ped_111" depart="1111.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2 J0_1_J0_2 J1_1_J0_1" />
    </person>
    <person id="ped_112" depart="1121.00">
        <walk edges="J3_1_J3_0 J4_1_J3_1 J4_2_J4_1 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_113" depart="1131.00">
        <walk edges="J0_2_J0_1 J0_1_J1_1 J1_0_J1_1 J2_0_J1_0 J3_0_J2_0" />
    </person>
    <person id="ped_114" depart="1141.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="ped_115" depart="1151.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J2_2_J1_2 J3_2_J2_2 J4_2_J3_2 J4_2_J4_3" />
    </person>
    <person id="ped_116" depart="1161.00">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J4_2_J3_2" />
    </person>
    <person id="ped_117" depart="1171.00">
        <walk edges="J4_2_J4_3 J4_1_J4_2 J4_0_J4_1 J3_0_J4_0 J2_0_J3_0" />
    </person>
    <person id="ped_118" depart="1181.00">
        <walk edges="J4_0_J3_0 J2_0_J3_0 J1_0_J2_0 J0_0_J1_0 J0_1_J0_0" />
    </person>
    <person id="ped_119" depart="1191.00">
        <walk edges="J0_2_J1_2 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_120" depart="1201.00">
        <walk edges="J4_0_J3_0 J3_1_J3_0 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_121" depart="1211.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2 J0_1_J0_2 J0_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_122" depart="1221.00">
        <walk edges="J0_2_J1_2 J0_1_J0_2 J1_1_J0_1 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_123" depart="1231.00">
        <walk edges="J0_3_J1_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3" />
    </person>
    <person id="ped_124" depart="1241.00">
        <walk edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_125" depart="1251.00">
        <walk edges="J2_3_J1_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J3_1_J4_1 J3_0_J3_1" />
    </person>
    <person id="ped_126" depart="1261.00">
        <walk edges="J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </person>
    <person id="ped_127" depart="1271.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1" />
    </person>
    <person id="ped_128" depart="1281.00">
        <walk edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="ped_129" depart="1291.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_1_J2_1 J2_1_J2_2" />
    </person>
    <person id="ped_130" depart="1301.00">
        <walk edges="J4_1_J3_1 J3_1_J2_1 J2_2_J2_1" />
    </person>
    <person id="ped_131" depart="1311.00">
        <walk edges="J3_1_J4_1 J4_2_J4_1 J4_3_J4_2 J3_3_J4_3" />
    </person>
    <person id="ped_132" depart="1321.00">
        <walk edges="J2_1_J2_2 J3_1_J2_1 J4_1_J3_1 J4_0_J4_1" />
    </person>
    <person id="ped_133" depart="1331.00">
        <walk edges="J4_1_J4_2 J3_2_J4_2 J2_2_J3_2 J1_2_J2_2 J0_2_J1_2 J0_3_J0_2" />
    </person>
    <person id="ped_134" depart="1341.00">
        <walk edges="J4_1_J3_1 J3_1_J2_1 J2_2_J2_1 J1_2_J2_2" />
    </person>
    <person id="ped_135" depart="1351.00">
        <walk edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J3_1_J2_1 J4_1_J3_1" />
    </person>
    <person id="ped_136" depart="1361.00">
        <walk edges="J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_0_J0_1" />
    </person>
    <person id="ped_137" depart="1371.00">
        <walk edges="J3_0_J3_1 J3_1_J4_1 J4_2_J4_1 J4_2_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_138" depart="1381.00">
        <walk edges="J4_2_J4_1 J4_1_J3_1 J3_1_J2_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_139" depart="1391.00">
        <walk edges="J1_3_J1_2 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_140" depart="1401.00">
        <walk edges="J4_2_J3_2 J4_1_J4_2 J4_0_J4_1" />
    </person>
    <person id="ped_141" depart="1411.00">
        <walk edges="J2_2_J2_1 J2_2_J3_2 J3_2_J4_2 J4_2_J4_3" />
    </person>
    <person id="ped_142" depart="1421.00">
        <walk edges="J2_2_J2_1 J3_2_J2_2 J3_3_J3_2 J3_3_J2_3" />
    </person>
    <person id="ped_143" depart="1431.00">
        <walk edges="J2_1_J3_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_144" depart="1441.00">
        <walk edges="J4_3_J4_2 J4_1_J4_2 J4_0_J4_1" />
    </person>
    <person id="ped_145" depart="1451.00">
        <walk edges="J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </person>
    <person id="ped_146" depart="1461.00">
        <walk edges="J3_1_J2_1 J4_1_J3_1 J4_2_J4_1 J4_3_J4_2 J3_3_J4_3" />
    </person>
    <person id="ped_147" depart="1471.00">
        <walk edges="J0_2_J0_1 J0_1_J1_1 J1_0_J1_1 J2_0_J1_0 J3_0_J2_0" />
    </person>
    <person id="ped_148" depart="1481.00">
        <walk edges="J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_3_J0_2" />
    </person>
    <person id="ped_149" depart="1491.00">
        <walk edges="J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="ped_150" depart="1501.00">
        <walk edges="J3_1_J4_1 J4_2_J4_1 J3_2_J4_2 J3_3_J3_2" />
    </person>
    <person id="ped_151" depart="1511.00">
        <walk edges="J0_1_J1_1 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2 J4_3_J3_3" />
    </person>
    <person id="ped_152" depart="1521.00">
        <walk edges="J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="ped_153" depart="1531.00">
        <walk edges="J1_2_J2_2 J0_2_J1_2 J0_3_J0_2" />
    </person>
    <person id="ped_154" depart="1541.00">
        <walk edges="J0_2_J0_1 J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_155" depart="1551.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2 J3_3_J4_3" />
    </person>
    <person id="ped_156" depart="1561.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_2_J3_3" />
    </person>
    <person id="ped_157" depart="1571.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J3_1_J4_1 J3_0_J3_1" />
    </person>
    <person id="ped_158" depart="1581.00">
        <walk edges="J4_2_J3_2 J2_2_J3_2 J2_1_J2_2 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_159" depart="1591.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J4_0_J3_0 J4_1_J4_0" />
    </person>
    <person id="ped_160" depart="1601.00">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_161" depart="1611.00">
        <walk edges="J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_162" depart="1621.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2" />
    </person>
    <person id="ped_163" depart="1631.00">
        <walk edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="ped_164" depart="1641.00">
        <walk edges="J0_2_J0_1 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_0_J4_1" />
    </person>
    <person id="ped_165" depart="1651.00">
        <walk edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J3_1_J2_1 J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_166" depart="1661.00">
        <walk edges="J0_2_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_167" depart="1671.00">
        <walk edges="J2_1_J2_2 J2_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_168" depart="1681.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J1_1_J0_1 J2_1_J1_1 J2_2_J2_1" />
    </person>
    <person id="ped_169" depart="1691.00">
        <walk edges="J4_0_J4_1 J3_0_J4_0 J2_0_J3_0 J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1" />
    </person>
    <person id="ped_170" depart="1701.00">
        <walk edges="J2_1_J1_1 J0_1_J1_1 J0_0_J0_1" />
    </person>
    <person id="ped_171" depart="1711.00">
        <walk edges="J4_3_J4_2 J4_2_J4_1 J4_1_J3_1" />
    </person>
    <person id="ped_172" depart="1721.00">
        <walk edges="J2_0_J3_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_173" depart="1731.00">
        <walk edges="J2_2_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J4_0" />
    </person>
    <person id="ped_174" depart="1741.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2 J4_3_J3_3" />
    </person>
    <person id="ped_175" depart="1751.00">
        <walk edges="J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_0" />
    </person>
    <person id="ped_176" depart="1761.00">
        <walk edges="J3_0_J3_1 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="ped_177" depart="1771.00">
        <walk edges="J4_1_J4_0 J3_1_J4_1 J2_1_J3_1" />
    </person>
    <person id="ped_178" depart="1781.00">
        <walk edges="J2_2_J2_1 J1_2_J2_2 J1_3_J1_2 J0_3_J1_3" />
    </person>
    <person id="ped_179" depart="1791.00">
        <walk edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J1_2_J0_2" />
    </person>
    <person id="ped_180" depart="1801.00">
        <walk edges="J0_3_J0_2 J0_1_J0_2" />
    </person>
    <person id="ped_181" depart="1811.00">
        <walk edges="J4_1_J4_0 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_182" depart="1821.00">
        <walk edges="J3_2_J3_3 J4_2_J3_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_183" depart="1831.00">
        <walk edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1 J4_1_J4_0" />
    </person>
    <person id="ped_184" depart="1841.00">
        <walk edges="J0_3_J1_3 J1_2_J1_3 J2_2_J1_2 J3_2_J2_2 J4_2_J3_2" />
    </person>
    <person id="ped_185" depart="1851.00">
        <walk edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J1_2_J0_2 J1_3_J1_2" />
    </person>
    <person id="ped_186" depart="1861.00">
        <walk edges="J2_2_J3_2 J2_2_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_187" depart="1871.00">
        <walk edges="J3_1_J2_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_188" depart="1881.00">
        <walk edges="J2_0_J3_0 J3_0_J2_0 J3_1_J3_0 J4_1_J3_1 J4_2_J4_1 J3_2_J4_2 J3_3_J3_2 J2_3_J3_3" />
    </person>
    <person id="ped_189" depart="1891.00">
        <walk edges="J1_1_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0" />
    </person>
    <person id="ped_190" depart="1901.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J3_1_J4_1 J2_1_J3_1" />
    </person>
    <person id="ped_191" depart="1911.00">
        <walk edges="J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2" />
    </person>
    <person id="ped_192" depart="1921.00">
        <walk edges="J2_0_J3_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J1_2_J0_2 J1_3_J1_2" />
    </person>
    <person id="ped_193" depart="1931.00">
        <walk edges="J4_3_J4_2 J3_2_J4_2 J2_2_J3_2" />
    </person>
    <person id="ped_194" depart="1941.00">
        <walk edges="J4_1_J4_2 J3_2_J4_2 J2_2_J3_2 J1_2_J2_2 J0_2_J1_2 J0_3_J0_2" />
    </person>
    <person id="ped_195" depart="1951.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_196" depart="1961.00">
        <walk edges="J1_2_J1_3 J2_2_J1_2 J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_197" depart="1971.00">
        <walk edges="J2_2_J1_2 J2_2_J2_1 J2_1_J1_1 J0_1_J1_1" />
    </person>
    <person id="ped_198" depart="1981.00">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J1_1_J0_1 J1_0_J1_1 J2_0_J1_0 J2_0_J3_0" />
    </person>
    <person id="ped_199" depart="1991.00">
        <walk edges="J2_2_J2_1 J1_2_J2_2 J1_3_J1_2 J0_3_J1_3" />
    </person>
    <person id="ped_200" depart="2001.00">
        <walk edges="J1_3_J1_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_201" depart="2011.00">
        <walk edges="J3_2_J4_2 J2_2_J3_2 J2_1_J2_2 J1_1_J2_1" />
    </person>
    <person id="ped_202" depart="2021.00">
        <walk edges="J4_1_J4_2 J4_0_J4_1 J3_0_J4_0 J2_0_J3_0 J1_0_J2_0" />
    </person>
    <person id="ped_203" depart="2031.00">
        <walk edges="J2_2_J1_2 J2_1_J2_2 J3_1_J2_1 J3_1_J4_1 J4_1_J4_0" />
    </person>
    <person id="ped_204" depart="2041.00">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J2_3_J3_3 J3_3_J3_2" />
    </person>
    <person id="ped_205" depart="2051.00">
        <walk edges="J4_1_J4_2 J4_1_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J0_1 J0_2_J0_1" />
    </person>
    <person id="ped_206" depart="2061.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_207" depart="2071.00">
        <walk edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_208" depart="2081.00">
        <walk edges="J2_1_J3_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_209" depart="2091.00">
        <walk edges="J1_1_J1_0 J0_1_J1_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </person>
    <person id="ped_210" depart="2101.00">
        <walk edges="J1_2_J1_3 J0_2_J1_2 J0_1_J0_2 J1_1_J0_1 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_211" depart="2111.00">
        <walk edges="J3_0_J3_1 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_212" depart="2121.00">
        <walk edges="J3_1_J3_0 J2_1_J3_1 J2_2_J2_1 J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_213" depart="2131.00">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J2_1 J2_2_J2_1 J1_2_J2_2" />
    </person>
    <person id="ped_214" depart="2141.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J4_0_J4_1 J3_0_J4_0" />
    </person>
    <person id="ped_215" depart="2151.00">
        <walk edges="J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_216" depart="2161.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J4_2_J3_2" />
    </person>
    <person id="ped_217" depart="2171.00">
        <walk edges="J3_2_J3_3 J2_3_J3_3 J1_3_J2_3" />
    </person>
    <person id="ped_218" depart="2181.00">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </person>
    <person id="ped_219" depart="2191.00">
        <walk edges="J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3 J2_3_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_220" depart="2201.00">
        <walk edges="J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_3_J1_2" />
    </person>
    <person id="ped_221" depart="2211.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J2_2_J1_2 J3_2_J2_2" />
    </person>
    <person id="ped_222" depart="2221.00">
        <walk edges="J1_3_J1_2 J2_2_J1_2 J3_2_J2_2 J4_2_J3_2 J4_1_J4_2" />
    </person>
    <person id="ped_223" depart="2231.00">
        <walk edges="J2_0_J1_0 J3_0_J2_0 J3_1_J3_0 J4_1_J3_1 J4_2_J4_1 J3_2_J4_2 J3_3_J3_2 J2_3_J3_3" />
    </person>
    <person id="ped_224" depart="2241.00">
        <walk edges="J1_2_J0_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_225" depart="2251.00">
        <walk edges="J2_1_J2_2 J2_1_J1_1 J1_1_J0_1 J0_2_J0_1" />
    </person>
    <person id="ped_226" depart="2261.00">
        <walk edges="J4_1_J4_2 J3_2_J4_2 J2_2_J3_2 J1_2_J2_2 J0_2_J1_2 J0_3_J0_2" />
    </person>
    <person id="ped_227" depart="2271.00">
        <walk edges="J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_228" depart="2281.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_229" depart="2291.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J4_0_J3_0 J4_1_J4_0" />
    </person>
    <person id="ped_230" depart="2301.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_1_J2_1 J2_1_J2_2" />
    </person>
    <person id="ped_231" depart="2311.00">
        <walk edges="J4_0_J3_0 J4_1_J4_0 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3" />
    </person>
    <person id="ped_232" depart="2321.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J2_2_J1_2 J3_2_J2_2 J4_2_J3_2" />
    </person>
    <person id="ped_233" depart="2331.00">
        <walk edges="J2_1_J2_2 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_234" depart="2341.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_235" depart="2351.00">
        <walk edges="J1_2_J2_2 J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_236" depart="2361.00">
        <walk edges="J3_0_J3_1 J3_1_J2_1 J2_2_J2_1" />
    </person>
    <person id="ped_237" depart="2371.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2" />
    </person>
    <person id="ped_238" depart="2381.00">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3 J4_2_J4_3" />
    </person>
    <person id="ped_239" depart="2391.00">
        <walk edges="J0_3_J1_3 J1_2_J1_3 J2_2_J1_2 J3_2_J2_2 J4_2_J3_2 J4_1_J4_2 J4_0_J4_1" />
    </person>
    <person id="ped_240" depart="2401.00">
        <walk edges="J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_0_J0_1" />
    </person>
    <person id="ped_241" depart="2411.00">
        <walk edges="J3_3_J4_3 J3_3_J3_2 J3_2_J2_2 J2_2_J1_2 J0_2_J1_2 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_242" depart="2421.00">
        <walk edges="J3_0_J4_0 J3_1_J3_0 J2_1_J3_1 J2_2_J2_1 J1_2_J2_2 J1_2_J1_3 J2_3_J1_3" />
    </person>
    <person id="ped_243" depart="2431.00">
        <walk edges="J2_1_J3_1 J4_1_J3_1 J4_2_J4_1" />
    </person>
    <person id="ped_244" depart="2441.00">
        <walk edges="J2_1_J2_2 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_245" depart="2451.00">
        <walk edges="J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </person>
    <person id="ped_246" depart="2461.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J3_1_J4_1 J3_1_J3_0 J3_0_J2_0 J2_0_J1_0" />
    </person>
    <person id="ped_247" depart="2471.00">
        <walk edges="J1_3_J1_2 J2_2_J1_2 J3_2_J2_2 J3_2_J4_2" />
    </person>
    <person id="ped_248" depart="2481.00">
        <walk edges="J3_0_J4_0 J3_1_J3_0 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_249" depart="2491.00">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J4_0_J3_0" />
    </person>
    <person id="ped_250" depart="2501.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2 J4_3_J3_3" />
    </person>
    <person id="ped_251" depart="2511.00">
        <walk edges="J2_2_J2_1 J3_2_J2_2 J4_2_J3_2" />
    </person>
    <person id="ped_252" depart="2521.00">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J4_2_J3_2" />
    </person>
    <person id="ped_253" depart="2531.00">
        <walk edges="J4_1_J3_1 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_254" depart="2541.00">
        <walk edges="J0_1_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_255" depart="2551.00">
        <walk edges="J3_1_J3_0 J2_1_J3_1 J1_1_J2_1 J1_0_J1_1 J1_0_J0_0" />
    </person>
    <person id="ped_256" depart="2561.00">
        <walk edges="J4_3_J4_2 J4_2_J3_2 J3_2_J2_2 J2_2_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </person>
    <person id="ped_257" depart="2571.00">
        <walk edges="J2_3_J1_3 J1_3_J2_3 J1_2_J1_3 J2_2_J1_2 J2_1_J2_2 J2_1_J3_1" />
    </person>
    <person id="ped_258" depart="2581.00">
        <walk edges="J1_2_J1_3 J2_2_J1_2 J2_1_J2_2 J3_1_J2_1 J3_1_J3_0" />
    </person>
    <person id="ped_259" depart="2591.00">
        <walk edges="J2_0_J3_0 J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_260" depart="2601.00">
        <walk edges="J3_3_J2_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_261" depart="2611.00">
        <walk edges="J1_2_J0_2 J1_2_J2_2 J2_2_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_262" depart="2621.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1" />
    </person>
    <person id="ped_263" depart="2631.00">
        <walk edges="J2_2_J1_2 J2_1_J2_2 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_264" depart="2641.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J2_1_J3_1" />
    </person>
    <person id="ped_265" depart="2651.00">
        <walk edges="J2_0_J3_0 J3_0_J2_0 J3_1_J3_0 J4_1_J3_1" />
    </person>
    <person id="ped_266" depart="2661.00">
        <walk edges="J1_0_J0_0 J1_0_J1_1 J1_1_J2_1 J2_1_J3_1 J3_1_J4_1" />
    </person>
    <person id="ped_267" depart="2671.00">
        <walk edges="J1_3_J2_3 J1_2_J1_3 J0_2_J1_2 J0_1_J0_2 J0_1_J0_0 J0_0_J1_0" />
    </person>
    <person id="ped_268" depart="2681.00">
        <walk edges="J1_2_J1_3 J2_2_J1_2 J3_2_J2_2 J3_2_J3_3" />
    </person>
    <person id="ped_269" depart="2691.00">
        <walk edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1" />
    </person>
    <person id="ped_270" depart="2701.00">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J4_3_J3_3" />
    </person>
    <person id="ped_271" depart="2711.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </person>
    <person id="ped_272" depart="2721.00">
        <walk edges="J3_0_J3_1 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="ped_273" depart="2731.00">
        <walk edges="J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J2_2_J2_1" />
    </person>
    <person id="ped_274" depart="2741.00">
        <walk edges="J2_1_J2_2 J1_1_J2_1 J0_1_J1_1 J0_0_J0_1" />
    </person>
    <person id="ped_275" depart="2751.00">
        <walk edges="J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J1_2_J0_2" />
    </person>
    <person id="ped_276" depart="2761.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J4_0_J4_1" />
    </person>
    <person id="ped_277" depart="2771.00">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J1_2_J0_2 J1_3_J1_2" />
    </person>
    <person id="ped_278" depart="2781.00">
        <walk edges="J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_279" depart="2791.00">
        <walk edges="J4_2_J3_2 J2_2_J3_2 J2_1_J2_2 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_280" depart="2801.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J1_2_J2_2 J0_2_J1_2" />
    </person>
    <person id="ped_281" depart="2811.00">
        <walk edges="J3_0_J4_0 J3_1_J3_0 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1" />
    </person>
    <person id="ped_282" depart="2821.00">
        <walk edges="J4_3_J4_2 J3_3_J4_3 J2_3_J3_3" />
    </person>
    <person id="ped_283" depart="2831.00">
        <walk edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_284" depart="2841.00">
        <walk edges="J3_0_J3_1 J3_0_J2_0 J2_0_J1_0 J1_0_J1_1" />
    </person>
    <person id="ped_285" depart="2851.00">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J1_2_J2_2 J3_2_J2_2 J4_2_J3_2 J4_3_J4_2" />
    </person>
    <person id="ped_286" depart="2861.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="ped_287" depart="2871.00">
        <walk edges="J1_2_J1_3 J0_2_J1_2 J0_1_J0_2 J0_0_J0_1 J1_0_J0_0" />
    </person>
    <person id="ped_288" depart="2881.00">
        <walk edges="J4_0_J3_0 J3_1_J3_0 J2_1_J3_1 J2_1_J1_1 J1_1_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_289" depart="2891.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J2_1_J3_1 J2_2_J2_1" />
    </person>
    <person id="ped_290" depart="2901.00">
        <walk edges="J1_1_J0_1 J0_1_J0_2 J0_2_J0_3 J0_3_J1_3" />
    </person>
    <person id="ped_291" depart="2911.00">
        <walk edges="J1_1_J2_1 J2_1_J2_2 J2_2_J3_2 J3_3_J3_2" />
    </person>
    <person id="ped_292" depart="2921.00">
        <walk edges="J3_3_J4_3 J3_2_J3_3 J2_2_J3_2 J2_1_J2_2 J2_1_J1_1" />
    </person>
    <person id="ped_293" depart="2931.00">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J3_0_J3_1 J4_0_J3_0" />
    </person>
    <person id="ped_294" depart="2941.00">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J1_2_J0_2 J1_3_J1_2" />
    </person>
    <person id="ped_295" depart="2951.00">
        <walk edges="J1_3_J2_3 J1_2_J1_3 J2_2_J1_2" />
    </person>
    <person id="ped_296" depart="2961.00">
        <walk edges="J1_0_J2_0 J3_0_J2_0 J3_1_J3_0 J4_1_J3_1 J4_2_J4_1" />
    </person>
    <person id="ped_297" depart="2971.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J1_2_J1_3" />
    </person>
    <person id="ped_298" depart="2981.00">
        <walk edges="J3_0_J4_0 J3_1_J3_0 J2_1_J3_1 J2_2_J2_1 J1_2_J2_2 J1_3_J1_2" />
    </person>
    <person id="ped_299" depart="2991.00">
        <walk edges="J2_3_J1_3 J2_3_J3_3 J3_3_J3_2 J3_2_J4_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_300" depart="3001.00">
        <walk edges="J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J3_1_J4_1 J4_1_J4_0" />
    </person>
    <person id="ped_301" depart="3011.00">
        <walk edges="J0_2_J0_1 J0_2_J1_2 J1_2_J2_2 J2_2_J3_2 J3_2_J4_2 J4_2_J4_1" />
    </person>
    <person id="ped_302" depart="3021.00">
        <walk edges="J2_0_J1_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </person>
    <person id="ped_303" depart="3031.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2 J2_2_J1_2" />
    </person>
    <person id="ped_304" depart="3041.00">
        <walk edges="J1_2_J1_3 J2_2_J1_2 J2_1_J2_2 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="ped_305" depart="3051.00">
        <walk edges="J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J0_1_J1_1 J0_2_J0_1" />
    </person>
    <person id="ped_306" depart="3061.00">
        <walk edges="J0_1_J0_2 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1 J4_1_J3_1 J4_1_J4_2" />
    </person>
    <person id="ped_307" depart="3071.00">
        <walk edges="J1_0_J1_1 J2_0_J1_0 J3_0_J2_0 J3_1_J3_0" />
    </person>
    <person id="ped_308" depart="3081.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_0_J2_0 J2_0_J3_0 J3_0_J4_0" />
    </person>
    <person id="ped_309" depart="3091.00">
        <walk edges="J4_0_J4_1 J3_0_J4_0 J2_0_J3_0 J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_310" depart="3101.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J4_0_J3_0 J4_1_J4_0" />
    </person>
    <person id="ped_311" depart="3111.00">
        <walk edges="J3_3_J2_3 J3_2_J3_3 J4_2_J3_2 J4_2_J4_1 J4_1_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_312" depart="3121.00">
        <walk edges="J1_0_J0_0 J0_0_J0_1 J0_2_J0_1 J0_3_J0_2" />
    </person>
    <person id="ped_313" depart="3131.00">
        <walk edges="J0_0_J0_1 J1_1_J0_1 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_314" depart="3141.00">
        <walk edges="J3_1_J2_1 J4_1_J3_1 J4_2_J4_1 J4_3_J4_2" />
    </person>
    <person id="ped_315" depart="3151.00">
        <walk edges="J1_3_J1_2 J2_2_J1_2 J3_2_J2_2 J3_2_J4_2 J4_2_J4_1" />
    </person>
    <person id="ped_316" depart="3161.00">
        <walk edges="J1_0_J2_0 J2_0_J3_0 J4_0_J3_0 J4_1_J4_0" />
    </person>
    <person id="ped_317" depart="3171.00">
        <walk edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_318" depart="3181.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J2_2_J1_2 J3_2_J2_2 J3_2_J3_3 J3_3_J4_3" />
    </person>
    <person id="ped_319" depart="3191.00">
        <walk edges="J1_3_J2_3 J1_2_J1_3 J2_2_J1_2 J2_2_J3_2 J3_2_J4_2" />
    </person>
    <person id="ped_320" depart="3201.00">
        <walk edges="J2_3_J1_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2 J0_1_J0_2 J0_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_321" depart="3211.00">
        <walk edges="J2_2_J3_2 J1_2_J2_2 J0_2_J1_2 J0_2_J0_1" />
    </person>
    <person id="ped_322" depart="3221.00">
        <walk edges="J1_1_J0_1 J1_1_J2_1 J2_1_J3_1 J3_1_J3_0 J3_0_J4_0" />
    </person>
    <person id="ped_323" depart="3231.00">
        <walk edges="J1_2_J1_3 J1_3_J2_3 J3_3_J2_3 J4_3_J3_3" />
    </person>
    <person id="ped_324" depart="3241.00">
        <walk edges="J1_3_J2_3 J1_2_J1_3 J2_2_J1_2 J2_1_J2_2 J3_1_J2_1 J3_0_J3_1 J3_0_J4_0" />
    </person>
    <person id="ped_325" depart="3251.00">
        <walk edges="J1_2_J1_3 J1_3_J2_3 J3_3_J2_3 J4_3_J3_3" />
    </person>
    <person id="ped_326" depart="3261.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2 J2_3_J3_3" />
    </person>
    <person id="ped_327" depart="3271.00">
        <walk edges="J4_1_J4_0 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_328" depart="3281.00">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J2_1 J2_1_J2_2 J2_2_J1_2" />
    </person>
    <person id="ped_329" depart="3291.00">
        <walk edges="J0_1_J1_1 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2 J4_2_J3_2" />
    </person>
    <person id="ped_330" depart="3301.00">
        <walk edges="J0_3_J0_2 J0_2_J0_1 J0_0_J0_1" />
    </person>
    <person id="ped_331" depart="3311.00">
        <walk edges="J2_2_J1_2 J0_2_J1_2 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_332" depart="3321.00">
        <walk edges="J4_3_J4_2 J3_2_J4_2 J2_2_J3_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_333" depart="3331.00">
        <walk edges="J4_0_J4_1 J4_2_J4_1" />
    </person>
    <person id="ped_334" depart="3341.00">
        <walk edges="J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1" />
    </person>
    <person id="ped_335" depart="3351.00">
        <walk edges="J1_0_J1_1 J2_0_J1_0 J2_0_J3_0 J3_0_J4_0" />
    </person>
    <person id="ped_336" depart="3361.00">
        <walk edges="J3_1_J4_1 J3_1_J2_1 J2_1_J2_2 J2_2_J1_2 J1_2_J1_3" />
    </person>
    <person id="ped_337" depart="3371.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J1_2_J2_2 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_338" depart="3381.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="ped_339" depart="3391.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J3_1_J4_1 J3_0_J3_1" />
    </person>
    <person id="ped_340" depart="3401.00">
        <walk edges="J2_0_J3_0 J1_0_J2_0 J0_0_J1_0 J0_1_J0_0" />
    </person>
    <person id="ped_341" depart="3411.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_2_J3_3 J4_2_J3_2" />
    </person>
    <person id="ped_342" depart="3421.00">
        <walk edges="J3_3_J3_2 J2_2_J3_2 J2_1_J2_2" />
    </person>
    <person id="ped_343" depart="3431.00">
        <walk edges="J3_0_J4_0 J4_0_J4_1 J4_1_J4_2 J4_2_J4_3 J4_3_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_344" depart="3441.00">
        <walk edges="J2_3_J3_3 J3_3_J2_3 J4_3_J3_3 J4_2_J4_3" />
    </person>
    <person id="ped_345" depart="3451.00">
        <walk edges="J4_3_J3_3 J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J0_1_J1_1 J0_0_J0_1" />
    </person>
    <person id="ped_346" depart="3461.00">
        <walk edges="J4_3_J3_3 J4_2_J4_3 J4_1_J4_2 J3_1_J4_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_347" depart="3471.00">
        <walk edges="J0_0_J0_1 J0_1_J0_2 J1_2_J0_2" />
    </person>
    <person id="ped_348" depart="3481.00">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_349" depart="3491.00">
        <walk edges="J3_3_J4_3 J2_3_J3_3 J1_3_J2_3 J1_3_J1_2" />
    </person>
    <person id="ped_350" depart="3501.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J2_2_J1_2 J3_2_J2_2 J3_2_J3_3" />
    </person>
    <person id="ped_351" depart="3511.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J1_2_J2_2" />
    </person>
    <person id="ped_352" depart="3521.00">
        <walk edges="J3_2_J3_3 J2_2_J3_2 J2_1_J2_2 J1_1_J2_1 J1_1_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_353" depart="3531.00">
        <walk edges="J3_3_J4_3 J3_2_J3_3 J2_2_J3_2 J2_1_J2_2 J2_1_J1_1" />
    </person>
    <person id="ped_354" depart="3541.00">
        <walk edges="J2_0_J3_0 J2_0_J1_0 J1_0_J1_1 J1_1_J0_1 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3" />
    </person>
    <person id="ped_355" depart="3551.00">
        <walk edges="J4_2_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J0_1" />
    </person>
    <person id="ped_356" depart="3561.00">
        <walk edges="J2_0_J1_0 J1_1_J1_0" />
    </person>
    <person id="ped_357" depart="3571.00">
        <walk edges="J0_2_J0_3 J0_2_J0_1 J0_1_J0_0 J0_0_J1_0" />
    </person>
    <person id="ped_358" depart="3581.00">
        <walk edges="J3_1_J3_0 J4_1_J3_1 J4_2_J4_1 J4_3_J4_2 J3_3_J4_3" />
    </person>
    <person id="ped_359" depart="3591.00">
        <walk edges="J1_2_J1_3 J2_2_J1_2 J2_1_J2_2 J3_1_J2_1 J3_0_J3_1 J2_0_J3_0" />
    </person>
</routes>
