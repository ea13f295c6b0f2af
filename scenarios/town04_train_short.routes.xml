<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town04" length="369.1">
        <waypoint x="825.52" y="-2.37" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="879.98" y="31.22" z="0.00" pitch="0.0" roll="0.0" yaw="-49.5"/>
        <waypoint x="905.04" y="90.09" z="0.00" pitch="0.0" roll="0.0" yaw="-85.5"/>
        <waypoint x="905.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="913.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="952.22" y="242.92" z="3.98" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="968.41" y="314.06" z="6.63" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="1" town="town04" length="483.8">
        <waypoint x="263.50" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="393.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="215.66" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="283.64" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="351.62" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="419.60" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="487.59" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="2" town="town04" length="154.8">
        <waypoint x="201.60" y="168.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="245.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="323.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="3" town="town04" length="141.3">
        <waypoint x="773.19" y="295.20" z="3.94" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.95" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="863.59" y="216.37" z="2.40" pitch="0.0" roll="0.0" yaw="59.2"/>
    </route>
    <route id="4" town="town04" length="231.7">
        <waypoint x="370.59" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="466.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="5" town="town04" length="342.1">
        <waypoint x="369.31" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="434.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="522.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="603.96" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="6" town="town04" length="327.4">
        <waypoint x="198.40" y="190.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="224.63" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="290.11" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="355.60" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="421.08" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="486.57" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="7" town="town04" length="351.2">
        <waypoint x="622.88" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="209.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="688.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="624.30" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="558.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="8" town="town04" length="267.6">
        <waypoint x="201.60" y="188.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="255.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="323.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="389.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="9" town="town04" length="480.2">
        <waypoint x="491.91" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="557.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="556.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="494.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="432.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="370.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="308.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="10" town="town04" length="142.2">
        <waypoint x="266.73" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="341.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="408.89" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="11" town="town04" length="173.5">
        <waypoint x="548.34" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="557.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="558.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="12" town="town04" length="389.2">
        <waypoint x="326.60" y="348.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="390.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="306.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="229.38" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="402.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="216.20" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="13" town="town04" length="375.8">
        <waypoint x="226.47" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="267.05" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="343.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="404.70" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="466.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="14" town="town04" length="258.9">
        <waypoint x="46.54" y="590.96" z="0.00" pitch="0.0" roll="0.0" yaw="148.5"/>
        <waypoint x="3.59" y="542.89" z="0.00" pitch="0.0" roll="0.0" yaw="112.5"/>
        <waypoint x="-5.80" y="478.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="414.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="349.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="15" town="town04" length="258.6">
        <waypoint x="599.82" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="535.17" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="470.51" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="405.86" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="16" town="town04" length="464.4">
        <waypoint x="198.40" y="339.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="218.20" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="270.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="230.07" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="201.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="17" town="town04" length="240.1">
        <waypoint x="623.93" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="688.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="208.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="684.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="18" town="town04" length="400.3">
        <waypoint x="326.60" y="177.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="226.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="342.70" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="395.00" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="433.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="19" town="town04" length="300.6">
        <waypoint x="598.64" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="576.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="556.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="495.30" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="433.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="20" town="town04" length="463.4">
        <waypoint x="2.09" y="539.30" z="0.00" pitch="0.0" roll="0.0" yaw="112.5"/>
        <waypoint x="-5.80" y="462.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="385.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="316.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="230.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="153.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.75" y="76.10" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
    </route>
    <route id="21" town="town04" length="460.8">
        <waypoint x="61.95" y="259.28" z="4.95" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.05" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="85.37" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="133.59" y="298.40" z="3.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.82" y="298.40" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="244.67" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.23" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="369.75" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="347.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="22" town="town04" length="141.2">
        <waypoint x="201.60" y="273.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="181.82" y="301.60" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="132.60" y="301.60" z="3.56" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.38" y="301.60" z="6.63" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="23" town="town04" length="458.4">
        <waypoint x="-5.80" y="484.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="408.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="331.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="255.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="178.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="106.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="20.03" y="31.20" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
    </route>
    <route id="24" town="town04" length="325.6">
        <waypoint x="670.48" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="197.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="717.68" y="295.20" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="786.55" y="295.20" z="4.76" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="855.48" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="25" town="town04" length="334.9">
        <waypoint x="245.45" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="438.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="382.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="218.20" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="272.00" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="340.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="26" town="town04" length="379.4">
        <waypoint x="347.88" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="390.25" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="468.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="529.70" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="591.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="27" town="town04" length="173.5">
        <waypoint x="9.18" y="76.12" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="5.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="13.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="48.66" y="236.95" z="3.62" pitch="0.0" roll="0.0" yaw="-59.2"/>
    </route>
    <route id="28" town="town04" length="378.5">
        <waypoint x="701.60" y="218.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="717.68" y="295.20" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="789.90" y="295.20" z="4.97" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="862.20" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="934.56" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="964.19" y="332.42" z="5.47" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="29" town="town04" length="235.8">
        <waypoint x="741.81" y="304.80" z="1.99" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="717.68" y="304.80" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="701.60" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="382.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="438.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="647.02" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="30" town="town04" length="251.3">
        <waypoint x="623.97" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="546.09" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="468.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="451.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="233.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="31" town="town04" length="283.9">
        <waypoint x="861.37" y="379.91" z="2.62" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="832.95" y="319.98" z="6.44" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="814.63" y="304.80" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="766.15" y="301.60" z="3.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="717.68" y="301.60" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="698.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="224.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="32" town="town04" length="306.5">
        <waypoint x="676.75" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.54" y="295.20" z="2.22" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.95" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="862.78" y="217.73" z="2.48" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="894.20" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="33" town="town04" length="488.2">
        <waypoint x="201.60" y="373.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="438.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="279.85" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="355.83" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="431.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="354.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="34" town="town04" length="234.2">
        <waypoint x="416.68" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="340.70" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="261.22" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="183.81" y="301.60" z="0.37" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="35" town="town04" length="219.9">
        <waypoint x="371.31" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="433.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="517.90" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="591.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="36" town="town04" length="370.7">
        <waypoint x="296.81" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="390.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.82" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="341.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="37" town="town04" length="237.3">
        <waypoint x="670.23" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="591.46" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="512.72" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="434.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="38" town="town04" length="118.9">
        <waypoint x="363.89" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="304.45" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="245.01" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="39" town="town04" length="430.6">
        <waypoint x="301.86" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="343.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="405.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="467.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="529.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="591.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="40" town="town04" length="245.4">
        <waypoint x="326.60" y="207.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="307.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="253.00" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="170.15" y="301.60" z="1.22" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="41" town="town04" length="302.5">
        <waypoint x="83.51" y="604.52" z="0.00" pitch="0.0" roll="0.0" yaw="175.5"/>
        <waypoint x="18.55" y="567.07" z="0.00" pitch="0.0" roll="0.0" yaw="130.5"/>
        <waypoint x="-5.80" y="494.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="420.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="344.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="42" town="town04" length="329.8">
        <waypoint x="283.36" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="213.75" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="394.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="218.20" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="258.26" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="298.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="43" town="town04" length="222.1">
        <waypoint x="5.80" y="112.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="13.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="53.20" y="244.57" z="4.07" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.50" y="318.03" z="6.58" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="44" town="town04" length="143.9">
        <waypoint x="881.74" y="552.45" z="0.00" pitch="0.0" roll="0.0" yaw="58.5"/>
        <waypoint x="897.40" y="482.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="897.40" y="410.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="45" town="town04" length="293.6">
        <waypoint x="475.72" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="402.68" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="340.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="256.55" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="183.81" y="304.80" z="0.37" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="46" town="town04" length="228.3">
        <waypoint x="599.04" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="556.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="511.98" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="47" town="town04" length="124.0">
        <waypoint x="223.11" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="161.50" y="301.60" z="1.76" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="99.63" y="301.60" z="5.61" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="48" town="town04" length="156.1">
        <waypoint x="326.60" y="195.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="273.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="351.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="49" town="town04" length="244.5">
        <waypoint x="576.60" y="363.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="556.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="486.46" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="416.12" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="50" town="town04" length="323.1">
        <waypoint x="493.94" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="418.57" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="309.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="51" town="town04" length="480.3">
        <waypoint x="701.60" y="361.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="430.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="651.85" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="591.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="514.63" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="466.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="377.41" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="308.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="52" town="town04" length="230.4">
        <waypoint x="5.80" y="144.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="220.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="282.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="374.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="53" town="town04" length="451.0">
        <waypoint x="-2.60" y="459.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="384.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="315.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="234.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.37" y="84.26" z="0.00" pitch="0.0" roll="0.0" yaw="85.5"/>
        <waypoint x="34.60" y="21.34" z="0.00" pitch="0.0" roll="0.0" yaw="40.5"/>
    </route>
    <route id="54" town="town04" length="241.7">
        <waypoint x="326.60" y="389.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="306.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="251.90" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="392.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="55" town="town04" length="486.4">
        <waypoint x="905.80" y="129.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="198.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="268.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="337.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="407.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="476.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="895.40" y="545.34" z="0.00" pitch="0.0" roll="0.0" yaw="-112.5"/>
        <waypoint x="847.01" y="594.71" z="0.00" pitch="0.0" roll="0.0" yaw="-157.5"/>
    </route>
    <route id="56" town="town04" length="305.7">
        <waypoint x="824.63" y="-2.58" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="887.05" y="40.16" z="0.00" pitch="0.0" roll="0.0" yaw="-58.5"/>
        <waypoint x="905.80" y="113.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="190.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="266.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="57" town="town04" length="242.7">
        <waypoint x="40.96" y="224.01" z="2.86" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="66.64" y="278.22" z="6.31" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="62.95" y="337.84" z="5.14" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="32.53" y="390.14" z="2.02" pitch="0.0" roll="0.0" yaw="-120.8"/>
        <waypoint x="5.80" y="443.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="58" town="town04" length="353.9">
        <waypoint x="905.80" y="122.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="913.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="951.65" y="241.97" z="3.92" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="968.41" y="314.06" z="6.63" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="939.34" y="378.70" z="2.69" pitch="0.0" roll="0.0" yaw="-120.8"/>
        <waypoint x="905.80" y="443.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="59" town="town04" length="342.7">
        <waypoint x="678.21" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="635.70" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="593.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="576.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="557.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="516.99" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="477.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="60" town="town04" length="370.5">
        <waypoint x="72.76" y="9.98" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="25.76" y="42.34" z="0.00" pitch="0.0" roll="0.0" yaw="-130.5"/>
        <waypoint x="6.27" y="94.24" z="0.00" pitch="0.0" roll="0.0" yaw="-94.5"/>
        <waypoint x="5.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="13.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="42.40" y="226.43" z="3.00" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="66.20" y="276.30" z="6.17" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="64.46" y="331.28" z="5.62" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="61" town="town04" length="488.6">
        <waypoint x="676.79" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="607.00" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="537.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="467.41" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="397.61" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="258.02" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="438.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="62" town="town04" length="408.7">
        <waypoint x="198.40" y="430.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="377.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="181.82" y="304.80" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="114.43" y="304.80" z="4.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="46.98" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-20.54" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-68.41" y="285.94" z="6.63" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="63" town="town04" length="174.8">
        <waypoint x="427.18" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="466.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="64" town="town04" length="370.0">
        <waypoint x="613.60" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="680.58" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="747.46" y="295.20" z="2.34" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.95" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="862.78" y="217.73" z="2.48" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="894.20" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="65" town="town04" length="140.7">
        <waypoint x="701.60" y="180.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="250.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="321.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="66" town="town04" length="355.0">
        <waypoint x="834.34" y="326.04" z="6.00" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="839.51" y="256.83" z="4.80" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="875.77" y="195.91" z="1.28" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="894.20" y="130.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="885.48" y="61.01" z="0.00" pitch="0.0" roll="0.0" yaw="112.5"/>
        <waypoint x="836.53" y="13.50" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
    </route>
    <route id="67" town="town04" length="486.1">
        <waypoint x="526.26" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="595.70" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="665.14" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="184.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="253.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="322.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="392.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="688.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="68" town="town04" length="350.6">
        <waypoint x="408.06" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.54" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="279.05" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="216.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="150.09" y="304.80" z="2.47" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="85.37" y="304.80" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="67.50" y="318.03" z="6.58" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="69" town="town04" length="162.8">
        <waypoint x="2.60" y="107.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="2.60" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="2.60" y="216.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="2.60" y="270.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="70" town="town04" length="316.2">
        <waypoint x="673.71" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="388.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="688.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="626.39" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="558.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="71" town="town04" length="466.5">
        <waypoint x="169.60" y="304.80" z="1.26" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="92.00" y="304.80" z="6.09" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="17.29" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-61.03" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-48.87" y="237.30" z="3.64" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-12.82" y="176.74" z="0.27" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-5.31" y="93.56" z="0.00" pitch="0.0" roll="0.0" yaw="85.5"/>
    </route>
    <route id="72" town="town04" length="384.5">
        <waypoint x="223.43" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="146.95" y="304.80" z="2.67" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.38" y="304.80" z="6.63" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-18.69" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-68.41" y="285.94" z="6.63" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="-39.02" y="220.75" z="2.66" pitch="0.0" roll="0.0" yaw="59.2"/>
    </route>
    <route id="73" town="town04" length="390.9">
        <waypoint x="576.60" y="345.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="388.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="593.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="661.90" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="414.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="346.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="74" town="town04" length="277.0">
        <waypoint x="369.53" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="300.28" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="231.03" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="412.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="343.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="75" town="town04" length="473.4">
        <waypoint x="244.85" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="438.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="381.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="181.82" y="304.80" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="114.43" y="304.80" z="4.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="46.98" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-20.54" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-68.41" y="285.94" z="6.63" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="76" town="town04" length="238.0">
        <waypoint x="299.72" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="343.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.95" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="77" town="town04" length="162.0">
        <waypoint x="6.85" y="86.91" z="0.00" pitch="0.0" roll="0.0" yaw="-94.5"/>
        <waypoint x="5.80" y="140.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="194.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="248.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="78" town="town04" length="383.1">
        <waypoint x="351.15" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="427.76" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="504.37" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="558.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="657.60" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="183.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="79" town="town04" length="486.1">
        <waypoint x="894.20" y="469.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="400.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="330.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="261.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="192.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="122.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="883.04" y="55.81" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
        <waypoint x="832.63" y="11.89" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
    </route>
    <route id="80" town="town04" length="237.5">
        <waypoint x="-26.41" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="43.07" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="112.48" y="295.20" z="4.82" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.82" y="295.20" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="198.40" y="279.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="81" town="town04" length="485.1">
        <waypoint x="490.48" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="468.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="432.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="380.00" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="285.40" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="82" town="town04" length="364.3">
        <waypoint x="922.35" y="192.75" z="1.11" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="959.56" y="255.26" z="4.71" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="965.70" y="325.84" z="5.88" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="932.61" y="390.01" z="2.02" pitch="0.0" roll="0.0" yaw="-120.8"/>
        <waypoint x="905.80" y="455.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="901.67" y="528.43" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
    </route>
    <route id="83" town="town04" length="363.5">
        <waypoint x="421.04" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="352.00" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="286.84" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="219.72" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="152.68" y="304.80" z="2.31" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="85.37" y="304.80" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="67.50" y="318.03" z="6.58" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="84" town="town04" length="436.6">
        <waypoint x="701.60" y="375.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="436.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="653.72" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="593.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="573.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="557.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="516.99" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="477.00" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="85" town="town04" length="201.0">
        <waypoint x="905.80" y="138.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="913.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="954.39" y="246.57" z="4.19" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="966.51" y="322.33" z="6.11" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="86" town="town04" length="243.7">
        <waypoint x="201.60" y="343.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="404.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="220.08" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="281.00" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="341.93" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="87" town="town04" length="424.5">
        <waypoint x="266.02" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="216.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="125.31" y="304.80" z="4.02" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="54.66" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-16.09" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-68.41" y="285.94" z="6.63" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="-40.50" y="223.25" z="2.81" pitch="0.0" roll="0.0" yaw="59.2"/>
    </route>
    <route id="88" town="town04" length="338.7">
        <waypoint x="-36.20" y="298.40" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="18.38" y="298.40" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="54.96" y="298.40" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="67.05" y="319.98" z="6.44" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="36.51" y="383.47" z="2.41" pitch="0.0" roll="0.0" yaw="-120.8"/>
        <waypoint x="5.80" y="446.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="7.52" y="516.99" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
    </route>
    <route id="89" town="town04" length="481.4">
        <waypoint x="369.02" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="300.25" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="231.49" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="413.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="344.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="275.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="207.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="211.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="90" town="town04" length="373.8">
        <waypoint x="677.32" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="201.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="682.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="630.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="576.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="390.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="91" town="town04" length="234.2">
        <waypoint x="513.96" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="592.02" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="670.08" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="397.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="92" town="town04" length="136.0">
        <waypoint x="451.60" y="367.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="468.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="510.26" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="93" town="town04" length="329.9">
        <waypoint x="394.12" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="433.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="502.57" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="559.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="94" town="town04" length="132.4">
        <waypoint x="894.20" y="493.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="421.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="360.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="95" town="town04" length="459.0">
        <waypoint x="701.60" y="176.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="225.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="717.68" y="295.20" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="766.15" y="295.20" z="3.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.95" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="861.54" y="219.82" z="2.61" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="894.20" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="893.73" y="94.24" z="0.00" pitch="0.0" roll="0.0" yaw="94.5"/>
    </route>
    <route id="96" town="town04" length="387.6">
        <waypoint x="-27.71" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="42.20" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="112.04" y="295.20" z="4.84" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.82" y="295.20" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="198.40" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="204.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="218.88" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="97" town="town04" length="335.7">
        <waypoint x="226.67" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="399.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.18" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="302.43" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="376.67" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="98" town="town04" length="175.9">
        <waypoint x="326.60" y="198.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="256.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="374.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="99" town="town04" length="406.9">
        <waypoint x="201.60" y="179.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="247.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="280.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="383.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="273.39" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="341.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="100" town="town04" length="127.5">
        <waypoint x="676.13" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="363.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="405.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="101" town="town04" length="344.8">
        <waypoint x="201.60" y="360.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="438.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="273.36" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="352.58" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="431.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="433.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="102" town="town04" length="222.6">
        <waypoint x="323.40" y="203.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.00" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="205.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="103" town="town04" length="399.6">
        <waypoint x="894.20" y="460.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="445.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="886.15" y="421.55" z="0.36" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="849.55" y="360.04" z="3.80" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="832.50" y="318.03" z="6.58" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="857.20" y="227.11" z="3.04" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="887.18" y="176.74" z="0.27" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="893.73" y="94.24" z="0.00" pitch="0.0" roll="0.0" yaw="94.5"/>
    </route>
    <route id="104" town="town04" length="342.2">
        <waypoint x="573.40" y="212.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="593.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="670.79" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="197.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="715.69" y="295.20" z="0.37" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="105" town="town04" length="376.5">
        <waypoint x="448.40" y="411.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="368.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="467.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="522.00" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="591.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="647.00" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="715.69" y="298.40" z="0.37" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="106" town="town04" length="205.2">
        <waypoint x="427.98" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="468.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="497.42" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="107" town="town04" length="139.2">
        <waypoint x="34.35" y="212.90" z="2.20" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="65.74" y="274.30" z="6.02" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="61.03" y="342.27" z="4.85" pitch="0.0" roll="0.0" yaw="-120.8"/>
    </route>
    <route id="108" town="town04" length="232.2">
        <waypoint x="540.18" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="465.70" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="386.04" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="309.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="109" town="town04" length="479.4">
        <waypoint x="552.13" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="631.68" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="715.69" y="295.20" z="0.37" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="790.66" y="295.20" z="5.02" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="870.50" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="950.41" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="954.43" y="353.36" z="4.20" pitch="0.0" roll="0.0" yaw="-120.8"/>
    </route>
    <route id="110" town="town04" length="267.7">
        <waypoint x="326.60" y="239.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="307.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="255.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="397.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="111" town="town04" length="481.5">
        <waypoint x="576.60" y="371.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="593.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="670.14" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="398.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="717.68" y="298.40" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="766.15" y="295.20" z="3.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.50" y="281.97" z="6.58" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="112" town="town04" length="408.8">
        <waypoint x="272.69" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="400.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.10" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="306.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="365.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="113" town="town04" length="215.5">
        <waypoint x="198.40" y="348.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="181.82" y="304.80" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.59" y="301.60" z="3.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="85.37" y="301.60" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="23.20" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="114" town="town04" length="286.3">
        <waypoint x="50.89" y="240.70" z="3.84" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.50" y="281.97" z="6.58" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="42.48" y="373.43" z="3.01" pitch="0.0" roll="0.0" yaw="-120.8"/>
        <waypoint x="12.82" y="423.26" z="0.27" pitch="0.0" roll="0.0" yaw="-120.8"/>
        <waypoint x="6.30" y="506.16" z="0.00" pitch="0.0" roll="0.0" yaw="-85.5"/>
    </route>
    <route id="115" town="town04" length="226.4">
        <waypoint x="414.59" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="263.68" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="438.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="116" town="town04" length="433.7">
        <waypoint x="599.90" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="535.61" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="471.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.01" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="308.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="117" town="town04" length="461.1">
        <waypoint x="893.43" y="50.57" z="0.00" pitch="0.0" roll="0.0" yaw="-58.5"/>
        <waypoint x="905.80" y="106.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="913.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="944.42" y="229.82" z="3.20" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="967.96" y="283.99" z="6.51" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="959.03" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="917.03" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="845.04" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="832.95" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="844.78" y="247.96" z="4.27" pitch="0.0" roll="0.0" yaw="59.2"/>
    </route>
    <route id="118" town="town04" length="188.7">
        <waypoint x="478.91" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="416.00" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="353.10" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="290.19" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="119" town="town04" length="376.0">
        <waypoint x="605.41" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="678.28" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="394.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="682.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="630.00" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="573.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="120" town="town04" length="231.6">
        <waypoint x="198.40" y="211.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="214.69" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="291.90" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="369.11" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="121" town="town04" length="370.7">
        <waypoint x="323.40" y="225.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="343.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="387.50" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="431.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="245.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="122" town="town04" length="168.6">
        <waypoint x="225.04" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="181.82" y="304.80" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.59" y="301.60" z="3.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="85.37" y="301.60" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="56.96" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="123" town="town04" length="491.7">
        <waypoint x="5.80" y="127.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="13.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="43.37" y="228.07" z="3.10" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.05" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="54.96" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-17.03" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-59.03" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-61.07" y="257.80" z="4.86" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-31.31" y="207.79" z="1.91" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-5.80" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="124" town="town04" length="383.9">
        <waypoint x="799.75" y="295.20" z="5.58" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.95" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="861.89" y="219.23" z="2.57" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="894.20" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="893.57" y="92.21" z="0.00" pitch="0.0" roll="0.0" yaw="94.5"/>
        <waypoint x="865.83" y="32.74" z="0.00" pitch="0.0" roll="0.0" yaw="139.5"/>
        <waypoint x="805.76" y="6.27" z="0.00" pitch="0.0" roll="0.0" yaw="175.5"/>
    </route>
    <route id="125" town="town04" length="281.3">
        <waypoint x="60.79" y="257.33" z="4.83" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="65.68" y="325.94" z="6.00" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="33.86" y="387.92" z="2.15" pitch="0.0" roll="0.0" yaw="-120.8"/>
        <waypoint x="5.80" y="450.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="8.28" y="520.14" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
    </route>
    <route id="126" town="town04" length="217.1">
        <waypoint x="298.49" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="365.38" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="222.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="127" town="town04" length="366.1">
        <waypoint x="698.40" y="216.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="161.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="649.54" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="593.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="576.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="223.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="335.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="128" town="town04" length="254.1">
        <waypoint x="573.40" y="394.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="243.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="558.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="129" town="town04" length="189.9">
        <waypoint x="597.27" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="576.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="556.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="543.12" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="130" town="town04" length="472.2">
        <waypoint x="323.40" y="358.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="231.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="343.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="414.40" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="485.60" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="166.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="131" town="town04" length="456.0">
        <waypoint x="698.40" y="225.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="161.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="628.63" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="557.28" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="485.92" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="414.56" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="326.60" y="166.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="132" town="town04" length="319.2">
        <waypoint x="894.20" y="475.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="395.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="316.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="236.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="133" town="town04" length="376.9">
        <waypoint x="576.60" y="359.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="593.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="661.90" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="414.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="346.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="134" town="town04" length="289.3">
        <waypoint x="198.40" y="367.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="323.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="222.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="161.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="271.63" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="135" town="town04" length="422.0">
        <waypoint x="423.09" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="487.88" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="552.70" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="617.48" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="209.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="688.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="136" town="town04" length="356.6">
        <waypoint x="386.18" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="243.52" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="422.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="351.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="280.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="137" town="town04" length="265.8">
        <waypoint x="-29.29" y="395.59" z="1.73" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="-62.82" y="338.41" z="5.09" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="-65.53" y="273.39" z="5.84" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="-35.48" y="214.81" z="2.31" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-5.80" y="156.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="138" town="town04" length="294.7">
        <waypoint x="350.40" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.08" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="216.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="130.52" y="304.80" z="3.69" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="56.96" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="139" town="town04" length="307.2">
        <waypoint x="599.81" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="556.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="495.30" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="433.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="140" town="town04" length="315.2">
        <waypoint x="301.06" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="306.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="243.45" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="430.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="141" town="town04" length="299.5">
        <waypoint x="472.50" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="467.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="451.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="431.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="370.30" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="308.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="142" town="town04" length="253.6">
        <waypoint x="576.60" y="374.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="556.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="502.93" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="466.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="395.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="143" town="town04" length="377.8">
        <waypoint x="323.40" y="407.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="366.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="342.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="395.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="433.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="144" town="town04" length="138.6">
        <waypoint x="225.14" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="294.42" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="363.71" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="145" town="town04" length="358.8">
        <waypoint x="-49.32" y="361.94" z="3.69" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="-68.41" y="314.06" z="6.63" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="-43.97" y="229.07" z="3.16" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-12.82" y="176.74" z="0.27" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-5.31" y="93.56" z="0.00" pitch="0.0" roll="0.0" yaw="85.5"/>
        <waypoint x="21.15" y="29.90" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
    </route>
    <route id="146" town="town04" length="231.8">
        <waypoint x="323.40" y="366.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="234.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="341.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="147" town="town04" length="267.4">
        <waypoint x="368.00" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="431.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="224.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="336.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="148" town="town04" length="129.9">
        <waypoint x="424.66" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="359.69" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="294.71" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="149" town="town04" length="199.2">
        <waypoint x="111.40" y="304.80" z="4.88" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="85.37" y="304.80" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="67.05" y="319.98" z="6.44" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="35.94" y="384.42" z="2.36" pitch="0.0" roll="0.0" yaw="-120.8"/>
        <waypoint x="5.80" y="448.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
</routes>
