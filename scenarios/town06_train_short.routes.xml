<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town06" length="126.8">
        <waypoint x="189.73" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="232.73" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.60" y="19.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="1" town="town06" length="356.5">
        <waypoint x="751.60" y="226.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="663.00" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="578.58" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="513.00" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="427.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="2" town="town06" length="386.7">
        <waypoint x="126.43" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.49" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.90" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="76.85" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="165.20" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="3" town="town06" length="416.8">
        <waypoint x="151.60" y="228.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="167.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="221.73" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="162.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="277.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="4" town="town06" length="194.1">
        <waypoint x="598.40" y="321.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="210.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="584.80" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="5" town="town06" length="247.0">
        <waypoint x="-1.60" y="353.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="230.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="107.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="6" town="town06" length="221.2">
        <waypoint x="42.21" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="115.93" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="189.64" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="263.00" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="7" town="town06" length="148.6">
        <waypoint x="238.12" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="165.20" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="90.29" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="8" town="town06" length="224.8">
        <waypoint x="4.80" y="84.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="159.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.90" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="64.90" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="9" town="town06" length="114.1">
        <waypoint x="231.88" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="175.21" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.56" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="10" town="town06" length="431.3">
        <waypoint x="416.52" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="488.18" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="560.07" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="631.95" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="703.84" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="754.80" y="21.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="758.00" y="93.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="11" town="town06" length="316.4">
        <waypoint x="88.33" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="14.90" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-4.80" y="324.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-8.00" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-8.00" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="12" town="town06" length="247.7">
        <waypoint x="126.00" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="52.60" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="31.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.90" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="13" town="town06" length="264.8">
        <waypoint x="623.15" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="617.20" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="598.40" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="617.20" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="685.00" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="713.00" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="14" town="town06" length="350.1">
        <waypoint x="484.16" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="425.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="322.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.72" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.80" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="15" town="town06" length="370.3">
        <waypoint x="112.31" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="66.43" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="350.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="33.49" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="95.75" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="158.00" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="16" town="town06" length="479.4">
        <waypoint x="295.20" y="338.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.90" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="212.06" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="165.20" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="84.38" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="330.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="373.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="14.90" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="17" town="town06" length="210.2">
        <waypoint x="413.08" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="482.93" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="553.01" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="623.09" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="18" town="town06" length="393.4">
        <waypoint x="24.70" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="87.00" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="134.80" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="213.19" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="277.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="19" town="town06" length="311.0">
        <waypoint x="576.27" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="652.68" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="20" town="town06" length="366.0">
        <waypoint x="451.60" y="357.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="363.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="278.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="219.30" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="160.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="113.97" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="21" town="town06" length="403.4">
        <waypoint x="537.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="481.57" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="425.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="322.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.72" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.80" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="22" town="town06" length="476.8">
        <waypoint x="4.80" y="58.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.90" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="85.00" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="167.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="221.73" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="23" town="town06" length="194.1">
        <waypoint x="176.05" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="132.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="96.77" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="24" town="town06" length="311.1">
        <waypoint x="116.92" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="196.40" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="65.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="319.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="25" town="town06" length="418.2">
        <waypoint x="19.66" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="76.41" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="167.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="237.00" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.10" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="26" town="town06" length="215.8">
        <waypoint x="4.80" y="89.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.90" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="77.78" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="134.29" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="190.80" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="27" town="town06" length="220.0">
        <waypoint x="4.80" y="67.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.90" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="85.00" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="28" town="town06" length="326.6">
        <waypoint x="598.40" y="297.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="617.20" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="673.33" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="284.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="344.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="735.10" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="29" town="town06" length="477.2">
        <waypoint x="90.92" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="92.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="164.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="167.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="237.00" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.10" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="30" town="town06" length="225.1">
        <waypoint x="96.71" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="134.80" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="216.41" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="31" town="town06" length="437.3">
        <waypoint x="478.95" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="195.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="310.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="363.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="280.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="32" town="town06" length="420.0">
        <waypoint x="262.64" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="192.64" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="122.63" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="52.63" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-4.80" y="375.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="323.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="237.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="33" town="town06" length="112.8">
        <waypoint x="83.68" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="48.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="34" town="town06" length="298.7">
        <waypoint x="529.31" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="617.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="685.00" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="713.00" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="35" town="town06" length="406.4">
        <waypoint x="176.77" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="132.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="65.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="340.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="14.90" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="36" town="town06" length="251.9">
        <waypoint x="598.40" y="357.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="617.20" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="685.00" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="37" town="town06" length="156.5">
        <waypoint x="166.20" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="237.00" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.10" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="38" town="town06" length="459.6">
        <waypoint x="598.40" y="322.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="617.20" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="685.00" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="167.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="59.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="748.40" y="16.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="735.10" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="39" town="town06" length="157.4">
        <waypoint x="480.11" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="325.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="430.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="40" town="town06" length="340.7">
        <waypoint x="481.90" y="398.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="428.60" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="322.60" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="278.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="219.30" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="160.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="142.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="41" town="town06" length="337.6">
        <waypoint x="416.35" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="472.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="527.25" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="220.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="42" town="town06" length="302.7">
        <waypoint x="668.24" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="31.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="699.64" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="628.96" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="43" town="town06" length="238.2">
        <waypoint x="295.20" y="221.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.90" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="213.00" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.80" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="44" town="town06" length="311.3">
        <waypoint x="397.58" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="278.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="219.30" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="160.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="86.87" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="45" town="town06" length="247.0">
        <waypoint x="751.60" y="178.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="663.00" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="584.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="46" town="town06" length="339.2">
        <waypoint x="34.30" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="222.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="330.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="373.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="29.64" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="70.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="47" town="town06" length="319.9">
        <waypoint x="292.00" y="292.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.90" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="212.06" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="165.20" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="84.38" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="48" town="town06" length="167.0">
        <waypoint x="265.45" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.60" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="325.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="322.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="49" town="town06" length="344.3">
        <waypoint x="451.60" y="97.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="425.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="322.10" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="213.00" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.80" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="50" town="town06" length="316.1">
        <waypoint x="148.40" y="162.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="132.80" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="65.00" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="61.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="16.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="14.90" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="51" town="town06" length="443.8">
        <waypoint x="148.40" y="181.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="74.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="167.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="235.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="277.40" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="385.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="413.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="52" town="town06" length="218.4">
        <waypoint x="308.00" y="358.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="383.98" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="430.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="502.75" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="53" town="town06" length="394.5">
        <waypoint x="497.59" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="574.76" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="651.93" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="284.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="344.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="735.10" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="54" town="town06" length="487.3">
        <waypoint x="215.29" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="278.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="325.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="324.10" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="385.00" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="445.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="55" town="town06" length="140.6">
        <waypoint x="182.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="237.00" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="56" town="town06" length="318.7">
        <waypoint x="335.22" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="297.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="57" town="town06" length="199.2">
        <waypoint x="267.57" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="346.53" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="19.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="58" town="town06" length="483.1">
        <waypoint x="414.75" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="487.37" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="560.23" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="633.08" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="705.94" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="29.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="731.10" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="59" town="town06" length="257.5">
        <waypoint x="301.60" y="360.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="278.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="208.73" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="138.87" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="69.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="60" town="town06" length="208.4">
        <waypoint x="544.51" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="475.39" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="406.12" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="61" town="town06" length="256.0">
        <waypoint x="672.61" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="608.60" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="544.60" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="480.59" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="416.59" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="62" town="town06" length="382.5">
        <waypoint x="692.65" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="617.20" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="601.60" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="225.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="297.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="617.70" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="652.19" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="63" town="town06" length="247.0">
        <waypoint x="448.40" y="329.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="215.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="474.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="500.55" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="64" town="town06" length="434.2">
        <waypoint x="413.72" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="335.33" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="256.79" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="178.04" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="99.29" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="237.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="65" town="town06" length="216.9">
        <waypoint x="-1.60" y="40.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="17.62" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="74.96" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="29.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="66" town="town06" length="197.2">
        <waypoint x="751.60" y="225.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="663.00" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="584.80" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="67" town="town06" length="349.8">
        <waypoint x="330.36" y="398.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="260.63" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="190.68" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="120.72" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="50.77" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-4.80" y="375.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="68" town="town06" length="262.3">
        <waypoint x="-1.60" y="37.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="28.88" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="94.47" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="165.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="225.63" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="69" town="town06" length="370.6">
        <waypoint x="454.80" y="163.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="231.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="300.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="528.45" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.30" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="598.40" y="370.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="70" town="town06" length="144.5">
        <waypoint x="748.40" y="316.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="748.40" y="282.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="748.40" y="172.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="71" town="town06" length="381.7">
        <waypoint x="598.40" y="231.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="582.80" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="515.00" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="469.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="72" town="town06" length="164.1">
        <waypoint x="484.61" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="325.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="427.90" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="73" town="town06" length="206.8">
        <waypoint x="33.73" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="61.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="16.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="41.81" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="74" town="town06" length="301.9">
        <waypoint x="21.53" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="87.00" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.74" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="237.00" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="75" town="town06" length="212.5">
        <waypoint x="75.60" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="76" town="town06" length="191.6">
        <waypoint x="445.20" y="295.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="231.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="77" town="town06" length="217.5">
        <waypoint x="298.40" y="199.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="80.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="319.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="78" town="town06" length="189.2">
        <waypoint x="442.00" y="32.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="351.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="79" town="town06" length="459.3">
        <waypoint x="151.60" y="85.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="160.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="132.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="65.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="330.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="373.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="29.31" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="80" town="town06" length="291.7">
        <waypoint x="481.59" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="327.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="545.15" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="615.70" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="81" town="town06" length="382.1">
        <waypoint x="661.78" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="725.07" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="39.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="656.95" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="584.80" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="82" town="town06" length="376.7">
        <waypoint x="523.74" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="584.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="660.89" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="754.80" y="223.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="282.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="83" town="town06" length="230.2">
        <waypoint x="-8.00" y="162.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="85.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="14.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="63.38" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="84" town="town06" length="214.9">
        <waypoint x="120.75" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="148.40" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="61.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="132.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="68.79" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="85" town="town06" length="108.4">
        <waypoint x="680.18" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="202.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="86" town="town06" length="399.0">
        <waypoint x="451.60" y="359.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="376.44" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="297.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="234.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="87" town="town06" length="378.6">
        <waypoint x="375.09" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="424.85" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="474.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="528.45" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.30" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="639.44" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="696.58" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="375.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="88" town="town06" length="221.9">
        <waypoint x="80.57" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="45.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="14.90" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="89" town="town06" length="352.1">
        <waypoint x="745.20" y="176.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="729.10" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="673.15" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="617.20" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="545.47" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="90" town="town06" length="309.1">
        <waypoint x="442.00" y="162.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.90" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="65.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="263.53" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="91" town="town06" length="407.6">
        <waypoint x="448.40" y="95.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="471.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="544.56" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="617.72" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="690.87" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="14.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="92" town="town06" length="375.3">
        <waypoint x="301.60" y="32.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="99.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="167.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="301.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="280.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="93" town="town06" length="116.8">
        <waypoint x="380.65" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="322.63" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.47" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="94" town="town06" length="396.6">
        <waypoint x="249.37" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="173.21" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="97.06" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="61.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="16.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="14.90" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="95" town="town06" length="160.1">
        <waypoint x="751.60" y="29.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="690.09" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="96" town="town06" length="420.1">
        <waypoint x="323.63" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="374.94" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="327.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="363.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="280.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="97" town="town06" length="309.2">
        <waypoint x="328.59" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="274.82" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="220.83" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="134.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="98" town="town06" length="473.9">
        <waypoint x="650.17" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="590.58" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="530.99" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="471.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="93.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="223.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="99" town="town06" length="254.8">
        <waypoint x="448.40" y="223.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="474.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="544.65" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="615.20" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="100" town="town06" length="245.3">
        <waypoint x="61.09" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.81" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="204.54" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="101" town="town06" length="355.5">
        <waypoint x="334.61" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="256.07" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="177.68" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="99.29" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="107.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="102" town="town06" length="183.5">
        <waypoint x="308.00" y="362.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="376.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="428.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="472.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="103" town="town06" length="372.8">
        <waypoint x="304.80" y="40.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="385.00" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.90" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="223.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="104" town="town06" length="396.6">
        <waypoint x="298.40" y="209.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="324.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="387.00" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="427.90" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="517.98" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="152.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="105" town="town06" length="171.7">
        <waypoint x="85.12" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="40.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="106" town="town06" length="464.0">
        <waypoint x="-1.60" y="162.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="20.90" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="85.00" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="148.40" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="61.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="167.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="235.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="277.15" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="319.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="107" town="town06" length="458.1">
        <waypoint x="308.00" y="226.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="297.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="389.02" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="430.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="517.88" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.30" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="598.40" y="370.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="108" town="town06" length="410.0">
        <waypoint x="703.06" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="627.08" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="551.10" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="475.49" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="399.72" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="304.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="109" town="town06" length="204.5">
        <waypoint x="151.60" y="166.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="132.80" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="65.00" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="37.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="110" town="town06" length="225.8">
        <waypoint x="301.60" y="181.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="306.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="280.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="111" town="town06" length="482.2">
        <waypoint x="754.80" y="227.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="295.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="705.57" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="636.69" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="567.81" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="513.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="430.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="112" town="town06" length="361.0">
        <waypoint x="451.60" y="47.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="175.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="304.37" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="430.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="113" town="town06" length="450.5">
        <waypoint x="190.15" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="233.21" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.60" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="325.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="376.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="428.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="445.20" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="297.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="114" town="town06" length="204.4">
        <waypoint x="448.40" y="370.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="297.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="115" town="town06" length="258.6">
        <waypoint x="451.60" y="223.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="425.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="304.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="353.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="116" town="town06" length="336.7">
        <waypoint x="601.60" y="219.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="294.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="617.70" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="675.40" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="733.10" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="748.40" y="358.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="117" town="town06" length="250.1">
        <waypoint x="272.62" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="219.73" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="134.80" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="118" town="town06" length="112.3">
        <waypoint x="389.38" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="103.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="119" town="town06" length="255.0">
        <waypoint x="484.28" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="325.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.90" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="120" town="town06" length="158.1">
        <waypoint x="231.64" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="222.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="121" town="town06" length="108.3">
        <waypoint x="388.31" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="334.50" y="398.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="280.60" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="122" town="town06" length="482.8">
        <waypoint x="448.40" y="33.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="471.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="543.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="615.01" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="686.82" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="14.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="67.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="152.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="123" town="town06" length="330.3">
        <waypoint x="295.20" y="162.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="91.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="321.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="385.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="427.15" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="469.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="124" town="town06" length="183.1">
        <waypoint x="458.00" y="356.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="528.45" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.30" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="598.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="364.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="125" town="town06" length="484.8">
        <waypoint x="445.20" y="206.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="83.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="373.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="304.80" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="93.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="126" town="town06" length="483.1">
        <waypoint x="335.63" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="256.83" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="178.18" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="99.55" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="61.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="16.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="14.90" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="127" town="town06" length="481.7">
        <waypoint x="331.92" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="263.11" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="194.29" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="125.48" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="56.66" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="18.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="86.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="128" town="town06" length="192.8">
        <waypoint x="442.00" y="36.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="351.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="129" town="town06" length="311.5">
        <waypoint x="268.53" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="347.01" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="65.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="472.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="130" town="town06" length="207.0">
        <waypoint x="451.60" y="32.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="425.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="381.27" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="131" town="town06" length="309.4">
        <waypoint x="481.29" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="195.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.90" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="132" town="town06" length="280.1">
        <waypoint x="708.22" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="630.06" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="551.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="133" town="town06" length="400.0">
        <waypoint x="451.60" y="296.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="363.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="280.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="213.79" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="142.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="134" town="town06" length="249.8">
        <waypoint x="751.60" y="175.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="663.00" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="584.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="135" town="town06" length="486.9">
        <waypoint x="-4.80" y="162.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="61.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="16.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="16.90" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="74.60" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="167.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="235.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="277.15" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="319.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="136" town="town06" length="326.3">
        <waypoint x="598.40" y="186.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="582.80" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="515.00" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="65.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="427.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="137" town="town06" length="172.6">
        <waypoint x="478.96" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="325.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="414.25" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="138" town="town06" length="379.2">
        <waypoint x="-1.60" y="364.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="288.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="213.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="61.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="14.90" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="139" town="town06" length="145.9">
        <waypoint x="298.40" y="296.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="324.10" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="368.73" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="413.00" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="140" town="town06" length="475.3">
        <waypoint x="714.63" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="48.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="733.10" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="671.55" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="610.00" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="543.22" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="476.45" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="409.67" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="141" town="town06" length="365.3">
        <waypoint x="45.83" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="89.32" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="148.40" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="164.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="92.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="165.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="142" town="town06" length="184.4">
        <waypoint x="332.45" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="143" town="town06" length="291.2">
        <waypoint x="82.64" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="134.80" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="211.72" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="144" town="town06" length="197.2">
        <waypoint x="331.79" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="275.90" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="221.55" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="145" town="town06" length="275.6">
        <waypoint x="409.86" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="272.62" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="203.71" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="146" town="town06" length="346.8">
        <waypoint x="77.34" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="92.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="164.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="134.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="147" town="town06" length="215.0">
        <waypoint x="717.18" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="284.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="754.80" y="328.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="754.80" y="373.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="699.05" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="148" town="town06" length="466.1">
        <waypoint x="148.40" y="74.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="132.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="61.00" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="21.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="92.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="164.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.90" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="149" town="town06" length="345.4">
        <waypoint x="301.60" y="361.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="278.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="219.30" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="160.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="100.27" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="40.54" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-4.80" y="375.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
</routes>
