<routes>
    <person id="initped_0" depart="0.00" departPos="random">
        <walk edges="T1_1_T0_1 T1_2_T1_1 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="initped_1" depart="0.00" departPos="random">
        <walk edges="T0_2_T0_1 T1_2_T0_2 T2_2_T1_2 T2_1_T2_2 T3_1_T2_1.L" />
    </person>
    <person id="initped_10" depart="0.00" departPos="random">
        <walk edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </person>
    <person id="initped_11" depart="0.00" departPos="random">
        <walk edges="T1_2_T0_2 T2_2_T1_2 T2_1_T2_2 T3_1_T2_1.L T3_1_T2_1" />
    </person>
    <person id="initped_12" depart="0.00" departPos="random">
        <walk edges="T2_1_T2_0 T2_1_T3_1 T2_1_T3_1.L T3_0_T3_1" />
    </person>
    <person id="initped_13" depart="0.00" departPos="random">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_2_T2_1" />
    </person>
    <person id="initped_14" depart="0.00" departPos="random">
        <walk edges="T0_2_T1_2 T0_1_T0_2" />
    </person>
    <person id="initped_15" depart="0.00" departPos="random">
        <walk edges="T4_1_T4_2 T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T2_1_T2_0" />
    </person>
    <person id="initped_16" depart="0.00" departPos="random">
        <walk edges="T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </person>
    <person id="initped_17" depart="0.00" departPos="random">
        <walk edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </person>
    <person id="initped_18" depart="0.00" departPos="random">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </person>
    <person id="initped_19" depart="0.00" departPos="random">
        <walk edges="T1_2_T1_1 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2 T4_1_T4_2 T4_0_T4_1" />
    </person>
    <person id="initped_2" depart="0.00" departPos="random">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T3_1_T3_2 T3_0_T3_1 T2_0_T3_0 T1_0_T2_0" />
    </person>
    <person id="initped_20" depart="0.00" departPos="random">
        <walk edges="T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T3_1_T4_1" />
    </person>
    <person id="initped_21" depart="0.00" departPos="random">
        <walk edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T3_1_T2_1.L T3_1_T2_1" />
    </person>
    <person id="initped_22" depart="0.00" departPos="random">
        <walk edges="T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_1_T4_2" />
    </person>
    <person id="initped_23" depart="0.00" departPos="random">
        <walk edges="T3_2_T4_2 T2_2_T3_2 T2_1_T2_2" />
    </person>
    <person id="initped_24" depart="0.00" departPos="random">
        <walk edges="T1_0_T2_0 T1_1_T1_0 T1_2_T1_1 T0_2_T1_2" />
    </person>
    <person id="initped_25" depart="0.00" departPos="random">
        <walk edges="T0_1_T0_2 T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="initped_26" depart="0.00" departPos="random">
        <walk edges="T0_0_T0_1 T0_1_T0_2 T1_2_T0_2" />
    </person>
    <person id="initped_27" depart="0.00" departPos="random">
        <walk edges="T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </person>
    <person id="initped_28" depart="0.00" departPos="random">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </person>
    <person id="initped_29" depart="0.00" departPos="random">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T1_1_T2_1.L T1_1_T2_1 T1_0_T1_1" />
    </person>
    <person id="initped_3" depart="0.00" departPos="random">
        <walk edges="T3_0_T3_1 T2_1_T3_1.L T2_1_T3_1 T2_1_T1_1" />
    </person>
    <person id="initped_30" depart="0.00" departPos="random">
        <walk edges="T3_0_T4_0 T3_0_T3_1 T3_1_T3_2 T4_2_T3_2" />
    </person>
    <person id="initped_31" depart="0.00" departPos="random">
        <walk edges="T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </person>
    <person id="initped_32" depart="0.00" departPos="random">
        <walk edges="T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1 T0_0_T0_1" />
    </person>
    <person id="initped_33" depart="0.00" departPos="random">
        <walk edges="T3_1_T4_1 T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </person>
    <person id="initped_34" depart="0.00" departPos="random">
        <walk edges="T1_1_T0_1.L T1_1_T0_1 T1_1_T2_1 T1_1_T2_1.L T2_0_T2_1" />
    </person>
    <person id="initped_35" depart="0.00" departPos="random">
        <walk edges="T2_1_T1_1 T2_0_T2_1" />
    </person>
    <person id="initped_4" depart="0.00" departPos="random">
        <walk edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </person>
    <person id="initped_5" depart="0.00" departPos="random">
        <walk edges="T0_0_T1_0 T1_0_T0_0 T1_1_T1_0" />
    </person>
    <person id="initped_6" depart="0.00" departPos="random">
        <walk edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="initped_7" depart="0.00" departPos="random">
        <walk edges="T1_2_T2_2 T1_1_T1_2 T0_1_T1_1.L" />
    </person>
    <person id="initped_8" depart="0.00" departPos="random">
        <walk edges="T1_1_T1_0 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_2_T4_1" />
    </person>
    <person id="initped_9" depart="0.00" departPos="random">
        <walk edges="T0_1_T0_2 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T2_0_T1_0 T3_0_T2_0" />
    </person>
    <person id="ped_0" depart="1.00">
        <walk edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </person>
    <person id="ped_1" depart="7.70">
        <walk edges="T0_2_T1_2 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2 T4_1_T4_2 T4_0_T4_1" />
    </person>
    <person id="ped_2" depart="14.41">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T2_0_T1_0 T2_1_T2_0 T2_1_T2_2" />
    </person>
    <person id="ped_3" depart="21.11">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_4" depart="27.82">
        <walk edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </person>
    <person id="ped_5" depart="34.52">
        <walk edges="T0_1_T0_0 T1_1_T0_1.L T1_1_T0_1 T1_1_T1_2 T1_2_T2_2" />
    </person>
    <person id="ped_6" depart="41.22">
        <walk edges="T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_7" depart="47.93">
        <walk edges="T2_1_T2_2 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_1_T4_0" />
    </person>
    <person id="ped_8" depart="54.63">
        <walk edges="T2_2_T2_1 T3_1_T2_1.L T3_1_T2_1 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_9" depart="61.34">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_1_T3_2" />
    </person>
    <person id="ped_10" depart="68.04">
        <walk edges="T2_0_T2_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_11" depart="74.74">
        <walk edges="T1_1_T1_0 T1_0_T2_0" />
    </person>
    <person id="ped_12" depart="81.45">
        <walk edges="T1_1_T1_2 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T3_2_T3_1" />
    </person>
    <person id="ped_13" depart="88.15">
        <walk edges="T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_14" depart="94.85">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T0_0_T1_0 T0_1_T0_0" />
    </person>
    <person id="ped_15" depart="101.56">
        <walk edges="T1_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </person>
    <person id="ped_16" depart="108.26">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </person>
    <person id="ped_17" depart="114.97">
        <walk edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L" />
    </person>
    <person id="ped_18" depart="121.67">
        <walk edges="T2_2_T3_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </person>
    <person id="ped_19" depart="128.37">
        <walk edges="T2_2_T2_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_20" depart="135.08">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_21" depart="141.78">
        <walk edges="T0_0_T0_1 T0_1_T1_1" />
    </person>
    <person id="ped_22" depart="148.49">
        <walk edges="T2_1_T2_0 T2_1_T3_1 T2_1_T3_1.L T4_1_T3_1.L" />
    </person>
    <person id="ped_23" depart="155.19">
        <walk edges="T3_0_T3_1 T3_0_T2_0 T2_0_T1_0 T1_1_T1_0 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_24" depart="161.89">
        <walk edges="T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_25" depart="168.60">
        <walk edges="T2_2_T3_2 T4_2_T3_2 T4_1_T4_2" />
    </person>
    <person id="ped_26" depart="175.30">
        <walk edges="T0_1_T0_0 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_27" depart="182.01">
        <walk edges="T2_2_T3_2 T1_2_T2_2 T0_2_T1_2" />
    </person>
    <person id="ped_28" depart="188.71">
        <walk edges="T1_1_T1_0 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_2_T4_1" />
    </person>
    <person id="ped_29" depart="195.41">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </person>
    <person id="ped_30" depart="202.12">
        <walk edges="T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_1_T4_2" />
    </person>
    <person id="ped_31" depart="208.82">
        <walk edges="T1_1_T0_1.L T1_1_T0_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </person>
    <person id="ped_32" depart="215.53">
        <walk edges="T0_1_T0_0 T1_1_T0_1.L T1_1_T0_1 T1_1_T1_2 T1_2_T2_2" />
    </person>
    <person id="ped_33" depart="222.23">
        <walk edges="T3_1_T2_1 T3_1_T2_1.L T2_2_T2_1" />
    </person>
    <person id="ped_34" depart="228.93">
        <walk edges="T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_35" depart="235.64">
        <walk edges="T1_2_T1_1 T1_1_T1_0 T2_0_T1_0 T3_0_T2_0 T4_0_T3_0" />
    </person>
    <person id="ped_36" depart="242.34">
        <walk edges="T2_2_T2_1 T2_1_T1_1" />
    </person>
    <person id="ped_37" depart="249.04">
        <walk edges="T2_0_T1_0 T3_0_T2_0 T3_1_T3_0 T3_1_T4_1 T3_1_T4_1.L T4_2_T4_1" />
    </person>
    <person id="ped_38" depart="255.75">
        <walk edges="T2_2_T1_2 T1_2_T1_1 T0_1_T1_1.L T0_1_T1_1 T0_0_T0_1" />
    </person>
    <person id="ped_39" depart="262.45">
        <walk edges="T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </person>
    <person id="ped_40" depart="269.16">
        <walk edges="T2_0_T3_0 T1_0_T2_0 T1_1_T1_0 T1_1_T0_1" />
    </person>
    <person id="ped_41" depart="275.86">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T2_0_T1_0 T3_0_T2_0" />
    </person>
    <person id="ped_42" depart="282.56">
        <walk edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_43" depart="289.27">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_44" depart="295.97">
        <walk edges="T3_2_T2_2 T2_2_T2_1 T2_1_T2_0" />
    </person>
    <person id="ped_45" depart="302.68">
        <walk edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_46" depart="309.38">
        <walk edges="T3_1_T3_2 T3_0_T3_1 T2_0_T3_0" />
    </person>
    <person id="ped_47" depart="316.08">
        <walk edges="T1_1_T0_1.L T1_1_T0_1 T1_2_T1_1 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_48" depart="322.79">
        <walk edges="T2_0_T1_0 T2_1_T2_0 T2_2_T2_1 T1_2_T2_2" />
    </person>
    <person id="ped_49" depart="329.49">
        <walk edges="T4_0_T3_0 T3_1_T3_0 T3_2_T3_1 T2_2_T3_2 T1_2_T2_2" />
    </person>
    <person id="ped_50" depart="336.20">
        <walk edges="T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_0_T0_0" />
    </person>
    <person id="ped_51" depart="342.90">
        <walk edges="T3_2_T4_2 T2_2_T3_2 T1_2_T2_2 T1_1_T1_2 T1_1_T1_0" />
    </person>
    <person id="ped_52" depart="349.60">
        <walk edges="T0_1_T0_0 T0_2_T0_1 T1_2_T0_2 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_53" depart="356.31">
        <walk edges="T1_0_T0_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </person>
    <person id="ped_54" depart="363.01">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T2_2_T3_2" />
    </person>
    <person id="ped_55" depart="369.72">
        <walk edges="T0_0_T0_1 T0_1_T0_2" />
    </person>
    <person id="ped_56" depart="376.42">
        <walk edges="T2_2_T3_2 T4_2_T3_2" />
    </person>
    <person id="ped_57" depart="383.12">
        <walk edges="T2_2_T1_2 T0_2_T1_2" />
    </person>
    <person id="ped_58" depart="389.83">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_59" depart="396.53">
        <walk edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </person>
    <person id="ped_60" depart="403.23">
        <walk edges="T3_1_T4_1 T3_1_T3_2 T2_2_T3_2 T1_2_T2_2" />
    </person>
    <person id="ped_61" depart="409.94">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_62" depart="416.64">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T2_1_T2_0" />
    </person>
    <person id="ped_63" depart="423.35">
        <walk edges="T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T1_0_T1_1" />
    </person>
    <person id="ped_64" depart="430.05">
        <walk edges="T3_0_T2_0 T2_0_T1_0 T1_1_T1_0 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_65" depart="436.75">
        <walk edges="T3_1_T4_1.L T3_1_T4_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </person>
    <person id="ped_66" depart="443.46">
        <walk edges="T2_1_T1_1 T2_2_T2_1 T2_2_T1_2" />
    </person>
    <person id="ped_67" depart="450.16">
        <walk edges="T2_1_T2_0 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </person>
    <person id="ped_68" depart="456.87">
        <walk edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </person>
    <person id="ped_69" depart="463.57">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T4_1_T3_1.L T4_1_T3_1 T4_2_T4_1" />
    </person>
    <person id="ped_70" depart="470.27">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T2_1_T3_1.L" />
    </person>
    <person id="ped_71" depart="476.98">
        <walk edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </person>
    <person id="ped_72" depart="483.68">
        <walk edges="T3_0_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_73" depart="490.39">
        <walk edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </person>
    <person id="ped_74" depart="497.09">
        <walk edges="T3_1_T3_0 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L" />
    </person>
    <person id="ped_75" depart="503.79">
        <walk edges="T2_1_T2_0 T2_1_T3_1 T2_1_T3_1.L T3_0_T3_1" />
    </person>
    <person id="ped_76" depart="510.50">
        <walk edges="T0_1_T0_0 T0_2_T0_1 T1_2_T0_2 T2_2_T1_2 T2_2_T3_2" />
    </person>
    <person id="ped_77" depart="517.20">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_78" depart="523.91">
        <walk edges="T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T3_2_T3_1" />
    </person>
    <person id="ped_79" depart="530.61">
        <walk edges="T3_1_T3_0 T3_0_T2_0" />
    </person>
    <person id="ped_80" depart="537.31">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T0_0_T1_0" />
    </person>
    <person id="ped_81" depart="544.02">
        <walk edges="T3_1_T2_1 T3_1_T2_1.L T2_0_T2_1" />
    </person>
    <person id="ped_82" depart="550.72">
        <walk edges="T0_1_T0_2 T0_1_T1_1 T0_1_T1_1.L T1_0_T1_1" />
    </person>
    <person id="ped_83" depart="557.42">
        <walk edges="T2_2_T3_2 T1_2_T2_2 T1_1_T1_2 T1_0_T1_1" />
    </person>
    <person id="ped_84" depart="564.13">
        <walk edges="T0_1_T0_2 T1_1_T0_1.L T1_1_T0_1 T1_2_T1_1" />
    </person>
    <person id="ped_85" depart="570.83">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_86" depart="577.54">
        <walk edges="T1_2_T0_2 T2_2_T1_2 T3_2_T2_2 T3_1_T3_2 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_87" depart="584.24">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </person>
    <person id="ped_88" depart="590.94">
        <walk edges="T2_2_T2_1 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_89" depart="597.65">
        <walk edges="T0_1_T1_1.L T1_2_T1_1" />
    </person>
    <person id="ped_90" depart="604.35">
        <walk edges="T1_1_T0_1.L T1_1_T0_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_91" depart="611.06">
        <walk edges="T1_0_T1_1 T1_1_T0_1" />
    </person>
    <person id="ped_92" depart="617.76">
        <walk edges="T0_1_T1_1.L T0_1_T1_1 T0_2_T0_1" />
    </person>
    <person id="ped_93" depart="624.46">
        <walk edges="T4_1_T4_0 T4_2_T4_1 T4_2_T3_2" />
    </person>
    <person id="ped_94" depart="631.17">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_1_T3_2" />
    </person>
    <person id="ped_95" depart="637.87">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T3_0_T3_1" />
    </person>
    <person id="ped_96" depart="644.58">
        <walk edges="T2_1_T2_2 T2_0_T2_1 T1_0_T2_0" />
    </person>
    <person id="ped_97" depart="651.28">
        <walk edges="T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </person>
    <person id="ped_98" depart="657.98">
        <walk edges="T0_0_T1_0 T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </person>
    <person id="ped_99" depart="664.69">
        <walk edges="T3_2_T2_2 T2_2_T1_2 T0_2_T1_2 T0_1_T0_2" />
    </person>
    <person id="ped_100" depart="671.39">
        <walk edges="T1_1_T1_0 T2_0_T1_0 T3_0_T2_0 T4_0_T3_0" />
    </person>
    <person id="ped_101" depart="678.10">
        <walk edges="T2_2_T3_2 T1_2_T2_2 T1_1_T1_2 T1_1_T0_1" />
    </person>
    <person id="ped_102" depart="684.80">
        <walk edges="T1_1_T2_1 T1_1_T2_1.L T2_2_T2_1 T3_2_T2_2" />
    </person>
    <person id="ped_103" depart="691.50">
        <walk edges="T4_2_T3_2 T4_2_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_104" depart="698.21">
        <walk edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L" />
    </person>
    <person id="ped_105" depart="704.91">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_106" depart="711.61">
        <walk edges="T1_1_T2_1.L T1_1_T2_1 T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_107" depart="718.32">
        <walk edges="T2_2_T3_2 T2_1_T2_2 T2_1_T2_0" />
    </person>
    <person id="ped_108" depart="725.02">
        <walk edges="T1_2_T1_1 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_109" depart="731.73">
        <walk edges="T2_0_T1_0 T2_1_T2_0 T1_1_T2_1.L" />
    </person>
    <person id="ped_110" depart="738.43">
        <walk edges="T1_0_T0_0 T2_0_T1_0 T2_1_T2_0 T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_111" depart="745.13">
        <walk edges="T1_0_T1_1 T2_0_T1_0 T3_0_T2_0 T3_1_T3_0" />
    </person>
    <person id="ped_112" depart="751.84">
        <walk edges="T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_1_T1_0 T1_2_T1_1 T0_2_T1_2" />
    </person>
    <person id="ped_113" depart="758.54">
        <walk edges="T3_0_T2_0 T2_0_T2_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </person>
    <person id="ped_114" depart="765.25">
        <walk edges="T2_1_T1_1 T2_1_T2_2 T2_2_T3_2" />
    </person>
    <person id="ped_115" depart="771.95">
        <walk edges="T3_1_T4_1 T3_1_T4_1.L T4_0_T4_1" />
    </person>
    <person id="ped_116" depart="778.65">
        <walk edges="T3_1_T3_2 T3_0_T3_1 T2_0_T3_0 T1_0_T2_0" />
    </person>
    <person id="ped_117" depart="785.36">
        <walk edges="T2_1_T3_1.L T2_1_T3_1 T2_1_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </person>
    <person id="ped_118" depart="792.06">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T2_0_T1_0 T2_1_T2_0 T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_119" depart="798.77">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_120" depart="805.47">
        <walk edges="T1_1_T2_1.L T2_1_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_121" depart="812.17">
        <walk edges="T2_1_T2_2 T2_1_T1_1 T2_1_T1_1.L T0_1_T1_1.L" />
    </person>
    <person id="ped_122" depart="818.88">
        <walk edges="T3_1_T3_0 T2_1_T3_1.L T2_1_T3_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </person>
    <person id="ped_123" depart="825.58">
        <walk edges="T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_2" />
    </person>
    <person id="ped_124" depart="832.28">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T2_0_T1_0 T3_0_T2_0 T3_1_T3_0 T4_1_T3_1.L" />
    </person>
    <person id="ped_125" depart="838.99">
        <walk edges="T0_1_T0_0 T0_1_T0_2 T0_2_T1_2" />
    </person>
    <person id="ped_126" depart="845.69">
        <walk edges="T1_0_T0_0 T1_1_T1_0 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_127" depart="852.40">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2" />
    </person>
    <person id="ped_128" depart="859.10">
        <walk edges="T0_2_T1_2 T1_2_T2_2 T2_1_T2_2 T3_1_T2_1.L T3_1_T2_1" />
    </person>
    <person id="ped_129" depart="865.80">
        <walk edges="T1_2_T1_1 T1_1_T1_2" />
    </person>
    <person id="ped_130" depart="872.51">
        <walk edges="T1_1_T2_1.L T2_1_T2_0 T2_0_T1_0" />
    </person>
    <person id="ped_131" depart="879.21">
        <walk edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </person>
    <person id="ped_132" depart="885.92">
        <walk edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </person>
    <person id="ped_133" depart="892.62">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T2_0_T1_0 T2_1_T2_0 T3_1_T2_1.L T3_1_T2_1" />
    </person>
    <person id="ped_134" depart="899.32">
        <walk edges="T0_0_T1_0 T1_0_T1_1 T2_1_T1_1.L" />
    </person>
    <person id="ped_135" depart="906.03">
        <walk edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1" />
    </person>
    <person id="ped_136" depart="912.73">
        <walk edges="T1_1_T1_2 T0_2_T1_2" />
    </person>
    <person id="ped_137" depart="919.44">
        <walk edges="T1_1_T0_1.L T0_1_T0_2 T1_2_T0_2" />
    </person>
    <person id="ped_138" depart="926.14">
        <walk edges="T3_1_T3_2 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_2_T1_1" />
    </person>
    <person id="ped_139" depart="932.84">
        <walk edges="T2_2_T3_2 T2_1_T2_2 T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_140" depart="939.55">
        <walk edges="T4_1_T4_0 T4_0_T3_0 T2_0_T3_0 T1_0_T2_0 T0_0_T1_0" />
    </person>
    <person id="ped_141" depart="946.25">
        <walk edges="T1_0_T1_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_142" depart="952.96">
        <walk edges="T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_1_T1_0 T0_1_T1_1.L" />
    </person>
    <person id="ped_143" depart="959.66">
        <walk edges="T0_2_T0_1 T0_1_T0_0 T0_0_T1_0 T1_0_T2_0" />
    </person>
    <person id="ped_144" depart="966.36">
        <walk edges="T2_1_T3_1.L T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_145" depart="973.07">
        <walk edges="T1_1_T0_1 T1_1_T1_0 T1_0_T2_0" />
    </person>
    <person id="ped_146" depart="979.77">
        <walk edges="T3_1_T2_1 T3_1_T3_0 T2_0_T3_0" />
    </person>
    <person id="ped_147" depart="986.47">
        <walk edges="T4_0_T3_0 T4_1_T4_0 T4_2_T4_1" />
    </person>
    <person id="ped_148" depart="993.18">
        <walk edges="T2_1_T2_0 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_2" />
    </person>
    <person id="ped_149" depart="999.88">
        <walk edges="T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </person>
    <person id="ped_150" depart="1006.59">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T2_1_T2_0 T3_0_T2_0" />
    </person>
    <person id="ped_151" depart="1013.29">
        <walk edges="T4_2_T3_2 T3_2_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_152" depart="1019.99">
        <walk edges="T4_1_T3_1.L T3_1_T3_2 T4_2_T3_2" />
    </person>
    <person id="ped_153" depart="1026.70">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_2_T1_1" />
    </person>
    <person id="ped_154" depart="1033.40">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T1_2_T2_2 T1_1_T1_2 T1_0_T1_1" />
    </person>
    <person id="ped_155" depart="1040.11">
        <walk edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </person>
    <person id="ped_156" depart="1046.81">
        <walk edges="T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </person>
    <person id="ped_157" depart="1053.51">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T1_2_T2_2 T1_1_T1_2 T1_0_T1_1" />
    </person>
    <person id="ped_158" depart="1060.22">
        <walk edges="T0_1_T0_0 T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T4_0_T3_0" />
    </person>
    <person id="ped_159" depart="1066.92">
        <walk edges="T2_2_T2_1 T2_1_T2_0 T1_0_T2_0" />
    </person>
    <person id="ped_160" depart="1073.63">
        <walk edges="T3_2_T4_2 T2_2_T3_2 T1_2_T2_2 T1_1_T1_2" />
    </person>
    <person id="ped_161" depart="1080.33">
        <walk edges="T0_2_T0_1 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1" />
    </person>
    <person id="ped_162" depart="1087.03">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </person>
    <person id="ped_163" depart="1093.74">
        <walk edges="T3_1_T4_1.L T3_1_T4_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </person>
    <person id="ped_164" depart="1100.44">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1 T0_1_T0_0" />
    </person>
    <person id="ped_165" depart="1107.15">
        <walk edges="T1_0_T0_0 T1_1_T1_0 T1_2_T1_1 T0_2_T1_2" />
    </person>
    <person id="ped_166" depart="1113.85">
        <walk edges="T2_2_T1_2 T2_1_T2_2 T2_0_T2_1 T1_0_T2_0" />
    </person>
    <person id="ped_167" depart="1120.55">
        <walk edges="T3_0_T4_0 T3_1_T3_0 T2_1_T3_1.L T2_1_T3_1" />
    </person>
    <person id="ped_168" depart="1127.26">
        <walk edges="T3_2_T2_2 T3_1_T3_2 T4_1_T3_1.L" />
    </person>
    <person id="ped_169" depart="1133.96">
        <walk edges="T4_1_T4_2 T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T2_0_T1_0" />
    </person>
    <person id="ped_170" depart="1140.66">
        <walk edges="T1_0_T1_1 T2_0_T1_0 T3_0_T2_0 T4_0_T3_0" />
    </person>
    <person id="ped_171" depart="1147.37">
        <walk edges="T3_0_T3_1 T3_0_T2_0 T2_0_T1_0 T1_1_T1_0 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_172" depart="1154.07">
        <walk edges="T4_2_T3_2 T3_2_T3_1 T2_1_T3_1.L T2_1_T3_1" />
    </person>
    <person id="ped_173" depart="1160.78">
        <walk edges="T1_1_T1_0 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </person>
    <person id="ped_174" depart="1167.48">
        <walk edges="T4_1_T4_2 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_2_T1_1" />
    </person>
    <person id="ped_175" depart="1174.18">
        <walk edges="T0_1_T0_2 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1" />
    </person>
    <person id="ped_176" depart="1180.89">
        <walk edges="T1_1_T2_1.L T2_1_T2_0 T3_0_T2_0 T4_0_T3_0" />
    </person>
    <person id="ped_177" depart="1187.59">
        <walk edges="T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_2_T0_1" />
    </person>
    <person id="ped_178" depart="1194.30">
        <walk edges="T1_0_T1_1 T2_0_T1_0 T3_0_T2_0 T3_0_T3_1" />
    </person>
    <person id="ped_179" depart="1201.00">
        <walk edges="T4_1_T4_0 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T2_2_T3_2 T1_2_T2_2" />
    </person>
    <person id="ped_180" depart="1207.70">
        <walk edges="T3_0_T3_1 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L" />
    </person>
    <person id="ped_181" depart="1214.41">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </person>
    <person id="ped_182" depart="1221.11">
        <walk edges="T1_0_T2_0 T0_0_T1_0 T0_1_T0_0" />
    </person>
    <person id="ped_183" depart="1227.82">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_184" depart="1234.52">
        <walk edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_2_T1_1" />
    </person>
    <person id="ped_185" depart="1241.22">
        <walk edges="T0_1_T0_2 T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L" />
    </person>
    <person id="ped_186" depart="1247.93">
        <walk edges="T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_1_T4_2" />
    </person>
    <person id="ped_187" depart="1254.63">
        <walk edges="T0_1_T0_2 T0_2_T1_2 T2_2_T1_2" />
    </person>
    <person id="ped_188" depart="1261.34">
        <walk edges="T2_1_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_189" depart="1268.04">
        <walk edges="T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </person>
    <person id="ped_190" depart="1274.74">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_2_T1_1" />
    </person>
    <person id="ped_191" depart="1281.45">
        <walk edges="T2_1_T2_2 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_192" depart="1288.15">
        <walk edges="T0_0_T1_0 T0_1_T0_0 T0_2_T0_1 T1_2_T0_2 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_193" depart="1294.85">
        <walk edges="T1_1_T1_2 T1_2_T2_2 T3_2_T2_2" />
    </person>
    <person id="ped_194" depart="1301.56">
        <walk edges="T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_0_T4_1" />
    </person>
    <person id="ped_195" depart="1308.26">
        <walk edges="T3_2_T3_1 T3_1_T2_1" />
    </person>
    <person id="ped_196" depart="1314.97">
        <walk edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </person>
    <person id="ped_197" depart="1321.67">
        <walk edges="T4_1_T4_2 T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T2_0_T2_1" />
    </person>
    <person id="ped_198" depart="1328.37">
        <walk edges="T4_1_T4_2 T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T1_0_T1_1" />
    </person>
    <person id="ped_199" depart="1335.08">
        <walk edges="T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </person>
    <person id="ped_200" depart="1341.78">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_0_T2_0 T2_0_T3_0" />
    </person>
    <person id="ped_201" depart="1348.49">
        <walk edges="T2_0_T1_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </person>
    <person id="ped_202" depart="1355.19">
        <walk edges="T4_2_T3_2 T4_1_T4_2" />
    </person>
    <person id="ped_203" depart="1361.89">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_204" depart="1368.60">
        <walk edges="T0_0_T1_0 T1_0_T1_1 T1_1_T2_1" />
    </person>
    <person id="ped_205" depart="1375.30">
        <walk edges="T0_0_T0_1 T0_2_T0_1" />
    </person>
    <person id="ped_206" depart="1382.01">
        <walk edges="T2_2_T2_1 T2_1_T2_0 T1_0_T2_0" />
    </person>
    <person id="ped_207" depart="1388.71">
        <walk edges="T1_1_T1_2 T1_2_T2_2 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_208" depart="1395.41">
        <walk edges="T1_0_T1_1 T2_0_T1_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </person>
    <person id="ped_209" depart="1402.12">
        <walk edges="T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0 T3_0_T4_0" />
    </person>
    <person id="ped_210" depart="1408.82">
        <walk edges="T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_1_T3_2" />
    </person>
    <person id="ped_211" depart="1415.53">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_0_T3_1 T2_0_T3_0 T1_0_T2_0" />
    </person>
    <person id="ped_212" depart="1422.23">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T2_1_T3_1 T2_1_T3_1.L T3_0_T3_1" />
    </person>
    <person id="ped_213" depart="1428.93">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </person>
    <person id="ped_214" depart="1435.64">
        <walk edges="T3_0_T3_1 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L" />
    </person>
    <person id="ped_215" depart="1442.34">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T2_2_T2_1" />
    </person>
    <person id="ped_216" depart="1449.04">
        <walk edges="T3_0_T3_1 T2_1_T3_1.L T2_1_T3_1 T2_1_T1_1 T2_1_T1_1.L" />
    </person>
    <person id="ped_217" depart="1455.75">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_0_T2_1" />
    </person>
    <person id="ped_218" depart="1462.45">
        <walk edges="T0_1_T0_2 T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L" />
    </person>
    <person id="ped_219" depart="1469.16">
        <walk edges="T2_2_T2_1 T2_1_T3_1" />
    </person>
    <person id="ped_220" depart="1475.86">
        <walk edges="T0_2_T1_2 T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T3_0_T3_1" />
    </person>
    <person id="ped_221" depart="1482.56">
        <walk edges="T4_1_T4_0 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_2_T2_1" />
    </person>
    <person id="ped_222" depart="1489.27">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_1_T1_0 T1_1_T1_2" />
    </person>
    <person id="ped_223" depart="1495.97">
        <walk edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_224" depart="1502.68">
        <walk edges="T4_2_T3_2 T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L" />
    </person>
    <person id="ped_225" depart="1509.38">
        <walk edges="T3_1_T4_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_226" depart="1516.08">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </person>
    <person id="ped_227" depart="1522.79">
        <walk edges="T2_1_T2_2 T2_0_T2_1 T2_0_T3_0" />
    </person>
    <person id="ped_228" depart="1529.49">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_229" depart="1536.20">
        <walk edges="T1_0_T0_0 T1_1_T1_0 T1_2_T1_1 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_230" depart="1542.90">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_231" depart="1549.60">
        <walk edges="T1_1_T1_0 T1_2_T1_1 T2_2_T1_2 T3_2_T2_2" />
    </person>
    <person id="ped_232" depart="1556.31">
        <walk edges="T0_1_T0_2 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_0_T2_1" />
    </person>
    <person id="ped_233" depart="1563.01">
        <walk edges="T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T3_2_T3_1" />
    </person>
    <person id="ped_234" depart="1569.72">
        <walk edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </person>
    <person id="ped_235" depart="1576.42">
        <walk edges="T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_236" depart="1583.12">
        <walk edges="T4_0_T4_1 T4_1_T4_2 T4_2_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </person>
    <person id="ped_237" depart="1589.83">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_238" depart="1596.53">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T2_0_T1_0 T1_0_T1_1 T1_1_T1_2" />
    </person>
    <person id="ped_239" depart="1603.23">
        <walk edges="T0_1_T0_0 T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T3_1_T3_2" />
    </person>
    <person id="ped_240" depart="1609.94">
        <walk edges="T1_0_T0_0 T1_1_T1_0 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_241" depart="1616.64">
        <walk edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L" />
    </person>
    <person id="ped_242" depart="1623.35">
        <walk edges="T3_1_T4_1 T3_2_T3_1" />
    </person>
    <person id="ped_243" depart="1630.05">
        <walk edges="T1_1_T1_0 T1_1_T1_2 T1_2_T2_2" />
    </person>
    <person id="ped_244" depart="1636.75">
        <walk edges="T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L" />
    </person>
    <person id="ped_245" depart="1643.46">
        <walk edges="T4_2_T3_2 T3_2_T4_2 T3_1_T3_2" />
    </person>
    <person id="ped_246" depart="1650.16">
        <walk edges="T2_0_T2_1 T3_0_T2_0 T3_1_T3_0" />
    </person>
    <person id="ped_247" depart="1656.87">
        <walk edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_0" />
    </person>
    <person id="ped_248" depart="1663.57">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T3_1_T3_2 T3_1_T3_0" />
    </person>
    <person id="ped_249" depart="1670.27">
        <walk edges="T2_2_T3_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </person>
    <person id="ped_250" depart="1676.98">
        <walk edges="T2_1_T2_0 T2_1_T2_2 T2_2_T3_2" />
    </person>
    <person id="ped_251" depart="1683.68">
        <walk edges="T3_2_T3_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </person>
    <person id="ped_252" depart="1690.39">
        <walk edges="T2_1_T3_1.L T3_2_T3_1" />
    </person>
    <person id="ped_253" depart="1697.09">
        <walk edges="T3_2_T3_1 T2_2_T3_2 T1_2_T2_2 T1_2_T1_1" />
    </person>
    <person id="ped_254" depart="1703.79">
        <walk edges="T4_1_T4_0 T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_255" depart="1710.50">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_2_T1_1" />
    </person>
    <person id="ped_256" depart="1717.20">
        <walk edges="T2_1_T1_1.L T1_1_T1_2 T1_2_T2_2" />
    </person>
    <person id="ped_257" depart="1723.91">
        <walk edges="T3_0_T2_0 T2_0_T1_0 T1_1_T1_0" />
    </person>
    <person id="ped_258" depart="1730.61">
        <walk edges="T2_2_T2_1 T2_1_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_259" depart="1737.31">
        <walk edges="T0_1_T0_2 T0_2_T1_2 T2_2_T1_2 T3_2_T2_2" />
    </person>
    <person id="ped_260" depart="1744.02">
        <walk edges="T1_1_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_261" depart="1750.72">
        <walk edges="T3_2_T3_1 T2_2_T3_2 T2_2_T1_2 T1_2_T0_2 T0_2_T0_1" />
    </person>
    <person id="ped_262" depart="1757.42">
        <walk edges="T1_1_T0_1.L T0_1_T0_2 T0_2_T1_2" />
    </person>
    <person id="ped_263" depart="1764.13">
        <walk edges="T1_0_T1_1 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_2" />
    </person>
    <person id="ped_264" depart="1770.83">
        <walk edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_2_T0_1" />
    </person>
    <person id="ped_265" depart="1777.54">
        <walk edges="T2_2_T2_1 T2_1_T1_1 T2_1_T1_1.L" />
    </person>
    <person id="ped_266" depart="1784.24">
        <walk edges="T2_0_T2_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </person>
    <person id="ped_267" depart="1790.94">
        <walk edges="T3_0_T3_1 T3_1_T3_2 T2_2_T3_2 T1_2_T2_2 T0_2_T1_2" />
    </person>
    <person id="ped_268" depart="1797.65">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_269" depart="1804.35">
        <walk edges="T2_2_T1_2 T3_2_T2_2 T3_1_T3_2 T3_0_T3_1" />
    </person>
    <person id="ped_270" depart="1811.06">
        <walk edges="T3_0_T3_1 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0 T0_0_T0_1" />
    </person>
    <person id="ped_271" depart="1817.76">
        <walk edges="T3_1_T4_1.L T4_0_T4_1" />
    </person>
    <person id="ped_272" depart="1824.46">
        <walk edges="T3_2_T4_2 T4_1_T4_2" />
    </person>
    <person id="ped_273" depart="1831.17">
        <walk edges="T1_1_T1_2 T1_1_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_274" depart="1837.87">
        <walk edges="T1_2_T0_2 T0_1_T0_2 T0_0_T0_1" />
    </person>
    <person id="ped_275" depart="1844.58">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T2_0_T1_0" />
    </person>
    <person id="ped_276" depart="1851.28">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_1_T1_0 T2_1_T1_1.L" />
    </person>
    <person id="ped_277" depart="1857.98">
        <walk edges="T4_0_T3_0 T3_1_T3_0" />
    </person>
    <person id="ped_278" depart="1864.69">
        <walk edges="T0_1_T0_0 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </person>
    <person id="ped_279" depart="1871.39">
        <walk edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T3_2_T2_2" />
    </person>
    <person id="ped_280" depart="1878.10">
        <walk edges="T3_0_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_281" depart="1884.80">
        <walk edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T4_2_T3_2" />
    </person>
    <person id="ped_282" depart="1891.50">
        <walk edges="T1_0_T2_0 T2_0_T3_0 T3_0_T3_1 T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_283" depart="1898.21">
        <walk edges="T1_0_T2_0 T1_1_T1_0 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_284" depart="1904.91">
        <walk edges="T1_1_T0_1 T1_1_T1_0 T0_0_T1_0" />
    </person>
    <person id="ped_285" depart="1911.61">
        <walk edges="T3_2_T4_2 T2_2_T3_2 T1_2_T2_2 T1_1_T1_2 T1_0_T1_1" />
    </person>
    <person id="ped_286" depart="1918.32">
        <walk edges="T2_2_T1_2 T1_1_T1_2" />
    </person>
    <person id="ped_287" depart="1925.02">
        <walk edges="T1_2_T1_1 T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_288" depart="1931.73">
        <walk edges="T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T1_1_T1_0" />
    </person>
    <person id="ped_289" depart="1938.43">
        <walk edges="T3_1_T3_2 T2_2_T3_2 T1_2_T2_2 T0_2_T1_2" />
    </person>
    <person id="ped_290" depart="1945.13">
        <walk edges="T0_1_T0_0 T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L" />
    </person>
    <person id="ped_291" depart="1951.84">
        <walk edges="T4_0_T3_0 T4_1_T4_0 T3_1_T4_1.L T3_1_T4_1" />
    </person>
    <person id="ped_292" depart="1958.54">
        <walk edges="T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_1_T4_0" />
    </person>
    <person id="ped_293" depart="1965.25">
        <walk edges="T4_1_T4_0 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2" />
    </person>
    <person id="ped_294" depart="1971.95">
        <walk edges="T1_0_T1_1 T2_1_T1_1.L T2_1_T1_1 T2_2_T2_1" />
    </person>
    <person id="ped_295" depart="1978.65">
        <walk edges="T2_0_T3_0 T2_0_T2_1 T3_1_T2_1.L" />
    </person>
    <person id="ped_296" depart="1985.36">
        <walk edges="T1_2_T1_1 T0_2_T1_2 T0_1_T0_2" />
    </person>
    <person id="ped_297" depart="1992.06">
        <walk edges="T1_0_T2_0 T1_1_T1_0 T1_2_T1_1 T0_2_T1_2" />
    </person>
    <person id="ped_298" depart="1998.77">
        <walk edges="T2_1_T2_0 T1_0_T2_0" />
    </person>
    <person id="ped_299" depart="2005.47">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T2_2_T3_2 T2_1_T2_2 T2_1_T1_1" />
    </person>
    <person id="ped_300" depart="2012.17">
        <walk edges="T2_1_T1_1.L T1_0_T1_1 T1_0_T2_0" />
    </person>
    <person id="ped_301" depart="2018.88">
        <walk edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2" />
    </person>
    <person id="ped_302" depart="2025.58">
        <walk edges="T1_2_T0_2 T2_2_T1_2 T2_1_T2_2 T2_0_T2_1 T3_0_T2_0" />
    </person>
    <person id="ped_303" depart="2032.29">
        <walk edges="T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_1_T1_0 T1_2_T1_1 T0_2_T1_2" />
    </person>
    <person id="ped_304" depart="2038.99">
        <walk edges="T3_2_T3_1 T2_2_T3_2 T1_2_T2_2 T0_2_T1_2 T0_1_T0_2" />
    </person>
    <person id="ped_305" depart="2045.69">
        <walk edges="T1_1_T1_0 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_306" depart="2052.40">
        <walk edges="T0_2_T0_1 T1_2_T0_2 T1_1_T1_2" />
    </person>
    <person id="ped_307" depart="2059.10">
        <walk edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_2" />
    </person>
    <person id="ped_308" depart="2065.80">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1" />
    </person>
    <person id="ped_309" depart="2072.51">
        <walk edges="T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_310" depart="2079.21">
        <walk edges="T0_2_T1_2 T0_1_T0_2" />
    </person>
    <person id="ped_311" depart="2085.92">
        <walk edges="T3_1_T3_0 T2_1_T3_1.L T2_1_T3_1 T2_2_T2_1" />
    </person>
    <person id="ped_312" depart="2092.62">
        <walk edges="T0_1_T0_2 T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_1_T4_0" />
    </person>
    <person id="ped_313" depart="2099.32">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T2_2_T3_2 T2_1_T2_2 T2_0_T2_1" />
    </person>
    <person id="ped_314" depart="2106.03">
        <walk edges="T1_2_T1_1 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2 T4_1_T4_2 T4_0_T4_1" />
    </person>
    <person id="ped_315" depart="2112.73">
        <walk edges="T3_0_T4_0 T3_0_T3_1 T3_1_T3_2" />
    </person>
    <person id="ped_316" depart="2119.44">
        <walk edges="T1_0_T1_1 T2_0_T1_0 T3_0_T2_0 T3_1_T3_0" />
    </person>
    <person id="ped_317" depart="2126.14">
        <walk edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </person>
    <person id="ped_318" depart="2132.84">
        <walk edges="T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </person>
    <person id="ped_319" depart="2139.55">
        <walk edges="T1_0_T2_0 T1_1_T1_0 T0_1_T1_1.L" />
    </person>
    <person id="ped_320" depart="2146.25">
        <walk edges="T0_1_T0_0 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_0_T2_1" />
    </person>
    <person id="ped_321" depart="2152.96">
        <walk edges="T2_0_T2_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_322" depart="2159.66">
        <walk edges="T2_1_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </person>
    <person id="ped_323" depart="2166.36">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_1_T1_0 T2_1_T1_1.L" />
    </person>
    <person id="ped_324" depart="2173.07">
        <walk edges="T3_1_T4_1 T3_0_T3_1 T2_0_T3_0" />
    </person>
    <person id="ped_325" depart="2179.77">
        <walk edges="T1_2_T1_1 T2_1_T1_1.L T2_1_T1_1 T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_326" depart="2186.47">
        <walk edges="T3_1_T3_2 T3_1_T3_0 T3_0_T2_0" />
    </person>
    <person id="ped_327" depart="2193.18">
        <walk edges="T1_2_T0_2 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2 T4_1_T4_2" />
    </person>
    <person id="ped_328" depart="2199.88">
        <walk edges="T1_2_T1_1 T1_1_T1_0 T2_0_T1_0" />
    </person>
    <person id="ped_329" depart="2206.59">
        <walk edges="T3_0_T2_0 T2_0_T1_0 T1_1_T1_0 T1_2_T1_1" />
    </person>
    <person id="ped_330" depart="2213.29">
        <walk edges="T1_2_T2_2 T1_1_T1_2 T1_0_T1_1 T2_0_T1_0" />
    </person>
    <person id="ped_331" depart="2219.99">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_1_T1_0 T0_1_T1_1.L" />
    </person>
    <person id="ped_332" depart="2226.70">
        <walk edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T2_0 T2_0_T3_0" />
    </person>
    <person id="ped_333" depart="2233.40">
        <walk edges="T4_1_T4_2 T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T2_0_T1_0" />
    </person>
    <person id="ped_334" depart="2240.11">
        <walk edges="T2_2_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_335" depart="2246.81">
        <walk edges="T1_0_T1_1 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_2" />
    </person>
    <person id="ped_336" depart="2253.51">
        <walk edges="T3_1_T4_1 T3_1_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_337" depart="2260.22">
        <walk edges="T1_2_T0_2 T1_1_T1_2 T1_0_T1_1 T1_0_T2_0" />
    </person>
    <person id="ped_338" depart="2266.92">
        <walk edges="T0_1_T1_1.L T1_1_T1_0 T2_0_T1_0 T3_0_T2_0" />
    </person>
    <person id="ped_339" depart="2273.63">
        <walk edges="T2_2_T2_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_1_T4_0" />
    </person>
    <person id="ped_340" depart="2280.33">
        <walk edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T2_2 T2_2_T1_2" />
    </person>
    <person id="ped_341" depart="2287.03">
        <walk edges="T2_2_T2_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L" />
    </person>
    <person id="ped_342" depart="2293.74">
        <walk edges="T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_343" depart="2300.44">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T2_0_T1_0 T3_0_T2_0 T4_0_T3_0" />
    </person>
    <person id="ped_344" depart="2307.15">
        <walk edges="T4_2_T3_2 T2_2_T3_2 T2_1_T2_2" />
    </person>
    <person id="ped_345" depart="2313.85">
        <walk edges="T3_1_T4_1 T3_0_T3_1 T3_0_T4_0" />
    </person>
    <person id="ped_346" depart="2320.55">
        <walk edges="T4_1_T4_2 T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1" />
    </person>
    <person id="ped_347" depart="2327.26">
        <walk edges="T4_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T2_2" />
    </person>
    <person id="ped_348" depart="2333.96">
        <walk edges="T1_1_T0_1 T1_2_T1_1" />
    </person>
    <person id="ped_349" depart="2340.66">
        <walk edges="T1_1_T1_2 T1_0_T1_1 T2_0_T1_0 T3_0_T2_0 T4_0_T3_0" />
    </person>
    <person id="ped_350" depart="2347.37">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_1_T1_0 T1_1_T2_1" />
    </person>
    <person id="ped_351" depart="2354.07">
        <walk edges="T0_0_T0_1 T0_1_T1_1 T0_1_T1_1.L" />
    </person>
    <person id="ped_352" depart="2360.78">
        <walk edges="T1_0_T0_0 T1_1_T1_0 T1_1_T0_1" />
    </person>
    <person id="ped_353" depart="2367.48">
        <walk edges="T2_1_T2_2 T2_0_T2_1 T1_0_T2_0 T0_0_T1_0" />
    </person>
    <person id="ped_354" depart="2374.18">
        <walk edges="T3_2_T4_2 T2_2_T3_2 T2_1_T2_2 T2_1_T1_1 T2_1_T1_1.L" />
    </person>
    <person id="ped_355" depart="2380.89">
        <walk edges="T3_0_T3_1 T3_0_T2_0 T2_0_T1_0 T1_1_T1_0 T1_2_T1_1" />
    </person>
    <person id="ped_356" depart="2387.59">
        <walk edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_1_T1_0 T0_1_T1_1.L" />
    </person>
    <person id="ped_357" depart="2394.30">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_1_T1_0 T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_358" depart="2401.00">
        <walk edges="T2_1_T2_2 T2_2_T1_2" />
    </person>
    <person id="ped_359" depart="2407.70">
        <walk edges="T3_0_T4_0 T3_1_T3_0 T2_1_T3_1.L" />
    </person>
    <person id="ped_360" depart="2414.41">
        <walk edges="T3_1_T3_0 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_0" />
    </person>
    <person id="ped_361" depart="2421.11">
        <walk edges="T3_0_T2_0 T2_0_T1_0 T1_1_T1_0 T0_1_T1_1.L" />
    </person>
    <person id="ped_362" depart="2427.82">
        <walk edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_363" depart="2434.52">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_364" depart="2441.22">
        <walk edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </person>
    <person id="ped_365" depart="2447.93">
        <walk edges="T2_2_T3_2 T1_2_T2_2 T1_1_T1_2 T1_1_T0_1" />
    </person>
    <person id="ped_366" depart="2454.63">
        <walk edges="T2_2_T3_2 T3_1_T3_2" />
    </person>
    <person id="ped_367" depart="2461.34">
        <walk edges="T3_1_T3_0 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1 T0_0_T0_1" />
    </person>
    <person id="ped_368" depart="2468.04">
        <walk edges="T3_2_T4_2 T2_2_T3_2 T2_1_T2_2 T1_1_T2_1.L" />
    </person>
    <person id="ped_369" depart="2474.74">
        <walk edges="T3_1_T3_0 T2_1_T3_1.L T2_1_T3_1 T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_370" depart="2481.45">
        <walk edges="T3_1_T3_2 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_371" depart="2488.15">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_1_T1_0 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </person>
    <person id="ped_372" depart="2494.85">
        <walk edges="T0_2_T0_1 T1_2_T0_2 T2_2_T1_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0" />
    </person>
    <person id="ped_373" depart="2501.56">
        <walk edges="T3_1_T4_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_374" depart="2508.26">
        <walk edges="T1_0_T2_0 T3_0_T2_0 T3_1_T3_0 T3_2_T3_1" />
    </person>
    <person id="ped_375" depart="2514.97">
        <walk edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_1_T1_0 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_2" />
    </person>
    <person id="ped_376" depart="2521.67">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T2_2_T2_1" />
    </person>
    <person id="ped_377" depart="2528.37">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T2_0_T1_0 T2_1_T2_0 T2_1_T2_2" />
    </person>
    <person id="ped_378" depart="2535.08">
        <walk edges="T4_1_T4_0 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T3_2_T2_2 T2_2_T1_2 T1_2_T0_2" />
    </person>
    <person id="ped_379" depart="2541.78">
        <walk edges="T2_1_T2_0 T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_1_T4_0" />
    </person>
    <person id="ped_380" depart="2548.49">
        <walk edges="T4_0_T4_1 T4_1_T4_2" />
    </person>
    <person id="ped_381" depart="2555.19">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_2_T4_1" />
    </person>
    <person id="ped_382" depart="2561.89">
        <walk edges="T1_0_T1_1 T1_1_T1_2 T1_2_T2_2 T3_2_T2_2" />
    </person>
    <person id="ped_383" depart="2568.60">
        <walk edges="T2_2_T2_1 T2_1_T1_1" />
    </person>
    <person id="ped_384" depart="2575.30">
        <walk edges="T2_2_T2_1 T1_2_T2_2 T0_2_T1_2" />
    </person>
    <person id="ped_385" depart="2582.01">
        <walk edges="T3_1_T3_0 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T1_1_T1_0" />
    </person>
    <person id="ped_386" depart="2588.71">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1 T4_1_T4_2" />
    </person>
    <person id="ped_387" depart="2595.41">
        <walk edges="T0_1_T1_1.L T1_2_T1_1 T2_2_T1_2 T3_2_T2_2" />
    </person>
    <person id="ped_388" depart="2602.12">
        <walk edges="T3_1_T4_1 T3_0_T3_1 T2_0_T3_0" />
    </person>
    <person id="ped_389" depart="2608.82">
        <walk edges="T2_2_T3_2 T1_2_T2_2 T1_1_T1_2 T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_390" depart="2615.53">
        <walk edges="T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_391" depart="2622.23">
        <walk edges="T2_1_T1_1 T2_1_T1_1.L T1_0_T1_1 T0_0_T1_0" />
    </person>
    <person id="ped_392" depart="2628.93">
        <walk edges="T1_1_T2_1.L T2_1_T2_0 T3_0_T2_0" />
    </person>
    <person id="ped_393" depart="2635.64">
        <walk edges="T0_2_T1_2 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_394" depart="2642.34">
        <walk edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_2" />
    </person>
    <person id="ped_395" depart="2649.04">
        <walk edges="T2_0_T3_0 T2_1_T2_0 T2_2_T2_1" />
    </person>
    <person id="ped_396" depart="2655.75">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T2_2_T2_1 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_397" depart="2662.45">
        <walk edges="T3_0_T3_1 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_398" depart="2669.16">
        <walk edges="T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T2_1_T2_0" />
    </person>
    <person id="ped_399" depart="2675.86">
        <walk edges="T2_1_T1_1.L T1_0_T1_1 T1_0_T2_0" />
    </person>
    <person id="ped_400" depart="2682.56">
        <walk edges="T3_0_T3_1 T3_1_T3_0" />
    </person>
    <person id="ped_401" depart="2689.27">
        <walk edges="T2_0_T2_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_2" />
    </person>
    <person id="ped_402" depart="2695.97">
        <walk edges="T3_1_T2_1.L T3_1_T2_1 T3_0_T3_1" />
    </person>
    <person id="ped_403" depart="2702.68">
        <walk edges="T3_0_T3_1 T3_1_T3_2 T2_2_T3_2 T1_2_T2_2 T0_2_T1_2" />
    </person>
    <person id="ped_404" depart="2709.38">
        <walk edges="T3_2_T2_2 T2_2_T1_2 T0_2_T1_2" />
    </person>
    <person id="ped_405" depart="2716.08">
        <walk edges="T0_0_T0_1 T1_0_T0_0 T1_1_T1_0 T1_2_T1_1 T2_2_T1_2 T3_2_T2_2 T4_2_T3_2" />
    </person>
    <person id="ped_406" depart="2722.79">
        <walk edges="T1_0_T1_1 T1_1_T1_2 T0_2_T1_2" />
    </person>
    <person id="ped_407" depart="2729.49">
        <walk edges="T3_2_T2_2 T2_2_T1_2 T1_2_T1_1 T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_408" depart="2736.20">
        <walk edges="T2_2_T1_2 T3_2_T2_2 T3_1_T3_2 T3_0_T3_1" />
    </person>
    <person id="ped_409" depart="2742.90">
        <walk edges="T1_0_T2_0 T0_0_T1_0 T0_1_T0_0" />
    </person>
    <person id="ped_410" depart="2749.60">
        <walk edges="T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_411" depart="2756.31">
        <walk edges="T3_2_T3_1 T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T0_1_T1_1.L" />
    </person>
    <person id="ped_412" depart="2763.01">
        <walk edges="T1_2_T0_2 T1_1_T1_2 T2_1_T1_1.L T2_1_T1_1" />
    </person>
    <person id="ped_413" depart="2769.72">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0 T4_0_T4_1" />
    </person>
    <person id="ped_414" depart="2776.42">
        <walk edges="T4_1_T3_1.L T3_1_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_415" depart="2783.12">
        <walk edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_0_T3_1" />
    </person>
    <person id="ped_416" depart="2789.83">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_0_T0_0 T0_0_T0_1" />
    </person>
    <person id="ped_417" depart="2796.53">
        <walk edges="T0_1_T0_2 T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_2_T4_1" />
    </person>
    <person id="ped_418" depart="2803.23">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T4_1_T3_1.L" />
    </person>
    <person id="ped_419" depart="2809.94">
        <walk edges="T1_2_T2_2 T1_1_T1_2 T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_420" depart="2816.64">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_421" depart="2823.35">
        <walk edges="T3_0_T3_1 T2_0_T3_0 T1_0_T2_0 T0_0_T1_0 T0_1_T0_0 T0_2_T0_1" />
    </person>
    <person id="ped_422" depart="2830.05">
        <walk edges="T3_2_T3_1 T2_2_T3_2 T1_2_T2_2 T1_2_T1_1" />
    </person>
    <person id="ped_423" depart="2836.75">
        <walk edges="T3_2_T3_1 T2_2_T3_2 T2_1_T2_2" />
    </person>
    <person id="ped_424" depart="2843.46">
        <walk edges="T4_0_T3_0 T3_1_T3_0 T2_1_T3_1.L" />
    </person>
    <person id="ped_425" depart="2850.16">
        <walk edges="T1_2_T1_1 T1_2_T2_2 T2_2_T3_2 T3_2_T4_2 T4_2_T4_1" />
    </person>
    <person id="ped_426" depart="2856.87">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T3_1_T3_2 T2_1_T3_1.L" />
    </person>
    <person id="ped_427" depart="2863.57">
        <walk edges="T2_1_T3_1 T2_1_T2_2 T2_2_T3_2" />
    </person>
    <person id="ped_428" depart="2870.27">
        <walk edges="T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T1_2" />
    </person>
    <person id="ped_429" depart="2876.98">
        <walk edges="T4_1_T4_0 T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T2_0_T2_1" />
    </person>
    <person id="ped_430" depart="2883.68">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T3_2_T2_2 T2_2_T1_2" />
    </person>
    <person id="ped_431" depart="2890.39">
        <walk edges="T1_1_T1_2 T1_0_T1_1 T0_0_T1_0" />
    </person>
    <person id="ped_432" depart="2897.09">
        <walk edges="T2_0_T3_0 T3_0_T3_1 T3_1_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_433" depart="2903.79">
        <walk edges="T2_0_T3_0 T3_0_T3_1 T3_1_T4_1" />
    </person>
    <person id="ped_434" depart="2910.50">
        <walk edges="T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_435" depart="2917.20">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T2_2_T2_1" />
    </person>
    <person id="ped_436" depart="2923.91">
        <walk edges="T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_2_T4_1" />
    </person>
    <person id="ped_437" depart="2930.61">
        <walk edges="T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_1_T1_0 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_2" />
    </person>
    <person id="ped_438" depart="2937.31">
        <walk edges="T4_0_T3_0 T3_0_T2_0 T2_1_T2_0 T2_2_T2_1" />
    </person>
    <person id="ped_439" depart="2944.02">
        <walk edges="T4_0_T3_0 T3_0_T2_0 T2_0_T2_1" />
    </person>
    <person id="ped_440" depart="2950.72">
        <walk edges="T3_0_T2_0 T3_1_T3_0 T3_2_T3_1 T2_2_T3_2" />
    </person>
    <person id="ped_441" depart="2957.42">
        <walk edges="T2_2_T3_2 T3_1_T3_2 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_442" depart="2964.13">
        <walk edges="T2_0_T1_0 T2_1_T2_0 T3_1_T2_1.L T3_1_T2_1" />
    </person>
    <person id="ped_443" depart="2970.83">
        <walk edges="T4_1_T4_0 T3_1_T4_1.L T3_1_T4_1 T2_1_T3_1.L T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_444" depart="2977.54">
        <walk edges="T4_0_T3_0 T3_1_T3_0 T3_1_T2_1" />
    </person>
    <person id="ped_445" depart="2984.24">
        <walk edges="T2_0_T3_0 T1_0_T2_0 T0_0_T1_0" />
    </person>
    <person id="ped_446" depart="2990.94">
        <walk edges="T2_1_T2_0 T2_0_T1_0 T1_0_T0_0" />
    </person>
    <person id="ped_447" depart="2997.65">
        <walk edges="T1_0_T2_0 T2_0_T2_1 T2_1_T2_2" />
    </person>
    <person id="ped_448" depart="3004.35">
        <walk edges="T3_0_T2_0 T4_0_T3_0 T4_1_T4_0" />
    </person>
    <person id="ped_449" depart="3011.06">
        <walk edges="T3_0_T2_0 T3_1_T3_0 T3_1_T4_1" />
    </person>
    <person id="ped_450" depart="3017.76">
        <walk edges="T2_1_T3_1.L T2_1_T3_1 T2_0_T2_1 T1_0_T2_0 T0_0_T1_0" />
    </person>
    <person id="ped_451" depart="3024.46">
        <walk edges="T2_2_T3_2 T2_1_T2_2 T1_1_T2_1.L T1_1_T2_1" />
    </person>
    <person id="ped_452" depart="3031.17">
        <walk edges="T4_1_T4_0 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1" />
    </person>
    <person id="ped_453" depart="3037.87">
        <walk edges="T3_0_T4_0 T3_1_T3_0 T2_1_T3_1.L" />
    </person>
    <person id="ped_454" depart="3044.58">
        <walk edges="T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1" />
    </person>
    <person id="ped_455" depart="3051.28">
        <walk edges="T4_1_T3_1.L T3_1_T3_0 T3_0_T2_0" />
    </person>
    <person id="ped_456" depart="3057.98">
        <walk edges="T3_2_T2_2 T2_2_T1_2 T1_2_T1_1" />
    </person>
    <person id="ped_457" depart="3064.69">
        <walk edges="T1_1_T1_2 T0_1_T1_1.L T0_1_T1_1 T0_0_T0_1" />
    </person>
    <person id="ped_458" depart="3071.39">
        <walk edges="T2_1_T3_1 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1 T0_1_T0_2" />
    </person>
    <person id="ped_459" depart="3078.10">
        <walk edges="T1_2_T2_2 T1_1_T1_2 T1_0_T1_1 T1_0_T2_0" />
    </person>
    <person id="ped_460" depart="3084.80">
        <walk edges="T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L T4_1_T3_1.L" />
    </person>
    <person id="ped_461" depart="3091.50">
        <walk edges="T2_2_T1_2 T2_2_T3_2 T3_2_T3_1 T3_1_T3_0 T3_0_T4_0" />
    </person>
    <person id="ped_462" depart="3098.21">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T3_1_T3_2 T3_0_T3_1" />
    </person>
    <person id="ped_463" depart="3104.91">
        <walk edges="T4_1_T4_2 T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L" />
    </person>
    <person id="ped_464" depart="3111.61">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T3_1_T3_2 T2_1_T3_1.L" />
    </person>
    <person id="ped_465" depart="3118.32">
        <walk edges="T1_2_T0_2 T1_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </person>
    <person id="ped_466" depart="3125.02">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T1_0_T2_0 T2_0_T3_0" />
    </person>
    <person id="ped_467" depart="3131.73">
        <walk edges="T4_1_T4_0 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T2_2_T3_2 T1_2_T2_2 T0_2_T1_2" />
    </person>
    <person id="ped_468" depart="3138.43">
        <walk edges="T2_0_T2_1 T1_1_T2_1.L T1_1_T2_1" />
    </person>
    <person id="ped_469" depart="3145.13">
        <walk edges="T1_1_T2_1.L T2_2_T2_1 T2_2_T1_2" />
    </person>
    <person id="ped_470" depart="3151.84">
        <walk edges="T0_0_T1_0 T0_0_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_471" depart="3158.54">
        <walk edges="T4_0_T4_1 T4_1_T3_1" />
    </person>
    <person id="ped_472" depart="3165.25">
        <walk edges="T3_2_T3_1 T3_1_T3_0 T4_0_T3_0" />
    </person>
    <person id="ped_473" depart="3171.95">
        <walk edges="T3_2_T2_2 T3_1_T3_2 T3_0_T3_1 T3_0_T4_0" />
    </person>
    <person id="ped_474" depart="3178.65">
        <walk edges="T3_1_T2_1.L T3_1_T2_1 T4_1_T3_1.L T4_1_T3_1 T4_0_T4_1" />
    </person>
    <person id="ped_475" depart="3185.36">
        <walk edges="T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_2" />
    </person>
    <person id="ped_476" depart="3192.06">
        <walk edges="T1_0_T1_1 T1_1_T2_1" />
    </person>
    <person id="ped_477" depart="3198.77">
        <walk edges="T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L T0_1_T0_0" />
    </person>
    <person id="ped_478" depart="3205.47">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T1_1_T1_0 T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_479" depart="3212.17">
        <walk edges="T2_1_T1_1 T2_2_T2_1 T2_2_T1_2" />
    </person>
    <person id="ped_480" depart="3218.88">
        <walk edges="T0_0_T1_0 T2_0_T1_0 T2_1_T2_0 T2_2_T2_1" />
    </person>
    <person id="ped_481" depart="3225.58">
        <walk edges="T0_1_T0_0 T1_0_T0_0" />
    </person>
    <person id="ped_482" depart="3232.29">
        <walk edges="T3_1_T3_0 T3_0_T2_0 T1_0_T2_0 T0_0_T1_0" />
    </person>
    <person id="ped_483" depart="3238.99">
        <walk edges="T0_0_T1_0 T1_0_T2_0 T2_0_T2_1" />
    </person>
    <person id="ped_484" depart="3245.69">
        <walk edges="T1_1_T0_1 T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </person>
    <person id="ped_485" depart="3252.40">
        <walk edges="T3_2_T3_1 T4_1_T3_1.L" />
    </person>
    <person id="ped_486" depart="3259.10">
        <walk edges="T1_1_T0_1.L T1_1_T0_1 T1_2_T1_1 T2_2_T1_2" />
    </person>
    <person id="ped_487" depart="3265.80">
        <walk edges="T0_2_T0_1 T1_2_T0_2 T2_2_T1_2 T2_1_T2_2 T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_488" depart="3272.51">
        <walk edges="T3_1_T2_1.L T2_0_T2_1 T3_0_T2_0" />
    </person>
    <person id="ped_489" depart="3279.21">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T2_2_T3_2 T1_2_T2_2" />
    </person>
    <person id="ped_490" depart="3285.92">
        <walk edges="T2_0_T3_0 T3_0_T3_1 T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_491" depart="3292.62">
        <walk edges="T3_2_T2_2 T1_2_T2_2 T1_1_T1_2 T1_0_T1_1" />
    </person>
    <person id="ped_492" depart="3299.32">
        <walk edges="T2_0_T1_0 T3_0_T2_0 T3_1_T3_0 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_493" depart="3306.03">
        <walk edges="T0_1_T0_2 T1_1_T0_1.L T1_1_T0_1 T2_1_T1_1.L T2_1_T1_1 T3_1_T2_1.L T3_1_T2_1 T3_2_T3_1" />
    </person>
    <person id="ped_494" depart="3312.73">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_0_T3_1" />
    </person>
    <person id="ped_495" depart="3319.44">
        <walk edges="T0_2_T0_1 T1_2_T0_2 T2_2_T1_2 T2_1_T2_2 T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_496" depart="3326.14">
        <walk edges="T1_0_T0_0 T2_0_T1_0 T3_0_T2_0 T3_1_T3_0 T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_497" depart="3332.84">
        <walk edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_498" depart="3339.55">
        <walk edges="T4_0_T3_0 T3_0_T2_0 T2_0_T1_0 T1_0_T1_1" />
    </person>
    <person id="ped_499" depart="3346.25">
        <walk edges="T2_0_T3_0 T2_0_T2_1 T2_1_T3_1 T2_1_T3_1.L" />
    </person>
    <person id="ped_500" depart="3352.96">
        <walk edges="T4_2_T3_2 T3_2_T2_2 T2_2_T2_1 T2_1_T2_0 T2_0_T1_0" />
    </person>
    <person id="ped_501" depart="3359.66">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T1_0_T2_0 T0_0_T1_0 T0_1_T0_0 T0_2_T0_1" />
    </person>
    <person id="ped_502" depart="3366.36">
        <walk edges="T2_1_T2_0 T2_1_T3_1 T2_1_T3_1.L T4_1_T3_1.L T4_1_T3_1" />
    </person>
    <person id="ped_503" depart="3373.07">
        <walk edges="T3_2_T4_2 T3_1_T3_2 T3_0_T3_1" />
    </person>
    <person id="ped_504" depart="3379.77">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L T4_2_T4_1" />
    </person>
    <person id="ped_505" depart="3386.48">
        <walk edges="T1_2_T1_1 T1_1_T1_0 T1_0_T2_0 T2_0_T3_0 T3_0_T4_0" />
    </person>
    <person id="ped_506" depart="3393.18">
        <walk edges="T2_0_T2_1 T2_1_T2_2 T3_2_T2_2" />
    </person>
    <person id="ped_507" depart="3399.88">
        <walk edges="T3_1_T4_1 T3_1_T3_0 T3_0_T2_0 T2_0_T1_0" />
    </person>
    <person id="ped_508" depart="3406.59">
        <walk edges="T1_1_T1_0 T1_2_T1_1 T2_2_T1_2" />
    </person>
    <person id="ped_509" depart="3413.29">
        <walk edges="T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_510" depart="3419.99">
        <walk edges="T0_2_T0_1 T0_1_T0_0" />
    </person>
    <person id="ped_511" depart="3426.70">
        <walk edges="T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_512" depart="3433.40">
        <walk edges="T4_1_T4_2 T4_2_T3_2 T3_2_T2_2" />
    </person>
    <person id="ped_513" depart="3440.11">
        <walk edges="T3_0_T4_0 T2_0_T3_0 T2_1_T2_0 T2_1_T1_1" />
    </person>
    <person id="ped_514" depart="3446.81">
        <walk edges="T2_0_T1_0 T2_1_T2_0 T2_1_T2_2 T2_2_T3_2 T3_2_T4_2" />
    </person>
    <person id="ped_515" depart="3453.51">
        <walk edges="T4_1_T4_2 T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T2_0_T1_0" />
    </person>
    <person id="ped_516" depart="3460.22">
        <walk edges="T1_1_T1_2 T2_1_T1_1.L T2_1_T1_1 T2_1_T3_1 T2_1_T3_1.L T3_1_T3_0" />
    </person>
    <person id="ped_517" depart="3466.92">
        <walk edges="T4_1_T3_1.L T3_1_T3_2 T4_2_T3_2" />
    </person>
    <person id="ped_518" depart="3473.63">
        <walk edges="T3_2_T4_2 T2_2_T3_2 T2_1_T2_2 T2_1_T1_1 T2_1_T1_1.L" />
    </person>
    <person id="ped_519" depart="3480.33">
        <walk edges="T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1" />
    </person>
    <person id="ped_520" depart="3487.03">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T2_2_T3_2 T1_2_T2_2 T1_1_T1_2 T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_521" depart="3493.74">
        <walk edges="T4_0_T4_1 T4_1_T3_1 T4_1_T3_1.L T3_1_T3_2 T2_2_T3_2 T1_2_T2_2" />
    </person>
    <person id="ped_522" depart="3500.44">
        <walk edges="T2_1_T2_0 T1_1_T2_1.L T1_1_T2_1 T0_1_T1_1.L T0_1_T1_1 T0_0_T0_1" />
    </person>
    <person id="ped_523" depart="3507.15">
        <walk edges="T4_0_T4_1 T3_0_T4_0 T2_0_T3_0 T2_1_T2_0 T2_2_T2_1" />
    </person>
    <person id="ped_524" depart="3513.85">
        <walk edges="T2_0_T1_0 T2_1_T2_0 T2_1_T1_1 T2_1_T1_1.L" />
    </person>
    <person id="ped_525" depart="3520.55">
        <walk edges="T1_2_T2_2 T2_2_T3_2 T3_1_T3_2 T4_1_T3_1.L T4_1_T3_1 T4_1_T4_0" />
    </person>
    <person id="ped_526" depart="3527.26">
        <walk edges="T0_1_T0_2 T0_1_T1_1 T0_1_T1_1.L T1_1_T2_1 T1_1_T2_1.L T2_1_T3_1 T2_1_T3_1.L T3_1_T4_1" />
    </person>
    <person id="ped_527" depart="3533.96">
        <walk edges="T2_0_T3_0 T2_0_T2_1 T3_1_T2_1.L" />
    </person>
    <person id="ped_528" depart="3540.67">
        <walk edges="T2_1_T1_1.L T0_1_T1_1.L T0_1_T1_1" />
    </person>
    <person id="ped_529" depart="3547.37">
        <walk edges="T1_0_T0_0 T1_1_T1_0 T1_1_T1_2 T1_2_T2_2 T2_2_T3_2" />
    </person>
    <person id="ped_530" depart="3554.07">
        <walk edges="T1_1_T1_2 T0_1_T1_1.L T0_1_T1_1 T0_0_T0_1" />
    </person>
    <person id="ped_531" depart="3560.78">
        <walk edges="T0_1_T0_0 T0_1_T1_1 T0_1_T1_1.L T1_1_T1_0 T2_0_T1_0" />
    </person>
    <person id="ped_532" depart="3567.48">
        <walk edges="T1_1_T0_1.L T1_1_T0_1 T1_0_T1_1" />
    </person>
    <person id="ped_533" depart="3574.18">
        <walk edges="T1_2_T0_2 T2_2_T1_2 T3_2_T2_2 T3_1_T3_2 T3_1_T4_1 T3_1_T4_1.L" />
    </person>
    <person id="ped_534" depart="3580.89">
        <walk edges="T2_1_T2_2 T2_2_T1_2" />
    </person>
    <person id="ped_535" depart="3587.59">
        <walk edges="T4_1_T3_1 T4_1_T3_1.L T3_1_T2_1 T3_1_T2_1.L T2_1_T1_1 T2_1_T1_1.L T1_1_T0_1 T1_1_T0_1.L" />
    </person>
    <person id="ped_536" depart="3594.30">
        <walk edges="T4_2_T4_1 T3_2_T4_2 T2_2_T3_2 T1_2_T2_2 T1_1_T1_2 T1_1_T0_1 T1_1_T0_1.L" />
    </person>
</routes>
