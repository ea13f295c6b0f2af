<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town03" length="151.0">
        <waypoint x="-1.60" y="271.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.40" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="71.66" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="121.89" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="1" town="town03" length="250.7">
        <waypoint x="241.60" y="451.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="218.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="150.89" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="105.70" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="25.00" y="454.50" z="0.00" pitch="0.0" roll="0.0" yaw="130.5"/>
    </route>
    <route id="2" town="town03" length="440.8">
        <waypoint x="266.75" y="258.75" z="0.00" pitch="0.0" roll="0.0" yaw="-122.2"/>
        <waypoint x="213.47" y="259.10" z="0.00" pitch="0.0" roll="0.0" yaw="122.2"/>
        <waypoint x="192.98" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="150.18" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="161.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="71.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-0.02" y="73.76" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
    </route>
    <route id="3" town="town03" length="364.6">
        <waypoint x="147.17" y="400.00" z="0.00" pitch="0.0" roll="0.0" yaw="27.8"/>
        <waypoint x="203.39" y="370.54" z="0.00" pitch="0.0" roll="0.0" yaw="-10.9"/>
        <waypoint x="264.51" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="329.06" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="360.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="4" town="town03" length="180.1">
        <waypoint x="391.60" y="446.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="407.86" y="473.05" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="450.24" y="450.24" z="0.00" pitch="0.0" roll="0.0" yaw="40.4"/>
        <waypoint x="476.20" y="408.43" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="478.40" y="367.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="5" town="town03" length="343.3">
        <waypoint x="238.40" y="178.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="261.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="316.85" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="372.30" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="406.70" y="-3.20" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
    </route>
    <route id="6" town="town03" length="452.8">
        <waypoint x="484.80" y="208.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="285.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="363.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="467.92" y="437.63" z="0.00" pitch="0.0" roll="0.0" yaw="-121.5"/>
        <waypoint x="408.12" y="479.57" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="388.40" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="406.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="355.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="7" town="town03" length="361.6">
        <waypoint x="8.40" y="431.62" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
        <waypoint x="-1.60" y="362.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="298.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="218.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="145.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-0.02" y="73.76" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
    </route>
    <route id="8" town="town03" length="354.9">
        <waypoint x="91.60" y="440.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="71.88" y="479.57" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="14.23" y="441.13" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
        <waypoint x="-1.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="300.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="220.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="9" town="town03" length="491.3">
        <waypoint x="357.78" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="287.17" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="217.88" y="377.74" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="156.29" y="398.23" z="0.00" pitch="0.0" roll="0.0" yaw="-144.3"/>
        <waypoint x="106.64" y="402.99" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="21.84" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="321.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="272.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="10" town="town03" length="367.1">
        <waypoint x="10.06" y="418.92" z="0.00" pitch="0.0" roll="0.0" yaw="-67.5"/>
        <waypoint x="34.14" y="453.98" z="0.00" pitch="0.0" roll="0.0" yaw="-40.4"/>
        <waypoint x="72.14" y="473.05" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="88.40" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="413.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="110.29" y="401.30" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="160.84" y="391.02" z="0.00" pitch="0.0" roll="0.0" yaw="35.8"/>
        <waypoint x="210.50" y="371.91" z="0.00" pitch="0.0" roll="0.0" yaw="-10.9"/>
        <waypoint x="262.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="11" town="town03" length="227.1">
        <waypoint x="436.61" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="360.92" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="285.23" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="209.53" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="12" town="town03" length="146.2">
        <waypoint x="88.40" y="319.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="107.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="158.97" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="13" town="town03" length="351.8">
        <waypoint x="235.20" y="67.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="146.61" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="74.08" y="6.49" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="20.80" y="40.40" z="0.00" pitch="0.0" roll="0.0" yaw="-121.5"/>
        <waypoint x="4.80" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="14" town="town03" length="203.9">
        <waypoint x="317.57" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="372.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="391.60" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="409.31" y="129.15" z="0.00" pitch="0.0" roll="0.0" yaw="-100.9"/>
    </route>
    <route id="15" town="town03" length="254.9">
        <waypoint x="241.60" y="300.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="216.11" y="376.81" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="162.65" y="393.66" z="0.00" pitch="0.0" roll="0.0" yaw="-144.3"/>
        <waypoint x="108.41" y="403.93" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="91.60" y="411.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="16" town="town03" length="447.4">
        <waypoint x="391.60" y="37.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="371.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="301.81" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="262.60" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="161.82" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="106.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="17" town="town03" length="440.2">
        <waypoint x="324.30" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="364.83" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="161.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="469.63" y="51.97" z="0.00" pitch="0.0" roll="0.0" yaw="112.5"/>
        <waypoint x="429.95" y="11.16" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
        <waypoint x="374.30" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="18" town="town03" length="163.9">
        <waypoint x="152.14" y="400.99" z="0.00" pitch="0.0" roll="0.0" yaw="-152.2"/>
        <waypoint x="106.64" y="402.99" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="21.84" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="6.49" y="405.92" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
    </route>
    <route id="19" town="town03" length="215.4">
        <waypoint x="91.60" y="22.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="71.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="0.43" y="71.88" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="17.65" y="34.10" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
    </route>
    <route id="20" town="town03" length="175.7">
        <waypoint x="128.86" y="406.11" z="0.00" pitch="0.0" roll="0.0" yaw="10.9"/>
        <waypoint x="179.48" y="378.15" z="0.00" pitch="0.0" roll="0.0" yaw="27.8"/>
        <waypoint x="219.76" y="375.11" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="291.64" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="21" town="town03" length="299.2">
        <waypoint x="244.80" y="24.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="72.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="329.12" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="473.51" y="74.08" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
    </route>
    <route id="22" town="town03" length="283.5">
        <waypoint x="484.80" y="211.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="264.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="318.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="415.98" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="373.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="23" town="town03" length="317.9">
        <waypoint x="481.60" y="324.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="460.85" y="447.65" z="0.00" pitch="0.0" roll="0.0" yaw="-130.5"/>
        <waypoint x="408.12" y="479.57" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="388.40" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="415.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="24" town="town03" length="221.9">
        <waypoint x="238.40" y="454.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="407.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="264.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.20" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="371.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="25" town="town03" length="213.7">
        <waypoint x="-1.60" y="334.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.40" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="71.47" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="121.51" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="26" town="town03" length="339.3">
        <waypoint x="59.11" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="88.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="161.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="108.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="185.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="27" town="town03" length="423.1">
        <waypoint x="391.60" y="66.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="413.15" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="173.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="306.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="460.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="28" town="town03" length="271.7">
        <waypoint x="238.40" y="116.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="264.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="371.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="406.24" y="-0.02" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
    </route>
    <route id="29" town="town03" length="264.5">
        <waypoint x="289.57" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="355.68" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="420.35" y="3.72" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
        <waypoint x="468.58" y="43.45" z="0.00" pitch="0.0" roll="0.0" yaw="-58.5"/>
        <waypoint x="481.60" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="30" town="town03" length="451.9">
        <waypoint x="421.46" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="372.71" y="214.63" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
        <waypoint x="396.44" y="153.32" z="0.00" pitch="0.0" roll="0.0" yaw="54.2"/>
        <waypoint x="400.37" y="108.52" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
        <waypoint x="388.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="408.12" y="0.43" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="454.77" y="25.23" z="0.00" pitch="0.0" roll="0.0" yaw="-49.5"/>
        <waypoint x="482.73" y="71.35" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
        <waypoint x="484.80" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="31" town="town03" length="333.7">
        <waypoint x="232.00" y="29.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="161.55" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="45.69" y="13.80" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
        <waypoint x="5.77" y="63.36" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="1.60" y="126.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="32" town="town03" length="135.6">
        <waypoint x="352.99" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="285.19" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="217.40" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="33" town="town03" length="387.2">
        <waypoint x="73.86" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="154.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="19.55" y="31.88" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
        <waypoint x="71.88" y="0.43" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="91.60" y="19.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="34" town="town03" length="417.5">
        <waypoint x="427.93" y="466.21" z="0.00" pitch="0.0" roll="0.0" yaw="22.5"/>
        <waypoint x="473.05" y="407.86" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="458.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="408.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="388.40" y="371.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="318.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="407.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="420.00" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="35" town="town03" length="205.8">
        <waypoint x="131.39" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="173.55" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="215.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="241.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="60.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="72.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="262.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="36" town="town03" length="426.9">
        <waypoint x="210.24" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="142.24" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="74.08" y="6.49" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="19.34" y="42.78" z="0.00" pitch="0.0" roll="0.0" yaw="-121.5"/>
        <waypoint x="4.80" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="163.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="37" town="town03" length="358.0">
        <waypoint x="475.20" y="214.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="154.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="457.54" y="38.32" z="0.00" pitch="0.0" roll="0.0" yaw="130.4"/>
        <waypoint x="407.86" y="6.95" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="391.60" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="65.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="402.99" y="106.64" z="0.00" pitch="0.0" roll="0.0" yaw="-62.2"/>
    </route>
    <route id="38" town="town03" length="197.0">
        <waypoint x="270.09" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="204.66" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="139.01" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.76" y="480.02" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    </route>
    <route id="39" town="town03" length="302.4">
        <waypoint x="20.68" y="439.40" z="0.00" pitch="0.0" roll="0.0" yaw="-58.5"/>
        <waypoint x="74.08" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="160.01" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="220.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="311.23" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="40" town="town03" length="394.3">
        <waypoint x="452.88" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="155.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="457.66" y="38.46" z="0.00" pitch="0.0" roll="0.0" yaw="130.4"/>
        <waypoint x="407.86" y="6.95" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="391.60" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="65.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="402.99" y="106.64" z="0.00" pitch="0.0" roll="0.0" yaw="-62.2"/>
    </route>
    <route id="41" town="town03" length="222.0">
        <waypoint x="88.40" y="29.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="107.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="180.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="217.40" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="283.79" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="42" town="town03" length="121.1">
        <waypoint x="88.40" y="424.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="413.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="110.29" y="401.30" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="172.78" y="382.43" z="0.00" pitch="0.0" roll="0.0" yaw="35.7"/>
    </route>
    <route id="43" town="town03" length="408.2">
        <waypoint x="14.90" y="37.77" z="0.00" pitch="0.0" roll="0.0" yaw="58.5"/>
        <waypoint x="67.82" y="1.40" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="135.06" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="208.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="270.58" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="338.62" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="406.24" y="-0.02" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
    </route>
    <route id="44" town="town03" length="301.0">
        <waypoint x="484.80" y="106.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="181.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="259.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="331.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="483.20" y="406.70" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
    </route>
    <route id="45" town="town03" length="195.3">
        <waypoint x="88.40" y="338.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="72.30" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="60.00" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="220.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="46" town="town03" length="388.0">
        <waypoint x="28.58" y="448.86" z="0.00" pitch="0.0" roll="0.0" yaw="-49.6"/>
        <waypoint x="74.08" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="176.37" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="220.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="331.59" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="408.87" y="472.80" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
    </route>
    <route id="47" town="town03" length="419.2">
        <waypoint x="181.22" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="106.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="163.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="21.40" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="30.00" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="91.60" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="48" town="town03" length="218.7">
        <waypoint x="431.95" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="413.15" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="403.92" y="108.41" z="0.00" pitch="0.0" roll="0.0" yaw="-62.2"/>
        <waypoint x="395.60" y="159.96" z="0.00" pitch="0.0" roll="0.0" yaw="-125.7"/>
        <waypoint x="375.03" y="209.77" z="0.00" pitch="0.0" roll="0.0" yaw="-79.1"/>
        <waypoint x="391.60" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="49" town="town03" length="466.8">
        <waypoint x="453.72" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="143.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="472.94" y="71.68" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="431.37" y="15.76" z="0.00" pitch="0.0" roll="0.0" yaw="148.5"/>
        <waypoint x="361.42" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="289.41" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="217.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="50" town="town03" length="459.2">
        <waypoint x="345.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="406.24" y="-0.02" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="452.97" y="23.70" z="0.00" pitch="0.0" roll="0.0" yaw="-40.5"/>
        <waypoint x="479.57" y="71.88" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
        <waypoint x="458.16" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="411.15" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="334.45" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="272.59" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="210.74" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="51" town="town03" length="218.1">
        <waypoint x="241.60" y="303.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="366.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="218.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="196.64" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="52" town="town03" length="433.9">
        <waypoint x="244.80" y="358.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="408.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="218.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="163.15" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="71.35" y="482.73" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="22.96" y="457.04" z="0.00" pitch="0.0" roll="0.0" yaw="130.5"/>
        <waypoint x="0.43" y="408.12" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="-1.60" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="53" town="town03" length="236.2">
        <waypoint x="408.00" y="119.01" z="0.00" pitch="0.0" roll="0.0" yaw="-79.1"/>
        <waypoint x="391.39" y="165.80" z="0.00" pitch="0.0" roll="0.0" yaw="-125.7"/>
        <waypoint x="375.59" y="212.65" z="0.00" pitch="0.0" roll="0.0" yaw="-79.1"/>
        <waypoint x="407.70" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="420.00" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="259.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="54" town="town03" length="246.4">
        <waypoint x="216.88" y="216.98" z="0.00" pitch="0.0" roll="0.0" yaw="45.0"/>
        <waypoint x="220.90" y="213.47" z="0.00" pitch="0.0" roll="0.0" yaw="32.2"/>
        <waypoint x="238.40" y="192.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="148.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="74.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="259.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="55" town="town03" length="157.2">
        <waypoint x="418.66" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="413.15" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="388.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="408.12" y="0.43" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="430.62" y="7.98" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
    </route>
    <route id="56" town="town03" length="283.2">
        <waypoint x="484.80" y="210.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="263.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="318.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="408.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="388.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="57" town="town03" length="235.2">
        <waypoint x="407.66" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="316.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="58" town="town03" length="262.7">
        <waypoint x="333.76" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="158.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="208.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="59" town="town03" length="336.9">
        <waypoint x="475.20" y="183.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="458.16" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="411.15" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="329.12" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.60" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="238.40" y="74.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="60" town="town03" length="141.8">
        <waypoint x="336.64" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="266.05" y="488.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="195.38" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="61" town="town03" length="330.7">
        <waypoint x="46.67" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="6.95" y="407.86" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
        <waypoint x="29.76" y="450.24" z="0.00" pitch="0.0" roll="0.0" yaw="-49.6"/>
        <waypoint x="72.14" y="473.05" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="88.40" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="413.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="110.29" y="401.30" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="167.61" y="386.15" z="0.00" pitch="0.0" roll="0.0" yaw="35.7"/>
    </route>
    <route id="62" town="town03" length="402.3">
        <waypoint x="244.80" y="413.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="329.96" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="374.30" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="452.60" y="447.48" z="0.00" pitch="0.0" roll="0.0" yaw="49.6"/>
        <waypoint x="473.51" y="405.92" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="475.20" y="322.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="63" town="town03" length="384.0">
        <waypoint x="475.20" y="293.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="259.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="169.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="458.16" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="413.15" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="388.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="372.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="368.03" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="64" town="town03" length="470.2">
        <waypoint x="481.60" y="172.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="310.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="463.60" y="444.44" z="0.00" pitch="0.0" roll="0.0" yaw="-130.5"/>
        <waypoint x="408.12" y="479.57" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="388.40" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="415.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="65" town="town03" length="312.3">
        <waypoint x="458.55" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="405.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.65" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.10" y="266.53" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="241.60" y="287.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="358.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="66" town="town03" length="308.0">
        <waypoint x="157.02" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="217.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="310.49" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="374.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="454.99" y="25.48" z="0.00" pitch="0.0" roll="0.0" yaw="-49.5"/>
    </route>
    <route id="67" town="town03" length="216.9">
        <waypoint x="244.80" y="58.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="130.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="194.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.65" y="256.07" z="0.00" pitch="0.0" roll="0.0" yaw="-122.2"/>
    </route>
    <route id="68" town="town03" length="404.9">
        <waypoint x="481.60" y="338.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="480.02" y="406.24" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="451.27" y="457.76" z="0.00" pitch="0.0" roll="0.0" yaw="-139.5"/>
        <waypoint x="406.24" y="480.02" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="329.32" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="238.40" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="422.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="69" town="town03" length="215.7">
        <waypoint x="235.20" y="420.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="349.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="285.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.35" y="223.93" z="0.00" pitch="0.0" roll="0.0" yaw="57.8"/>
    </route>
    <route id="70" town="town03" length="378.7">
        <waypoint x="215.81" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.15" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="106.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="185.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="71" town="town03" length="149.8">
        <waypoint x="421.10" y="4.03" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
        <waypoint x="472.95" y="51.62" z="0.00" pitch="0.0" roll="0.0" yaw="-67.5"/>
        <waypoint x="481.60" y="124.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="72" town="town03" length="287.8">
        <waypoint x="36.56" y="23.96" z="0.00" pitch="0.0" roll="0.0" yaw="-139.6"/>
        <waypoint x="9.85" y="61.58" z="0.00" pitch="0.0" roll="0.0" yaw="-112.5"/>
        <waypoint x="4.80" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="163.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="301.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="73" town="town03" length="361.6">
        <waypoint x="88.40" y="357.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="310.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="72.30" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="60.00" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="145.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-0.02" y="73.76" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
    </route>
    <route id="74" town="town03" length="474.0">
        <waypoint x="388.40" y="429.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="408.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="371.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="238.40" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="287.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="213.47" y="259.10" z="0.00" pitch="0.0" roll="0.0" yaw="122.2"/>
        <waypoint x="192.98" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="150.18" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="75" town="town03" length="353.9">
        <waypoint x="91.60" y="432.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="107.70" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="182.31" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="331.54" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="405.92" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
    </route>
    <route id="76" town="town03" length="239.5">
        <waypoint x="272.67" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="261.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="244.80" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="74.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="152.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="257.38" y="212.39" z="0.00" pitch="0.0" roll="0.0" yaw="-32.2"/>
    </route>
    <route id="77" town="town03" length="356.1">
        <waypoint x="407.80" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="161.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="469.63" y="51.97" z="0.00" pitch="0.0" roll="0.0" yaw="112.5"/>
        <waypoint x="429.95" y="11.16" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
        <waypoint x="374.30" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="78" town="town03" length="413.0">
        <waypoint x="4.80" y="283.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="352.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="10.69" y="420.45" z="0.00" pitch="0.0" roll="0.0" yaw="-67.5"/>
        <waypoint x="57.20" y="468.33" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
        <waypoint x="124.94" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="193.77" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="79" town="town03" length="246.9">
        <waypoint x="178.29" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="91.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="337.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="411.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="80" town="town03" length="110.7">
        <waypoint x="460.75" y="42.93" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
        <waypoint x="417.93" y="9.65" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
        <waypoint x="363.28" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="81" town="town03" length="245.4">
        <waypoint x="235.20" y="458.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="407.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="216.11" y="376.81" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="146.80" y="403.81" z="0.00" pitch="0.0" roll="0.0" yaw="-152.2"/>
        <waypoint x="73.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="82" town="town03" length="457.2">
        <waypoint x="88.40" y="442.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="413.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="110.29" y="401.30" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="171.76" y="383.17" z="0.00" pitch="0.0" roll="0.0" yaw="35.7"/>
        <waypoint x="219.76" y="375.11" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="302.95" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="371.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="391.60" y="408.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="405.92" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
    </route>
    <route id="83" town="town03" length="131.9">
        <waypoint x="205.73" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="139.79" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.59" y="3.32" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
    </route>
    <route id="84" town="town03" length="458.9">
        <waypoint x="116.55" y="407.52" z="0.00" pitch="0.0" roll="0.0" yaw="169.1"/>
        <waypoint x="108.41" y="403.93" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="91.60" y="413.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="71.88" y="479.57" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="20.00" y="448.65" z="0.00" pitch="0.0" roll="0.0" yaw="130.5"/>
        <waypoint x="-0.02" y="406.24" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="-1.60" y="328.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.40" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="58.00" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="85" town="town03" length="237.4">
        <waypoint x="88.40" y="117.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="71.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="0.43" y="71.88" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="24.97" y="25.53" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
        <waypoint x="71.11" y="0.61" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
    </route>
    <route id="86" town="town03" length="491.2">
        <waypoint x="238.40" y="25.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="261.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="316.85" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="372.30" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="437.36" y="8.16" z="0.00" pitch="0.0" roll="0.0" yaw="-31.5"/>
        <waypoint x="479.40" y="58.81" z="0.00" pitch="0.0" roll="0.0" yaw="-67.5"/>
        <waypoint x="484.80" y="125.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="182.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="259.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="87" town="town03" length="382.3">
        <waypoint x="364.08" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.71" y="463.43" z="0.00" pitch="0.0" roll="0.0" yaw="31.5"/>
        <waypoint x="473.05" y="407.86" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="458.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="408.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="391.60" y="408.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="372.30" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="328.93" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="88" town="town03" length="309.7">
        <waypoint x="235.20" y="455.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="405.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="317.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="213.47" y="259.10" z="0.00" pitch="0.0" roll="0.0" yaw="122.2"/>
        <waypoint x="192.98" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="122.00" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="89" town="town03" length="202.7">
        <waypoint x="244.80" y="21.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="64.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="150.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="192.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="256.07" y="215.35" z="0.00" pitch="0.0" roll="0.0" yaw="-32.2"/>
    </route>
    <route id="90" town="town03" length="341.9">
        <waypoint x="297.50" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="262.60" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.30" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="108.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="72.14" y="6.95" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="38.10" y="22.65" z="0.00" pitch="0.0" roll="0.0" yaw="-139.6"/>
    </route>
    <route id="91" town="town03" length="212.1">
        <waypoint x="91.60" y="201.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="72.30" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="152.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="92" town="town03" length="394.4">
        <waypoint x="232.00" y="30.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="155.07" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="105.70" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="38.46" y="22.34" z="0.00" pitch="0.0" roll="0.0" yaw="-139.6"/>
        <waypoint x="6.95" y="72.14" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="21.84" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="64.02" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="106.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="93" town="town03" length="366.0">
        <waypoint x="59.59" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="163.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="281.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="343.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="3.32" y="406.41" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
    </route>
    <route id="94" town="town03" length="223.0">
        <waypoint x="270.78" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="333.24" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="95" town="town03" length="398.2">
        <waypoint x="68.95" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="328.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="29.64" y="450.10" z="0.00" pitch="0.0" roll="0.0" yaw="-49.6"/>
        <waypoint x="74.08" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="150.96" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="96" town="town03" length="151.5">
        <waypoint x="410.07" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="323.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="97" town="town03" length="246.4">
        <waypoint x="420.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="164.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="277.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="98" town="town03" length="220.3">
        <waypoint x="70.32" y="7.39" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="29.15" y="30.47" z="0.00" pitch="0.0" roll="0.0" yaw="-130.4"/>
        <waypoint x="6.95" y="72.14" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="21.84" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="71.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="91.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="117.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="99" town="town03" length="196.1">
        <waypoint x="388.40" y="422.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="343.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="405.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="100" town="town03" length="239.7">
        <waypoint x="221.52" y="266.92" z="0.00" pitch="0.0" roll="0.0" yaw="147.8"/>
        <waypoint x="213.47" y="259.10" z="0.00" pitch="0.0" roll="0.0" yaw="122.2"/>
        <waypoint x="192.98" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.00" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="74.30" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="101" town="town03" length="356.0">
        <waypoint x="391.60" y="443.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="372.30" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.00" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="163.15" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="69.29" y="482.24" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    </route>
    <route id="102" town="town03" length="415.8">
        <waypoint x="-1.60" y="187.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="118.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="7.16" y="51.35" z="0.00" pitch="0.0" roll="0.0" yaw="67.5"/>
        <waypoint x="54.18" y="5.99" z="0.00" pitch="0.0" roll="0.0" yaw="22.5"/>
        <waypoint x="121.37" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="182.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="259.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="103" town="town03" length="305.7">
        <waypoint x="248.00" y="360.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="329.12" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="479.57" y="408.12" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="467.31" y="438.62" z="0.00" pitch="0.0" roll="0.0" yaw="-121.5"/>
    </route>
    <route id="104" town="town03" length="218.6">
        <waypoint x="46.46" y="462.91" z="0.00" pitch="0.0" roll="0.0" yaw="-31.5"/>
        <waypoint x="107.70" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="163.15" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.60" y="478.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="478.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="105" town="town03" length="376.2">
        <waypoint x="443.65" y="464.23" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
        <waypoint x="372.30" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="300.00" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="220.60" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="149.08" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.30" y="483.20" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    </route>
    <route id="106" town="town03" length="341.7">
        <waypoint x="91.60" y="182.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="72.30" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="60.00" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="327.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="26.70" y="446.65" z="0.00" pitch="0.0" roll="0.0" yaw="-49.6"/>
    </route>
    <route id="107" town="town03" length="387.2">
        <waypoint x="372.35" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="306.05" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="262.60" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="174.00" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="415.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="108" town="town03" length="362.4">
        <waypoint x="475.20" y="161.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="453.54" y="33.63" z="0.00" pitch="0.0" roll="0.0" yaw="130.4"/>
        <waypoint x="405.92" y="6.49" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="328.31" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="261.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="244.80" y="19.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="109" town="town03" length="203.7">
        <waypoint x="481.60" y="344.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="406.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="319.89" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="110" town="town03" length="427.6">
        <waypoint x="56.68" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="71.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="91.60" y="413.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="107.70" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="182.31" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="331.54" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="405.92" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
    </route>
    <route id="111" town="town03" length="371.8">
        <waypoint x="232.00" y="28.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="161.55" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="34.57" y="21.45" z="0.00" pitch="0.0" roll="0.0" yaw="-139.5"/>
        <waypoint x="3.32" y="73.59" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="1.60" y="165.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="112" town="town03" length="194.5">
        <waypoint x="241.60" y="449.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="218.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="145.97" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.76" y="480.02" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    </route>
    <route id="113" town="town03" length="139.4">
        <waypoint x="91.60" y="412.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="107.70" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.91" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="114" town="town03" length="151.3">
        <waypoint x="350.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="406.20" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="358.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="115" town="town03" length="223.9">
        <waypoint x="91.60" y="418.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="107.70" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="185.15" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="116" town="town03" length="484.2">
        <waypoint x="209.59" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="215.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="241.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="60.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="72.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="329.12" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="473.05" y="72.14" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="437.06" y="19.24" z="0.00" pitch="0.0" roll="0.0" yaw="148.5"/>
        <waypoint x="374.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="117" town="town03" length="452.0">
        <waypoint x="312.53" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="364.83" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="146.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="473.51" y="74.08" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="439.60" y="20.80" z="0.00" pitch="0.0" roll="0.0" yaw="148.5"/>
        <waypoint x="374.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="118" town="town03" length="434.3">
        <waypoint x="388.40" y="436.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="321.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="407.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="420.00" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="161.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="476.68" y="73.59" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
    </route>
    <route id="119" town="town03" length="286.9">
        <waypoint x="316.23" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.60" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="244.80" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="165.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="261.59" y="215.45" z="0.00" pitch="0.0" roll="0.0" yaw="-45.0"/>
        <waypoint x="259.10" y="266.53" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="241.60" y="285.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="120" town="town03" length="165.3">
        <waypoint x="137.36" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="105.70" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="30.82" y="24.65" z="0.00" pitch="0.0" roll="0.0" yaw="-139.5"/>
        <waypoint x="3.32" y="73.59" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
    </route>
    <route id="121" town="town03" length="462.4">
        <waypoint x="59.40" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="306.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="173.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.84" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="64.02" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="106.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="122" town="town03" length="312.2">
        <waypoint x="209.29" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="263.48" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="317.89" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="372.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="391.60" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="409.35" y="128.98" z="0.00" pitch="0.0" roll="0.0" yaw="-100.9"/>
    </route>
    <route id="123" town="town03" length="351.3">
        <waypoint x="-1.60" y="269.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.40" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="60.00" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="88.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="161.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="71.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-0.02" y="73.76" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
    </route>
    <route id="124" town="town03" length="196.1">
        <waypoint x="387.42" y="165.85" z="0.00" pitch="0.0" roll="0.0" yaw="54.3"/>
        <waypoint x="400.37" y="108.52" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
        <waypoint x="388.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="372.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="359.19" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="125" town="town03" length="190.6">
        <waypoint x="453.43" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="334.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="480.02" y="406.24" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
    </route>
    <route id="126" town="town03" length="163.2">
        <waypoint x="391.60" y="452.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="407.86" y="473.05" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="450.24" y="450.24" z="0.00" pitch="0.0" roll="0.0" yaw="40.4"/>
        <waypoint x="473.05" y="407.86" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="457.50" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="127" town="town03" length="387.4">
        <waypoint x="478.40" y="327.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="263.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="199.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="135.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="476.20" y="71.57" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="452.51" y="27.49" z="0.00" pitch="0.0" roll="0.0" yaw="130.5"/>
        <waypoint x="407.86" y="6.95" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="374.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="128" town="town03" length="374.6">
        <waypoint x="31.51" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="318.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="21.35" y="445.32" z="0.00" pitch="0.0" roll="0.0" yaw="-49.5"/>
        <waypoint x="73.59" y="476.68" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="165.11" y="478.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="129" town="town03" length="151.9">
        <waypoint x="475.20" y="321.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="259.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="169.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="130" town="town03" length="486.6">
        <waypoint x="353.69" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="289.16" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="257.38" y="267.61" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="212.39" y="222.62" z="0.00" pitch="0.0" roll="0.0" yaw="57.8"/>
        <waypoint x="266.53" y="220.90" z="0.00" pitch="0.0" roll="0.0" yaw="-57.8"/>
        <waypoint x="287.02" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="332.00" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="405.70" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="131" town="town03" length="192.7">
        <waypoint x="388.40" y="452.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="408.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="408.20" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="338.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="132" town="town03" length="205.4">
        <waypoint x="88.40" y="124.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="108.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="185.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="133" town="town03" length="342.7">
        <waypoint x="248.00" y="68.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="146.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="262.93" y="216.79" z="0.00" pitch="0.0" roll="0.0" yaw="-45.0"/>
        <waypoint x="257.38" y="267.61" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="220.90" y="213.47" z="0.00" pitch="0.0" roll="0.0" yaw="32.2"/>
        <waypoint x="235.20" y="194.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="134" town="town03" length="234.2">
        <waypoint x="410.16" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="316.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="483.20" y="406.70" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
    </route>
    <route id="135" town="town03" length="139.5">
        <waypoint x="150.42" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="217.40" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="289.36" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="136" town="town03" length="479.9">
        <waypoint x="294.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="262.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="159.39" y="396.01" z="0.00" pitch="0.0" roll="0.0" yaw="-144.3"/>
        <waypoint x="106.64" y="402.99" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="21.84" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="300.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="220.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="137" town="town03" length="173.0">
        <waypoint x="341.90" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="374.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="449.70" y="20.89" z="0.00" pitch="0.0" roll="0.0" yaw="-40.5"/>
        <waypoint x="478.50" y="67.42" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
    </route>
    <route id="138" town="town03" length="141.0">
        <waypoint x="316.13" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="262.60" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="175.65" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="139" town="town03" length="194.5">
        <waypoint x="238.40" y="30.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="261.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="334.02" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="406.24" y="-0.02" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
    </route>
    <route id="140" town="town03" length="426.2">
        <waypoint x="-4.80" y="270.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="193.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="115.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="12.25" y="42.10" z="0.00" pitch="0.0" roll="0.0" yaw="58.5"/>
        <waypoint x="71.88" y="0.43" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="91.60" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="106.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="141" town="town03" length="126.9">
        <waypoint x="232.00" y="115.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="170.75" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="126.10" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="142" town="town03" length="319.4">
        <waypoint x="232.00" y="113.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="150.88" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="106.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="0.43" y="71.88" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="23.42" y="27.34" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
    </route>
    <route id="143" town="town03" length="457.5">
        <waypoint x="21.36" y="450.24" z="0.00" pitch="0.0" roll="0.0" yaw="130.5"/>
        <waypoint x="-0.02" y="406.24" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="-1.60" y="328.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.40" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="60.00" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="88.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="161.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="106.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="144" town="town03" length="464.4">
        <waypoint x="278.94" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="214.66" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="150.39" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="106.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="0.43" y="71.88" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="25.93" y="24.63" z="0.00" pitch="0.0" roll="0.0" yaw="40.5"/>
        <waypoint x="73.68" y="-0.00" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="129.73" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="145" town="town03" length="155.0">
        <waypoint x="88.40" y="121.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="108.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="161.46" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="214.72" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="146" town="town03" length="435.0">
        <waypoint x="53.83" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="71.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="88.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="107.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="180.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="259.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="330.92" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="406.70" y="-3.20" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
    </route>
    <route id="147" town="town03" length="240.6">
        <waypoint x="88.40" y="301.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="181.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="120.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="60.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="148" town="town03" length="158.2">
        <waypoint x="-1.60" y="270.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.40" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="91.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="283.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="149" town="town03" length="210.2">
        <waypoint x="304.12" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.10" y="266.53" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="241.60" y="287.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="216.11" y="376.81" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="211.57" y="375.38" z="0.00" pitch="0.0" roll="0.0" yaw="169.1"/>
    </route>
</routes>
