<routes>
    <person id="initped_0" depart="0.00" departPos="random">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J2_2_J2_3" />
    </person>
    <person id="initped_1" depart="0.00" departPos="random">
        <walk edges="J1_0_J2_0 J2_0_J3_0 J3_0_J3_1" />
    </person>
    <person id="initped_10" depart="0.00" departPos="random">
        <walk edges="J1_2_J0_2 J1_3_J1_2 J2_3_J1_3 J3_3_J2_3 J3_2_J3_3" />
    </person>
    <person id="initped_11" depart="0.00" departPos="random">
        <walk edges="J3_2_J3_1 J2_1_J3_1 J2_0_J2_1" />
    </person>
    <person id="initped_12" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="initped_13" depart="0.00" departPos="random">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J1_2_J0_2" />
    </person>
    <person id="initped_14" depart="0.00" departPos="random">
        <walk edges="J2_1_J2_0 J1_1_J2_1 J1_2_J1_1 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="initped_15" depart="0.00" departPos="random">
        <walk edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_2_J2_3" />
    </person>
    <person id="initped_16" depart="0.00" departPos="random">
        <walk edges="J1_1_J1_2 J1_3_J1_2 J0_3_J1_3" />
    </person>
    <person id="initped_17" depart="0.00" departPos="random">
        <walk edges="J2_0_J1_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2" />
    </person>
    <person id="initped_18" depart="0.00" departPos="random">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J2_0_J2_1 J2_1_J3_1 J3_1_J3_2" />
    </person>
    <person id="initped_19" depart="0.00" departPos="random">
        <walk edges="J2_2_J3_2 J2_1_J2_2 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="initped_2" depart="0.00" departPos="random">
        <walk edges="J2_0_J3_0 J2_0_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </person>
    <person id="initped_20" depart="0.00" departPos="random">
        <walk edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="initped_21" depart="0.00" departPos="random">
        <walk edges="J1_1_J2_1 J2_2_J2_1 J3_2_J2_2" />
    </person>
    <person id="initped_22" depart="0.00" departPos="random">
        <walk edges="J0_2_J0_3 J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </person>
    <person id="initped_23" depart="0.00" departPos="random">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="initped_24" depart="0.00" departPos="random">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="initped_3" depart="0.00" departPos="random">
        <walk edges="J0_3_J1_3 J1_2_J1_3 J1_1_J1_2 J2_1_J1_1" />
    </person>
    <person id="initped_4" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1 J2_0_J3_0 J1_0_J2_0" />
    </person>
    <person id="initped_5" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1 J3_2_J3_1 J2_2_J3_2" />
    </person>
    <person id="initped_6" depart="0.00" departPos="random">
        <walk edges="J3_1_J3_0 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="initped_7" depart="0.00" departPos="random">
        <walk edges="J0_2_J0_1 J1_2_J0_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="initped_8" depart="0.00" departPos="random">
        <walk edges="J3_0_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_3_J1_2" />
    </person>
    <person id="initped_9" depart="0.00" departPos="random">
        <walk edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_2_J2_1" />
    </person>
    <person id="ped_0" depart="1.00">
        <walk edges="J2_2_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_1" depart="13.00">
        <walk edges="J2_0_J3_0 J1_0_J2_0 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="ped_2" depart="25.00">
        <walk edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J2_0_J2_1" />
    </person>
    <person id="ped_3" depart="37.00">
        <walk edges="J0_0_J1_0 J1_0_J0_0 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2" />
    </person>
    <person id="ped_4" depart="49.00">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J2_2_J2_3 J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_5" depart="61.00">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J0_0_J0_1 J1_0_J0_0" />
    </person>
    <person id="ped_6" depart="73.00">
        <walk edges="J3_3_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </person>
    <person id="ped_7" depart="85.00">
        <walk edges="J3_1_J3_0 J2_1_J3_1 J1_1_J2_1 J1_1_J1_0" />
    </person>
    <person id="ped_8" depart="97.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="ped_9" depart="109.00">
        <walk edges="J0_3_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_J2_0" />
    </person>
    <person id="ped_10" depart="121.00">
        <walk edges="J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_1_J0_0" />
    </person>
    <person id="ped_11" depart="133.00">
        <walk edges="J1_3_J1_2 J1_1_J1_2" />
    </person>
    <person id="ped_12" depart="145.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_2_J3_1 J2_2_J3_2" />
    </person>
    <person id="ped_13" depart="157.00">
        <walk edges="J2_3_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_14" depart="169.00">
        <walk edges="J3_3_J3_2 J2_3_J3_3 J1_3_J2_3 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_15" depart="181.00">
        <walk edges="J0_2_J1_2 J1_2_J1_1 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_16" depart="193.00">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J2_1_J1_1 J2_2_J2_1 J2_2_J2_3" />
    </person>
    <person id="ped_17" depart="205.00">
        <walk edges="J2_3_J3_3 J2_3_J2_2 J2_2_J2_1 J2_1_J2_0" />
    </person>
    <person id="ped_18" depart="217.00">
        <walk edges="J3_1_J3_2 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2" />
    </person>
    <person id="ped_19" depart="229.00">
        <walk edges="J2_1_J2_0 J2_2_J2_1 J2_3_J2_2 J1_3_J2_3" />
    </person>
    <person id="ped_20" depart="241.00">
        <walk edges="J0_1_J0_0 J0_1_J0_2 J0_2_J1_2 J1_1_J1_2 J2_1_J1_1 J2_1_J2_2 J2_2_J3_2" />
    </person>
    <person id="ped_21" depart="253.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_22" depart="265.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_23" depart="277.00">
        <walk edges="J0_1_J0_0 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_24" depart="289.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J1_1_J1_2 J1_0_J1_1" />
    </person>
    <person id="ped_25" depart="301.00">
        <walk edges="J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2" />
    </person>
    <person id="ped_26" depart="313.00">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J1_3_J1_2" />
    </person>
    <person id="ped_27" depart="325.00">
        <walk edges="J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J1_3_J0_3" />
    </person>
    <person id="ped_28" depart="337.00">
        <walk edges="J1_2_J0_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2" />
    </person>
    <person id="ped_29" depart="349.00">
        <walk edges="J3_3_J2_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2" />
    </person>
    <person id="ped_30" depart="361.00">
        <walk edges="J0_3_J0_2 J0_2_J1_2 J1_2_J1_1 J1_0_J1_1" />
    </person>
    <person id="ped_31" depart="373.00">
        <walk edges="J0_0_J0_1 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3" />
    </person>
    <person id="ped_32" depart="385.00">
        <walk edges="J2_2_J2_3 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_1_J0_0" />
    </person>
    <person id="ped_33" depart="397.00">
        <walk edges="J3_2_J2_2 J3_2_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_34" depart="409.00">
        <walk edges="J0_2_J0_1 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </person>
    <person id="ped_35" depart="421.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2 J0_3_J0_2" />
    </person>
    <person id="ped_36" depart="433.00">
        <walk edges="J0_0_J0_1 J0_1_J0_2 J0_2_J1_2" />
    </person>
    <person id="ped_37" depart="445.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J3_2" />
    </person>
    <person id="ped_38" depart="457.00">
        <walk edges="J2_1_J3_1 J1_1_J2_1 J1_2_J1_1 J0_2_J1_2" />
    </person>
    <person id="ped_39" depart="469.00">
        <walk edges="J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J1_2_J0_2" />
    </person>
    <person id="ped_40" depart="481.00">
        <walk edges="J3_1_J3_0 J3_2_J3_1 J3_3_J3_2" />
    </person>
    <person id="ped_41" depart="493.00">
        <walk edges="J1_3_J2_3 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_42" depart="505.00">
        <walk edges="J1_2_J0_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </person>
    <person id="ped_43" depart="517.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J0_3_J0_2" />
    </person>
    <person id="ped_44" depart="529.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3" />
    </person>
    <person id="ped_45" depart="541.00">
        <walk edges="J2_0_J3_0 J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2" />
    </person>
    <person id="ped_46" depart="553.00">
        <walk edges="J2_0_J3_0 J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_47" depart="565.00">
        <walk edges="J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_3_J3_2" />
    </person>
    <person id="ped_48" depart="577.00">
        <walk edges="J1_0_J2_0 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="ped_49" depart="589.00">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J2_3_J1_3 J2_3_J3_3" />
    </person>
    <person id="ped_50" depart="601.00">
        <walk edges="J3_0_J3_1 J3_1_J3_2 J3_3_J3_2" />
    </person>
    <person id="ped_51" depart="613.00">
        <walk edges="J3_1_J2_1 J2_2_J2_1 J2_3_J2_2" />
    </person>
    <person id="ped_52" depart="625.00">
        <walk edges="J1_2_J0_2 J1_2_J1_1 J1_1_J1_0 J0_0_J1_0" />
    </person>
    <person id="ped_53" depart="637.00">
        <walk edges="J1_0_J2_0 J2_0_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </person>
    <person id="ped_54" depart="649.00">
        <walk edges="J3_3_J2_3 J2_3_J1_3 J1_3_J1_2" />
    </person>
    <person id="ped_55" depart="661.00">
        <walk edges="J3_3_J2_3 J1_3_J2_3 J1_2_J1_3 J1_2_J1_1" />
    </person>
    <person id="ped_56" depart="673.00">
        <walk edges="J2_2_J2_1 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="ped_57" depart="685.00">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_2_J2_3" />
    </person>
    <person id="ped_58" depart="697.00">
        <walk edges="J3_2_J3_1 J3_1_J3_0 J3_0_J2_0" />
    </person>
    <person id="ped_59" depart="709.00">
        <walk edges="J2_3_J3_3 J2_3_J2_2 J2_2_J2_1 J2_1_J2_0 J2_0_J1_0" />
    </person>
    <person id="ped_60" depart="721.00">
        <walk edges="J0_3_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J2_0_J1_0 J3_0_J2_0" />
    </person>
    <person id="ped_61" depart="733.00">
        <walk edges="J1_1_J2_1 J2_1_J3_1 J3_0_J3_1" />
    </person>
    <person id="ped_62" depart="745.00">
        <walk edges="J3_3_J2_3 J1_3_J2_3 J1_2_J1_3" />
    </person>
    <person id="ped_63" depart="757.00">
        <walk edges="J1_2_J1_3 J1_3_J2_3 J3_3_J2_3 J3_2_J3_3" />
    </person>
    <person id="ped_64" depart="769.00">
        <walk edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </person>
    <person id="ped_65" depart="781.00">
        <walk edges="J3_2_J2_2 J3_1_J3_2 J3_0_J3_1" />
    </person>
    <person id="ped_66" depart="793.00">
        <walk edges="J0_2_J1_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_67" depart="805.00">
        <walk edges="J0_2_J0_3 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_68" depart="817.00">
        <walk edges="J2_0_J3_0 J3_0_J3_1 J3_1_J3_2 J3_2_J3_3" />
    </person>
    <person id="ped_69" depart="829.00">
        <walk edges="J1_3_J1_2 J1_3_J2_3 J2_2_J2_3 J3_2_J2_2 J3_1_J3_2" />
    </person>
    <person id="ped_70" depart="841.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_71" depart="853.00">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_72" depart="865.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_2_J3_1" />
    </person>
    <person id="ped_73" depart="877.00">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J2_2_J2_3 J2_2_J3_2 J3_2_J3_1" />
    </person>
    <person id="ped_74" depart="889.00">
        <walk edges="J2_0_J3_0 J1_0_J2_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="ped_75" depart="901.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_0_J2_0 J2_0_J3_0 J3_0_J3_1" />
    </person>
    <person id="ped_76" depart="913.00">
        <walk edges="J2_3_J1_3 J2_3_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </person>
    <person id="ped_77" depart="925.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2 J1_1_J1_2 J2_1_J1_1" />
    </person>
    <person id="ped_78" depart="937.00">
        <walk edges="J2_3_J3_3 J2_2_J2_3 J2_1_J2_2 J2_0_J2_1" />
    </person>
    <person id="ped_79" depart="949.00">
        <walk edges="J2_1_J1_1 J2_2_J2_1 J2_2_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_80" depart="961.00">
        <walk edges="J3_2_J3_1 J2_2_J3_2 J2_3_J2_2 J1_3_J2_3 J1_3_J1_2" />
    </person>
    <person id="ped_81" depart="973.00">
        <walk edges="J2_0_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </person>
    <person id="ped_82" depart="985.00">
        <walk edges="J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </person>
    <person id="ped_83" depart="997.00">
        <walk edges="J2_0_J1_0 J2_0_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_J3_3" />
    </person>
    <person id="ped_84" depart="1009.00">
        <walk edges="J3_2_J3_3 J3_1_J3_2 J3_0_J3_1 J2_0_J3_0 J1_0_J2_0" />
    </person>
    <person id="ped_85" depart="1021.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2" />
    </person>
    <person id="ped_86" depart="1033.00">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_2_J2_3" />
    </person>
    <person id="ped_87" depart="1045.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_2_J3_1 J3_2_J2_2" />
    </person>
    <person id="ped_88" depart="1057.00">
        <walk edges="J0_2_J1_2 J1_3_J1_2 J2_3_J1_3" />
    </person>
    <person id="ped_89" depart="1069.00">
        <walk edges="J2_2_J2_3 J2_2_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2" />
    </person>
    <person id="ped_90" depart="1081.00">
        <walk edges="J3_1_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_91" depart="1093.00">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J2_0_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_J3_3" />
    </person>
    <person id="ped_92" depart="1105.00">
        <walk edges="J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_93" depart="1117.00">
        <walk edges="J3_3_J3_2 J3_2_J3_1 J3_1_J2_1" />
    </person>
    <person id="ped_94" depart="1129.00">
        <walk edges="J0_3_J1_3 J1_2_J1_3 J1_1_J1_2 J1_1_J2_1" />
    </person>
    <person id="ped_95" depart="1141.00">
        <walk edges="J2_3_J1_3 J1_3_J1_2 J0_2_J1_2 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_96" depart="1153.00">
        <walk edges="J2_1_J1_1 J1_1_J1_2 J1_3_J1_2" />
    </person>
    <person id="ped_97" depart="1165.00">
        <walk edges="J0_1_J0_0 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </person>
    <person id="ped_98" depart="1177.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_99" depart="1189.00">
        <walk edges="J0_2_J0_1 J0_1_J0_0 J0_0_J1_0 J1_0_J2_0" />
    </person>
    <person id="ped_100" depart="1201.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J3_0_J2_0" />
    </person>
    <person id="ped_101" depart="1213.00">
        <walk edges="J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="ped_102" depart="1225.00">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J2_2_J2_3 J2_2_J3_2 J3_2_J3_1" />
    </person>
    <person id="ped_103" depart="1237.00">
        <walk edges="J3_1_J2_1 J2_0_J2_1 J1_0_J2_0" />
    </person>
    <person id="ped_104" depart="1249.00">
        <walk edges="J0_2_J1_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_2_J3_1" />
    </person>
    <person id="ped_105" depart="1261.00">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J3_3_J2_3 J3_2_J3_3" />
    </person>
    <person id="ped_106" depart="1273.00">
        <walk edges="J0_1_J0_2 J0_0_J0_1 J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J3_1_J3_0" />
    </person>
    <person id="ped_107" depart="1285.00">
        <walk edges="J0_1_J0_0 J0_0_J1_0 J1_0_J2_0 J3_0_J2_0 J3_1_J3_0" />
    </person>
    <person id="ped_108" depart="1297.00">
        <walk edges="J1_3_J1_2 J1_1_J1_2 J1_1_J2_1" />
    </person>
    <person id="ped_109" depart="1309.00">
        <walk edges="J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="ped_110" depart="1321.00">
        <walk edges="J0_1_J0_0 J0_2_J0_1 J0_2_J0_3 J0_3_J1_3" />
    </person>
    <person id="ped_111" depart="1333.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_112" depart="1345.00">
        <walk edges="J2_0_J2_1 J1_1_J2_1 J1_2_J1_1 J0_2_J1_2 J0_3_J0_2" />
    </person>
    <person id="ped_113" depart="1357.00">
        <walk edges="J1_2_J0_2 J0_1_J0_2 J0_0_J0_1" />
    </person>
    <person id="ped_114" depart="1369.00">
        <walk edges="J2_3_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </person>
    <person id="ped_115" depart="1381.00">
        <walk edges="J3_2_J3_3 J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </person>
    <person id="ped_116" depart="1393.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_3_J1_2" />
    </person>
    <person id="ped_117" depart="1405.00">
        <walk edges="J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J2_0_J2_1" />
    </person>
    <person id="ped_118" depart="1417.00">
        <walk edges="J1_2_J0_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_119" depart="1429.00">
        <walk edges="J2_3_J1_3 J2_2_J2_3 J2_1_J2_2 J2_1_J3_1" />
    </person>
    <person id="ped_120" depart="1441.00">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J2_2" />
    </person>
    <person id="ped_121" depart="1453.00">
        <walk edges="J1_0_J2_0 J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2" />
    </person>
    <person id="ped_122" depart="1465.00">
        <walk edges="J0_1_J0_2 J0_0_J0_1 J1_0_J0_0 J2_0_J1_0 J3_0_J2_0 J3_1_J3_0" />
    </person>
    <person id="ped_123" depart="1477.00">
        <walk edges="J1_1_J1_0 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_124" depart="1489.00">
        <walk edges="J1_0_J2_0 J2_1_J2_0 J2_2_J2_1 J2_3_J2_2 J3_3_J2_3" />
    </person>
    <person id="ped_125" depart="1501.00">
        <walk edges="J3_3_J2_3 J2_3_J2_2 J2_2_J2_1 J2_1_J1_1" />
    </person>
    <person id="ped_126" depart="1513.00">
        <walk edges="J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J3_3_J2_3" />
    </person>
    <person id="ped_127" depart="1525.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="ped_128" depart="1537.00">
        <walk edges="J1_3_J2_3 J2_3_J2_2 J2_1_J2_2 J2_0_J2_1" />
    </person>
    <person id="ped_129" depart="1549.00">
        <walk edges="J0_3_J1_3 J1_3_J2_3 J2_3_J2_2 J2_1_J2_2 J2_0_J2_1" />
    </person>
    <person id="ped_130" depart="1561.00">
        <walk edges="J2_3_J1_3 J3_3_J2_3 J3_2_J3_3 J3_1_J3_2" />
    </person>
    <person id="ped_131" depart="1573.00">
        <walk edges="J3_3_J3_2 J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2" />
    </person>
    <person id="ped_132" depart="1585.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J2_0_J2_1 J3_1_J2_1" />
    </person>
    <person id="ped_133" depart="1597.00">
        <walk edges="J2_3_J2_2 J2_1_J2_2 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="ped_134" depart="1609.00">
        <walk edges="J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </person>
    <person id="ped_135" depart="1621.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_136" depart="1633.00">
        <walk edges="J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="ped_137" depart="1645.00">
        <walk edges="J3_0_J3_1 J3_1_J2_1 J2_2_J2_1 J2_3_J2_2" />
    </person>
    <person id="ped_138" depart="1657.00">
        <walk edges="J2_2_J2_3 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_1_J0_0" />
    </person>
    <person id="ped_139" depart="1669.00">
        <walk edges="J2_3_J2_2 J2_2_J2_1 J2_1_J2_0 J1_0_J2_0" />
    </person>
    <person id="ped_140" depart="1681.00">
        <walk edges="J2_3_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_141" depart="1693.00">
        <walk edges="J2_0_J1_0 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="ped_142" depart="1705.00">
        <walk edges="J2_0_J1_0 J2_1_J2_0 J2_1_J2_2 J2_2_J3_2" />
    </person>
    <person id="ped_143" depart="1717.00">
        <walk edges="J2_3_J3_3 J2_2_J2_3 J2_1_J2_2 J2_1_J3_1" />
    </person>
    <person id="ped_144" depart="1729.00">
        <walk edges="J2_2_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_145" depart="1741.00">
        <walk edges="J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </person>
    <person id="ped_146" depart="1753.00">
        <walk edges="J2_3_J2_2 J1_3_J2_3 J1_2_J1_3 J1_1_J1_2" />
    </person>
    <person id="ped_147" depart="1765.00">
        <walk edges="J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="ped_148" depart="1777.00">
        <walk edges="J2_0_J2_1 J2_2_J2_1 J2_3_J2_2 J1_3_J2_3" />
    </person>
    <person id="ped_149" depart="1789.00">
        <walk edges="J3_2_J2_2 J2_2_J2_3 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_150" depart="1801.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_151" depart="1813.00">
        <walk edges="J3_1_J2_1 J3_2_J3_1 J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_152" depart="1825.00">
        <walk edges="J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </person>
    <person id="ped_153" depart="1837.00">
        <walk edges="J1_0_J0_0 J2_0_J1_0 J2_0_J2_1 J2_1_J3_1 J3_1_J3_2 J3_2_J3_3" />
    </person>
    <person id="ped_154" depart="1849.00">
        <walk edges="J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0 J2_0_J3_0" />
    </person>
    <person id="ped_155" depart="1861.00">
        <walk edges="J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_156" depart="1873.00">
        <walk edges="J1_0_J1_1 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2" />
    </person>
    <person id="ped_157" depart="1885.00">
        <walk edges="J2_0_J1_0 J0_0_J1_0" />
    </person>
    <person id="ped_158" depart="1897.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J2_0_J1_0" />
    </person>
    <person id="ped_159" depart="1909.00">
        <walk edges="J1_3_J1_2 J1_1_J1_2" />
    </person>
    <person id="ped_160" depart="1921.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_161" depart="1933.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J2_2_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_162" depart="1945.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="ped_163" depart="1957.00">
        <walk edges="J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_164" depart="1969.00">
        <walk edges="J3_3_J3_2 J3_2_J2_2 J2_2_J2_1 J2_1_J2_0" />
    </person>
    <person id="ped_165" depart="1981.00">
        <walk edges="J0_2_J0_1 J1_2_J0_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_166" depart="1993.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </person>
    <person id="ped_167" depart="2005.00">
        <walk edges="J2_0_J2_1 J2_2_J2_1 J2_3_J2_2 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_168" depart="2017.00">
        <walk edges="J1_2_J1_1 J1_3_J1_2 J2_3_J1_3 J3_3_J2_3" />
    </person>
    <person id="ped_169" depart="2029.00">
        <walk edges="J2_3_J1_3 J1_3_J0_3 J0_3_J0_2 J0_2_J0_1 J0_1_J0_0" />
    </person>
    <person id="ped_170" depart="2041.00">
        <walk edges="J3_2_J3_1 J2_2_J3_2 J2_3_J2_2 J1_3_J2_3 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_171" depart="2053.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1 J2_2_J2_1 J2_3_J2_2" />
    </person>
    <person id="ped_172" depart="2065.00">
        <walk edges="J3_3_J2_3 J3_2_J3_3 J3_1_J3_2 J3_0_J3_1 J2_0_J3_0 J1_0_J2_0" />
    </person>
    <person id="ped_173" depart="2077.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2" />
    </person>
    <person id="ped_174" depart="2089.00">
        <walk edges="J0_3_J1_3 J0_2_J0_3 J0_1_J0_2" />
    </person>
    <person id="ped_175" depart="2101.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J2_0_J1_0 J2_0_J3_0" />
    </person>
    <person id="ped_176" depart="2113.00">
        <walk edges="J3_3_J2_3 J2_3_J1_3 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_177" depart="2125.00">
        <walk edges="J3_1_J3_0 J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_178" depart="2137.00">
        <walk edges="J3_1_J3_2 J2_1_J3_1 J1_1_J2_1 J1_0_J1_1 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="ped_179" depart="2149.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_3_J0_2 J1_3_J0_3 J2_3_J1_3" />
    </person>
    <person id="ped_180" depart="2161.00">
        <walk edges="J3_2_J2_2 J2_2_J2_3 J1_3_J2_3" />
    </person>
    <person id="ped_181" depart="2173.00">
        <walk edges="J2_1_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="ped_182" depart="2185.00">
        <walk edges="J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_2_J3_1" />
    </person>
    <person id="ped_183" depart="2197.00">
        <walk edges="J3_3_J2_3 J2_3_J2_2 J2_2_J2_1 J2_1_J1_1 J1_0_J1_1" />
    </person>
    <person id="ped_184" depart="2209.00">
        <walk edges="J2_0_J2_1 J2_1_J2_2 J2_2_J3_2" />
    </person>
    <person id="ped_185" depart="2221.00">
        <walk edges="J1_3_J2_3 J1_2_J1_3 J1_1_J1_2 J2_1_J1_1" />
    </person>
    <person id="ped_186" depart="2233.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J3_0_J2_0" />
    </person>
    <person id="ped_187" depart="2245.00">
        <walk edges="J1_0_J1_1 J2_1_J1_1 J3_1_J2_1 J3_2_J3_1" />
    </person>
    <person id="ped_188" depart="2257.00">
        <walk edges="J0_2_J0_3 J0_2_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </person>
    <person id="ped_189" depart="2269.00">
        <walk edges="J1_2_J1_3 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_190" depart="2281.00">
        <walk edges="J2_1_J2_2 J2_1_J1_1 J1_1_J1_0 J1_0_J0_0 J0_0_J0_1" />
    </person>
    <person id="ped_191" depart="2293.00">
        <walk edges="J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_192" depart="2305.00">
        <walk edges="J3_1_J3_2 J3_2_J2_2 J2_2_J2_3 J1_3_J2_3" />
    </person>
    <person id="ped_193" depart="2317.00">
        <walk edges="J2_0_J1_0 J2_1_J2_0 J2_2_J2_1 J2_2_J2_3" />
    </person>
    <person id="ped_194" depart="2329.00">
        <walk edges="J1_3_J0_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0 J1_0_J2_0" />
    </person>
    <person id="ped_195" depart="2341.00">
        <walk edges="J1_1_J2_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_196" depart="2353.00">
        <walk edges="J2_2_J3_2 J2_3_J2_2 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_197" depart="2365.00">
        <walk edges="J3_0_J3_1 J3_1_J2_1 J2_2_J2_1 J2_3_J2_2" />
    </person>
    <person id="ped_198" depart="2377.00">
        <walk edges="J3_3_J2_3 J1_3_J2_3 J1_2_J1_3 J1_1_J1_2" />
    </person>
    <person id="ped_199" depart="2389.00">
        <walk edges="J3_1_J2_1 J1_1_J2_1 J1_0_J1_1" />
    </person>
    <person id="ped_200" depart="2401.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_201" depart="2413.00">
        <walk edges="J1_1_J1_0 J2_1_J1_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </person>
    <person id="ped_202" depart="2425.00">
        <walk edges="J2_0_J1_0 J1_0_J1_1 J1_1_J1_2 J1_3_J1_2 J0_3_J1_3" />
    </person>
    <person id="ped_203" depart="2437.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J1_2_J1_1 J1_3_J1_2 J1_3_J0_3" />
    </person>
    <person id="ped_204" depart="2449.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3 J3_3_J2_3" />
    </person>
    <person id="ped_205" depart="2461.00">
        <walk edges="J3_2_J3_1 J2_1_J3_1 J1_1_J2_1" />
    </person>
    <person id="ped_206" depart="2473.00">
        <walk edges="J0_3_J1_3 J2_3_J1_3 J3_3_J2_3 J3_2_J3_3" />
    </person>
    <person id="ped_207" depart="2485.00">
        <walk edges="J2_3_J2_2 J2_2_J2_1 J1_1_J2_1 J1_0_J1_1 J0_0_J1_0" />
    </person>
    <person id="ped_208" depart="2497.00">
        <walk edges="J0_3_J0_2 J0_2_J0_1 J0_0_J0_1" />
    </person>
    <person id="ped_209" depart="2509.00">
        <walk edges="J3_3_J2_3 J2_3_J1_3 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_210" depart="2521.00">
        <walk edges="J3_3_J2_3 J1_3_J2_3 J1_2_J1_3 J1_2_J1_1 J1_1_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_211" depart="2533.00">
        <walk edges="J1_2_J0_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1" />
    </person>
    <person id="ped_212" depart="2545.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_3_J1_2" />
    </person>
    <person id="ped_213" depart="2557.00">
        <walk edges="J0_1_J0_0 J0_1_J0_2 J0_2_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_214" depart="2569.00">
        <walk edges="J1_2_J1_1 J2_1_J1_1 J3_1_J2_1 J3_2_J3_1" />
    </person>
    <person id="ped_215" depart="2581.00">
        <walk edges="J3_2_J2_2 J2_1_J2_2 J2_0_J2_1 J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_216" depart="2593.00">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J3_3_J2_3 J3_2_J3_3 J3_1_J3_2 J3_0_J3_1" />
    </person>
    <person id="ped_217" depart="2605.00">
        <walk edges="J2_3_J3_3 J2_2_J2_3 J2_1_J2_2 J2_0_J2_1 J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_218" depart="2617.00">
        <walk edges="J3_2_J3_1 J2_1_J3_1 J2_0_J2_1 J1_0_J2_0" />
    </person>
    <person id="ped_219" depart="2629.00">
        <walk edges="J3_3_J2_3 J3_2_J3_3 J3_1_J3_2 J2_1_J3_1" />
    </person>
    <person id="ped_220" depart="2641.00">
        <walk edges="J1_0_J2_0 J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J2_3_J1_3" />
    </person>
    <person id="ped_221" depart="2653.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J2_2_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_222" depart="2665.00">
        <walk edges="J3_2_J3_3 J3_1_J3_2 J3_0_J3_1 J2_0_J3_0 J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_223" depart="2677.00">
        <walk edges="J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J2_3" />
    </person>
    <person id="ped_224" depart="2689.00">
        <walk edges="J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J1_0_J2_0" />
    </person>
    <person id="ped_225" depart="2701.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J1_1_J1_2 J1_0_J1_1 J2_0_J1_0" />
    </person>
    <person id="ped_226" depart="2713.00">
        <walk edges="J3_2_J3_1 J2_2_J3_2 J2_3_J2_2 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_227" depart="2725.00">
        <walk edges="J3_0_J3_1 J3_1_J2_1 J2_2_J2_1 J2_3_J2_2" />
    </person>
    <person id="ped_228" depart="2737.00">
        <walk edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0 J0_0_J0_1 J0_1_J0_2" />
    </person>
    <person id="ped_229" depart="2749.00">
        <walk edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3" />
    </person>
    <person id="ped_230" depart="2761.00">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J2_1_J1_1" />
    </person>
    <person id="ped_231" depart="2773.00">
        <walk edges="J1_1_J2_1 J2_2_J2_1 J3_2_J2_2 J3_3_J3_2" />
    </person>
    <person id="ped_232" depart="2785.00">
        <walk edges="J3_1_J3_2 J3_3_J3_2" />
    </person>
    <person id="ped_233" depart="2797.00">
        <walk edges="J0_2_J0_1 J0_0_J0_1 J1_0_J0_0 J2_0_J1_0" />
    </person>
    <person id="ped_234" depart="2809.00">
        <walk edges="J1_0_J1_1 J1_1_J1_2 J1_2_J1_3 J1_3_J0_3" />
    </person>
    <person id="ped_235" depart="2821.00">
        <walk edges="J2_3_J2_2 J2_1_J2_2 J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_236" depart="2833.00">
        <walk edges="J2_2_J2_3 J1_3_J2_3 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_237" depart="2845.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_238" depart="2857.00">
        <walk edges="J2_3_J2_2 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_239" depart="2869.00">
        <walk edges="J0_2_J1_2 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2" />
    </person>
    <person id="ped_240" depart="2881.00">
        <walk edges="J1_2_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </person>
    <person id="ped_241" depart="2893.00">
        <walk edges="J3_0_J3_1 J3_1_J2_1 J2_2_J2_1" />
    </person>
    <person id="ped_242" depart="2905.00">
        <walk edges="J3_3_J3_2 J2_3_J3_3 J1_3_J2_3 J1_3_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </person>
    <person id="ped_243" depart="2917.00">
        <walk edges="J1_3_J2_3 J2_3_J2_2 J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_244" depart="2929.00">
        <walk edges="J3_3_J2_3 J2_3_J2_2 J2_2_J2_1 J2_1_J2_0" />
    </person>
    <person id="ped_245" depart="2941.00">
        <walk edges="J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_2_J1_1" />
    </person>
    <person id="ped_246" depart="2953.00">
        <walk edges="J3_1_J3_2 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_3_J1_2" />
    </person>
    <person id="ped_247" depart="2965.00">
        <walk edges="J1_0_J2_0 J3_0_J2_0" />
    </person>
    <person id="ped_248" depart="2977.00">
        <walk edges="J3_2_J3_3 J3_2_J3_1 J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </person>
    <person id="ped_249" depart="2989.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J1_2_J1_1" />
    </person>
    <person id="ped_250" depart="3001.00">
        <walk edges="J2_2_J2_1 J2_3_J2_2 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_251" depart="3013.00">
        <walk edges="J2_2_J2_3 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_252" depart="3025.00">
        <walk edges="J1_1_J1_2 J1_3_J1_2 J0_3_J1_3" />
    </person>
    <person id="ped_253" depart="3037.00">
        <walk edges="J2_2_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J0_2_J0_1" />
    </person>
    <person id="ped_254" depart="3049.00">
        <walk edges="J0_3_J0_2 J1_3_J0_3 J1_3_J2_3 J2_3_J2_2 J2_2_J3_2" />
    </person>
    <person id="ped_255" depart="3061.00">
        <walk edges="J1_3_J0_3 J1_3_J1_2 J1_2_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_256" depart="3073.00">
        <walk edges="J1_1_J1_2 J2_1_J1_1 J2_1_J2_2 J2_2_J3_2 J3_2_J3_3" />
    </person>
    <person id="ped_257" depart="3085.00">
        <walk edges="J3_1_J3_2 J3_3_J3_2" />
    </person>
    <person id="ped_258" depart="3097.00">
        <walk edges="J2_3_J2_2 J1_3_J2_3 J0_3_J1_3" />
    </person>
    <person id="ped_259" depart="3109.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J2_1_J1_1 J2_2_J2_1 J3_2_J2_2" />
    </person>
    <person id="ped_260" depart="3121.00">
        <walk edges="J1_3_J0_3 J2_3_J1_3 J2_2_J2_3 J2_1_J2_2 J3_1_J2_1" />
    </person>
    <person id="ped_261" depart="3133.00">
        <walk edges="J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J3_1_J2_1 J3_1_J3_2" />
    </person>
    <person id="ped_262" depart="3145.00">
        <walk edges="J0_0_J0_1 J1_0_J0_0 J1_1_J1_0 J2_1_J1_1" />
    </person>
    <person id="ped_263" depart="3157.00">
        <walk edges="J0_1_J0_2 J0_2_J1_2 J1_2_J1_1 J1_1_J2_1 J2_1_J3_1" />
    </person>
    <person id="ped_264" depart="3169.00">
        <walk edges="J1_2_J1_1 J1_1_J2_1 J2_0_J2_1" />
    </person>
    <person id="ped_265" depart="3181.00">
        <walk edges="J2_0_J2_1 J3_1_J2_1 J3_2_J3_1" />
    </person>
    <person id="ped_266" depart="3193.00">
        <walk edges="J0_2_J0_1 J0_0_J0_1 J1_0_J0_0 J2_0_J1_0" />
    </person>
    <person id="ped_267" depart="3205.00">
        <walk edges="J3_0_J3_1 J3_1_J3_2 J3_2_J3_3 J3_3_J2_3" />
    </person>
    <person id="ped_268" depart="3217.00">
        <walk edges="J2_0_J1_0 J0_0_J1_0 J0_1_J0_0" />
    </person>
    <person id="ped_269" depart="3229.00">
        <walk edges="J3_2_J3_1 J2_2_J3_2 J2_3_J2_2 J1_3_J2_3 J1_2_J1_3" />
    </person>
    <person id="ped_270" depart="3241.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J0_3_J0_2" />
    </person>
    <person id="ped_271" depart="3253.00">
        <walk edges="J3_0_J2_0 J2_0_J1_0 J1_0_J0_0" />
    </person>
    <person id="ped_272" depart="3265.00">
        <walk edges="J1_2_J1_3 J1_1_J1_2 J2_1_J1_1 J2_1_J3_1 J3_1_J3_0" />
    </person>
    <person id="ped_273" depart="3277.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J1_3 J0_3_J1_3" />
    </person>
    <person id="ped_274" depart="3289.00">
        <walk edges="J1_0_J0_0 J1_1_J1_0 J1_1_J1_2 J1_2_J1_3" />
    </person>
    <person id="ped_275" depart="3301.00">
        <walk edges="J2_0_J2_1 J1_1_J2_1 J1_2_J1_1" />
    </person>
    <person id="ped_276" depart="3313.00">
        <walk edges="J0_2_J0_3 J1_2_J0_2 J1_1_J1_2 J1_0_J1_1" />
    </person>
    <person id="ped_277" depart="3325.00">
        <walk edges="J0_0_J1_0 J1_0_J1_1 J2_1_J1_1" />
    </person>
    <person id="ped_278" depart="3337.00">
        <walk edges="J2_3_J3_3 J2_2_J2_3 J2_1_J2_2 J2_0_J2_1 J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_279" depart="3349.00">
        <walk edges="J3_1_J2_1 J2_1_J1_1 J1_1_J1_2 J1_2_J0_2 J0_2_J0_3" />
    </person>
    <person id="ped_280" depart="3361.00">
        <walk edges="J1_3_J0_3 J1_2_J1_3 J1_1_J1_2 J1_1_J2_1 J2_1_J2_0" />
    </person>
    <person id="ped_281" depart="3373.00">
        <walk edges="J0_0_J1_0 J1_0_J2_0 J2_0_J2_1 J2_1_J3_1" />
    </person>
    <person id="ped_282" depart="3385.00">
        <walk edges="J2_3_J3_3 J2_2_J2_3 J2_1_J2_2 J2_0_J2_1 J3_0_J2_0" />
    </person>
    <person id="ped_283" depart="3397.00">
        <walk edges="J2_0_J2_1 J1_0_J2_0 J0_0_J1_0" />
    </person>
    <person id="ped_284" depart="3409.00">
        <walk edges="J2_2_J2_1 J2_1_J1_1 J1_2_J1_1 J0_2_J1_2 J0_1_J0_2" />
    </person>
    <person id="ped_285" depart="3421.00">
        <walk edges="J2_3_J2_2 J2_1_J2_2 J2_0_J2_1 J3_0_J2_0" />
    </person>
    <person id="ped_286" depart="3433.00">
        <walk edges="J2_0_J2_1 J1_0_J2_0 J0_0_J1_0 J0_1_J0_0" />
    </person>
    <person id="ped_287" depart="3445.00">
        <walk edges="J2_0_J2_1 J1_1_J2_1 J1_2_J1_1" />
    </person>
    <person id="ped_288" depart="3457.00">
        <walk edges="J3_2_J3_3 J3_3_J2_3 J2_3_J1_3 J0_3_J1_3 J0_2_J0_3" />
    </person>
    <person id="ped_289" depart="3469.00">
        <walk edges="J3_1_J3_0 J3_2_J3_1 J3_3_J3_2" />
    </person>
    <person id="ped_290" depart="3481.00">
        <walk edges="J2_3_J2_2 J2_1_J2_2 J3_1_J2_1 J3_0_J3_1" />
    </person>
    <person id="ped_291" depart="3493.00">
        <walk edges="J0_3_J1_3 J1_3_J2_3 J2_3_J3_3 J3_3_J3_2" />
    </person>
    <person id="ped_292" depart="3505.00">
        <walk edges="J2_0_J1_0 J2_1_J2_0 J2_2_J2_1 J2_3_J2_2 J3_3_J2_3" />
    </person>
    <person id="ped_293" depart="3517.00">
        <walk edges="J3_2_J3_1 J3_2_J2_2 J2_2_J2_3 J2_3_J1_3 J1_3_J0_3 J0_3_J0_2" />
    </person>
    <person id="ped_294" depart="3529.00">
        <walk edges="J3_0_J2_0 J3_1_J3_0 J3_2_J3_1" />
    </person>
    <person id="ped_295" depart="3541.00">
        <walk edges="J2_3_J3_3 J1_3_J2_3 J1_2_J1_3 J0_2_J1_2" />
    </person>
    <person id="ped_296" depart="3553.00">
        <walk edges="J3_2_J2_2 J2_2_J2_1 J2_1_J1_1 J1_1_J1_0" />
    </person>
    <person id="ped_297" depart="3565.00">
        <walk edges="J3_0_J3_1 J2_0_J3_0 J1_0_J2_0 J1_1_J1_0 J1_2_J1_1 J0_2_J1_2" />
    </person>
    <person id="ped_298" depart="3577.00">
        <walk edges="J2_0_J2_1 J3_1_J2_1 J3_2_J3_1" />
    </person>
    <person id="ped_299" depart="3589.00">
        <walk edges="J0_0_J1_0 J0_1_J0_0 J0_2_J0_1 J0_2_J0_3 J0_3_J1_3" />
    </person>
</routes>
