<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town01" length="305.9">
        <waypoint x="98.40" y="298.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="258.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="208.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="226.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="1" town="town01" length="299.3">
        <waypoint x="383.11" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="233.46" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="158.63" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="2" town="town01" length="415.2">
        <waypoint x="318.40" y="45.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="230.26" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="158.73" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="15.65" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="60.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="3" town="town01" length="435.6">
        <waypoint x="184.78" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="250.45" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="263.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="388.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="4" town="town01" length="118.0">
        <waypoint x="398.40" y="182.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="64.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="5" town="town01" length="219.9">
        <waypoint x="154.51" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.21" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="255.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="6" town="town01" length="314.8">
        <waypoint x="21.38" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="178.79" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="257.49" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="7" town="town01" length="373.5">
        <waypoint x="1.60" y="77.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="152.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="227.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="301.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="60.98" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="135.67" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="8" town="town01" length="450.3">
        <waypoint x="283.57" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="27.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="358.35" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="293.91" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="229.48" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="165.05" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="9" town="town01" length="198.4">
        <waypoint x="137.84" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="193.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="270.08" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="10" town="town01" length="278.1">
        <waypoint x="338.71" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="77.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="146.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="11" town="town01" length="462.2">
        <waypoint x="278.57" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="12.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="87.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="162.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="238.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="12" town="town01" length="479.6">
        <waypoint x="152.68" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="297.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="60.39" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="139.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.00" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="13" town="town01" length="287.2">
        <waypoint x="163.33" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="35.02" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="308.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="14" town="town01" length="486.0">
        <waypoint x="321.60" y="47.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="191.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="116.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="15" town="town01" length="474.5">
        <waypoint x="283.72" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="208.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="191.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="37.59" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="16" town="town01" length="284.2">
        <waypoint x="367.99" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="296.94" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="225.90" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="154.85" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="17" town="town01" length="392.3">
        <waypoint x="-1.60" y="278.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="76.07" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="133.93" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="211.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="18" town="town01" length="369.7">
        <waypoint x="351.36" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="273.64" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="193.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="83.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="19" town="town01" length="273.8">
        <waypoint x="152.08" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="211.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="20" town="town01" length="371.3">
        <waypoint x="398.40" y="244.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="169.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="21.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="342.53" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="268.26" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="21" town="town01" length="377.0">
        <waypoint x="61.90" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="279.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="40.35" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="116.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="22" town="town01" length="424.8">
        <waypoint x="368.37" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="29.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="348.33" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="272.04" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="195.74" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="23" town="town01" length="367.8">
        <waypoint x="156.16" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="82.60" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="69.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="142.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="24" town="town01" length="117.1">
        <waypoint x="182.43" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="123.89" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="65.36" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="25" town="town01" length="292.7">
        <waypoint x="211.60" y="130.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="191.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.93" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="76.07" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="26" town="town01" length="454.9">
        <waypoint x="174.44" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="238.99" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.55" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="368.10" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="282.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="381.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="279.55" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="27" town="town01" length="270.0">
        <waypoint x="346.82" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="13.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="81.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="148.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="28" town="town01" length="359.2">
        <waypoint x="-1.60" y="243.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="178.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="48.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="16.57" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="29" town="town01" length="456.7">
        <waypoint x="398.40" y="70.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="193.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="30" town="town01" length="354.3">
        <waypoint x="242.50" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="180.35" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="31" town="town01" length="307.6">
        <waypoint x="281.47" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="227.05" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="172.62" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="75.99" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="32" town="town01" length="202.0">
        <waypoint x="401.60" y="129.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="264.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="388.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="33" town="town01" length="379.2">
        <waypoint x="138.10" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="69.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="34" town="town01" length="275.0">
        <waypoint x="250.04" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.62" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="279.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="383.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="35" town="town01" length="364.2">
        <waypoint x="318.40" y="285.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="56.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="36" town="town01" length="470.4">
        <waypoint x="143.61" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="302.40" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="272.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="388.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="37" town="town01" length="364.1">
        <waypoint x="249.90" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="272.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="388.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="38" town="town01" length="303.9">
        <waypoint x="221.18" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="290.19" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="359.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="287.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="383.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="39" town="town01" length="180.6">
        <waypoint x="241.26" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="223.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="40" town="town01" length="277.2">
        <waypoint x="352.77" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="274.58" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="196.39" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="30.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="41" town="town01" length="284.1">
        <waypoint x="58.97" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="289.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="45.06" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="116.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="42" town="town01" length="186.0">
        <waypoint x="-1.60" y="279.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="217.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="155.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="43" town="town01" length="280.1">
        <waypoint x="398.40" y="161.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="88.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="15.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="49.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="44" town="town01" length="489.5">
        <waypoint x="211.60" y="177.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="381.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="256.47" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="193.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="45" town="town01" length="146.2">
        <waypoint x="365.86" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="175.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="223.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="46" town="town01" length="393.2">
        <waypoint x="218.52" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="260.16" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="137.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="47" town="town01" length="465.3">
        <waypoint x="340.13" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="60.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="381.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="256.47" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="193.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="48" town="town01" length="480.4">
        <waypoint x="59.99" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="179.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="240.60" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="336.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="49" town="town01" length="238.1">
        <waypoint x="398.40" y="156.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="381.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="303.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="50" town="town01" length="288.5">
        <waypoint x="321.60" y="285.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="255.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="134.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="51" town="town01" length="361.4">
        <waypoint x="36.38" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="40.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="257.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="14.18" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="52" town="town01" length="169.4">
        <waypoint x="398.40" y="84.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="13.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="53" town="town01" length="400.5">
        <waypoint x="-1.60" y="181.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="49.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="15.79" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="116.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="54" town="town01" length="395.6">
        <waypoint x="343.25" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="238.78" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="175.76" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="116.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="49.72" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="55" town="town01" length="200.1">
        <waypoint x="398.40" y="247.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="181.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="47.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="56" town="town01" length="251.8">
        <waypoint x="211.60" y="171.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="191.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.93" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="76.07" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="57" town="town01" length="374.0">
        <waypoint x="46.82" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="14.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="62.81" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="140.41" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="58" town="town01" length="152.8">
        <waypoint x="398.40" y="169.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="381.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="340.74" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="299.67" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="59" town="town01" length="310.6">
        <waypoint x="25.65" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="180.92" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="258.56" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="60" town="town01" length="278.9">
        <waypoint x="342.69" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="302.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="233.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="163.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="61" town="town01" length="266.1">
        <waypoint x="267.76" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="208.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="191.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="137.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="62" town="town01" length="136.9">
        <waypoint x="321.60" y="61.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="63" town="town01" length="463.4">
        <waypoint x="211.60" y="163.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="191.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.93" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="76.07" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="277.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="22.13" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="64" town="town01" length="277.6">
        <waypoint x="140.88" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="71.46" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="253.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="65" town="town01" length="170.3">
        <waypoint x="47.66" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="161.22" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="66" town="town01" length="363.6">
        <waypoint x="258.02" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="308.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="239.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="166.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="67" town="town01" length="321.2">
        <waypoint x="292.89" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="234.66" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="176.43" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="83.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="68" town="town01" length="217.0">
        <waypoint x="30.60" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="145.53" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="69" town="town01" length="319.4">
        <waypoint x="291.08" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="233.45" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="175.83" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="83.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="70" town="town01" length="295.8">
        <waypoint x="321.60" y="47.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="240.60" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="179.40" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="71" town="town01" length="180.0">
        <waypoint x="57.81" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="19.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="23.32" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="72" town="town01" length="397.5">
        <waypoint x="65.17" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="306.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="226.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="147.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="67.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="11.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="73" town="town01" length="164.5">
        <waypoint x="362.29" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="16.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="71.37" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="74" town="town01" length="429.7">
        <waypoint x="357.18" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="31.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="352.08" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.04" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="202.00" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="75" town="town01" length="394.3">
        <waypoint x="365.97" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="229.13" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="156.47" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="76" town="town01" length="165.9">
        <waypoint x="98.40" y="45.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="169.82" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="221.43" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="77" town="town01" length="144.3">
        <waypoint x="1.60" y="71.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="144.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="78" town="town01" length="476.3">
        <waypoint x="154.28" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="74.90" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="88.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="167.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="247.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="79" town="town01" length="385.5">
        <waypoint x="-1.60" y="176.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.10" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="80" town="town01" length="272.1">
        <waypoint x="321.60" y="42.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="242.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="81" town="town01" length="418.2">
        <waypoint x="278.64" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="241.45" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="181.11" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="120.76" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="60.41" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="82" town="town01" length="273.9">
        <waypoint x="-1.60" y="166.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="116.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="83" town="town01" length="311.5">
        <waypoint x="350.96" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="226.67" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.54" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="84" town="town01" length="487.5">
        <waypoint x="352.13" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="276.38" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="200.63" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="124.88" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="49.13" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="293.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="16.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="85" town="town01" length="371.4">
        <waypoint x="-1.60" y="179.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="37.60" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="86" town="town01" length="289.3">
        <waypoint x="263.85" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="247.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="193.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="87" town="town01" length="167.2">
        <waypoint x="242.43" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="88" town="town01" length="351.5">
        <waypoint x="61.51" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="131.81" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="202.00" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="272.40" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="342.69" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="302.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="89" town="town01" length="176.7">
        <waypoint x="-1.60" y="164.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="47.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="11.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="90" town="town01" length="424.5">
        <waypoint x="-1.60" y="87.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="16.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="53.22" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="123.96" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="194.71" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="265.45" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="91" town="town01" length="259.3">
        <waypoint x="374.70" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="279.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="381.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="274.91" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="92" town="town01" length="286.7">
        <waypoint x="1.60" y="246.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="308.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="74.66" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="146.33" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.00" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="93" town="town01" length="342.1">
        <waypoint x="398.40" y="257.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="178.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="21.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="94" town="town01" length="347.6">
        <waypoint x="1.60" y="289.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="27.96" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="95" town="town01" length="313.0">
        <waypoint x="21.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="161.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="96" town="town01" length="320.0">
        <waypoint x="198.40" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.39" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="70.39" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="62.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="97" town="town01" length="263.2">
        <waypoint x="340.87" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="16.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="381.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="98" town="town01" length="453.2">
        <waypoint x="1.60" y="273.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.18" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="137.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="99" town="town01" length="281.5">
        <waypoint x="318.40" y="76.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="63.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="100" town="town01" length="484.3">
        <waypoint x="282.11" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="191.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.93" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="76.07" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="272.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="101" town="town01" length="161.2">
        <waypoint x="65.04" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="118.76" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="172.48" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="102" town="town01" length="270.7">
        <waypoint x="370.64" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="251.90" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="202.00" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="103" town="town01" length="259.1">
        <waypoint x="321.60" y="65.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="252.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="104" town="town01" length="385.4">
        <waypoint x="61.21" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="121.36" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.50" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="241.65" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="344.47" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="105" town="town01" length="271.0">
        <waypoint x="50.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="106" town="town01" length="371.2">
        <waypoint x="256.14" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="187.47" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="50.13" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="23.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="16.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="107" town="town01" length="209.9">
        <waypoint x="98.40" y="285.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="172.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="108" town="town01" length="406.8">
        <waypoint x="1.60" y="126.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="262.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="14.59" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="82.39" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="150.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.00" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="109" town="town01" length="190.4">
        <waypoint x="336.93" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="183.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="238.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="110" town="town01" length="191.4">
        <waypoint x="157.98" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="260.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="116.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="111" town="town01" length="394.9">
        <waypoint x="184.78" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="129.25" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.73" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="260.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="112" town="town01" length="328.0">
        <waypoint x="295.24" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="362.56" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="285.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="381.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="285.61" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="113" town="town01" length="165.0">
        <waypoint x="285.62" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="162.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="114" town="town01" length="154.2">
        <waypoint x="401.60" y="261.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="308.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="115" town="town01" length="322.0">
        <waypoint x="98.40" y="287.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="190.87" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="263.53" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="116" town="town01" length="281.2">
        <waypoint x="361.90" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="291.61" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="226.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.03" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="80.74" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="117" town="town01" length="188.3">
        <waypoint x="68.19" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="272.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="118" town="town01" length="342.8">
        <waypoint x="98.40" y="37.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="69.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="142.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="119" town="town01" length="427.9">
        <waypoint x="369.24" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="273.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="381.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="303.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="120" town="town01" length="110.8">
        <waypoint x="55.91" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="261.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="121" town="town01" length="202.5">
        <waypoint x="345.38" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.87" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="226.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="142.85" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="122" town="town01" length="387.6">
        <waypoint x="1.60" y="145.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="223.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="300.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="62.94" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="140.47" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.00" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="123" town="town01" length="282.3">
        <waypoint x="160.67" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="234.38" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="244.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="124" town="town01" length="388.6">
        <waypoint x="283.74" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="226.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="150.97" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="137.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="125" town="town01" length="156.3">
        <waypoint x="1.60" y="170.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="248.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="126" town="town01" length="296.2">
        <waypoint x="98.40" y="297.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="137.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="127" town="town01" length="166.5">
        <waypoint x="211.60" y="159.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="191.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="137.13" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="82.46" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="128" town="town01" length="449.0">
        <waypoint x="271.95" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="77.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="148.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="218.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="129" town="town01" length="205.7">
        <waypoint x="20.46" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="157.62" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="130" town="town01" length="421.9">
        <waypoint x="211.60" y="177.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="284.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="369.99" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="131" town="town01" length="168.0">
        <waypoint x="398.40" y="76.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="20.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="359.78" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="132" town="town01" length="175.7">
        <waypoint x="318.40" y="85.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="133" town="town01" length="475.3">
        <waypoint x="401.60" y="257.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="384.28" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="225.86" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="146.65" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="67.44" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="308.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="134" town="town01" length="280.7">
        <waypoint x="101.60" y="27.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="172.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="135" town="town01" length="376.8">
        <waypoint x="69.37" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="58.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="219.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="136" town="town01" length="468.4">
        <waypoint x="356.63" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.15" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="197.68" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="137" town="town01" length="350.5">
        <waypoint x="264.91" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="284.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="369.99" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="138" town="town01" length="374.7">
        <waypoint x="376.38" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="302.29" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="208.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="191.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="137.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="139" town="town01" length="363.4">
        <waypoint x="38.41" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="262.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="14.55" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="287.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="140" town="town01" length="354.0">
        <waypoint x="401.60" y="164.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="235.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="306.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="343.62" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="272.81" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="202.00" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="141" town="town01" length="291.0">
        <waypoint x="381.37" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="249.79" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="183.99" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="142" town="town01" length="347.1">
        <waypoint x="374.90" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="271.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="132.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="62.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="143" town="town01" length="297.1">
        <waypoint x="-1.60" y="33.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="40.41" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="116.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="188.94" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="263.21" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="144" town="town01" length="241.1">
        <waypoint x="374.00" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="270.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="383.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="145" town="town01" length="187.9">
        <waypoint x="381.72" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="256.44" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="193.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="146" town="town01" length="304.0">
        <waypoint x="283.33" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.29" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="173.24" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.41" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="147" town="town01" length="261.0">
        <waypoint x="25.15" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="277.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="36.97" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="148" town="town01" length="194.5">
        <waypoint x="401.60" y="79.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="381.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="235.07" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="149" town="town01" length="190.1">
        <waypoint x="146.05" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="202.00" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="272.82" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
</routes>
