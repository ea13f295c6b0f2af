<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town04" length="136.1">
        <waypoint x="894.20" y="468.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="400.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="332.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="1" town="town04" length="79.8">
        <waypoint x="349.66" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="326.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="367.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="2" town="town04" length="103.1">
        <waypoint x="326.60" y="219.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="271.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="3" town="town04" length="114.5">
        <waypoint x="423.29" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="366.04" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="308.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="4" town="town04" length="145.6">
        <waypoint x="524.22" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="467.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="226.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="5" town="town04" length="96.7">
        <waypoint x="226.67" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="227.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="6" town="town04" length="122.8">
        <waypoint x="431.63" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="370.22" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="308.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="7" town="town04" length="118.6">
        <waypoint x="247.96" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.23" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="366.51" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="8" town="town04" length="107.2">
        <waypoint x="632.35" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="591.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="525.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="9" town="town04" length="98.9">
        <waypoint x="407.72" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="358.26" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="308.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="10" town="town04" length="95.9">
        <waypoint x="451.60" y="403.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="468.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="506.23" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="11" town="town04" length="124.0">
        <waypoint x="266.38" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="240.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="12" town="town04" length="64.8">
        <waypoint x="526.42" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="591.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="13" town="town04" length="82.9">
        <waypoint x="894.20" y="482.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="445.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="886.15" y="421.55" z="0.36" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="876.03" y="404.53" z="1.26" pitch="0.0" roll="0.0" yaw="120.8"/>
    </route>
    <route id="14" town="town04" length="77.7">
        <waypoint x="160.46" y="298.40" z="1.83" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.82" y="298.40" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="340.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="15" town="town04" length="122.1">
        <waypoint x="-38.76" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="22.32" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.38" y="295.20" z="6.63" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="16" town="town04" length="55.7">
        <waypoint x="894.20" y="456.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="445.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="886.15" y="421.55" z="0.36" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="876.59" y="405.48" z="1.21" pitch="0.0" roll="0.0" yaw="120.8"/>
    </route>
    <route id="17" town="town04" length="77.6">
        <waypoint x="268.67" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="346.27" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="18" town="town04" length="63.6">
        <waypoint x="349.22" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="285.94" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="19" town="town04" length="79.3">
        <waypoint x="-54.71" y="352.89" z="4.22" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="-66.38" y="277.09" z="6.07" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="20" town="town04" length="130.0">
        <waypoint x="323.40" y="265.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="216.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="341.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="21" town="town04" length="88.4">
        <waypoint x="576.60" y="217.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="590.70" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="22" town="town04" length="112.6">
        <waypoint x="201.60" y="210.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="266.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="323.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="23" town="town04" length="81.0">
        <waypoint x="525.88" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="558.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="606.91" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="24" town="town04" length="115.6">
        <waypoint x="506.13" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="466.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="390.48" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="25" town="town04" length="79.6">
        <waypoint x="323.40" y="341.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="342.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="364.91" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="26" town="town04" length="99.7">
        <waypoint x="897.40" y="453.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="897.40" y="403.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="897.40" y="353.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="27" town="town04" length="101.5">
        <waypoint x="739.58" y="295.20" z="1.85" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.50" y="281.97" z="6.58" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="28" town="town04" length="117.5">
        <waypoint x="551.14" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="503.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="434.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="29" town="town04" length="60.4">
        <waypoint x="348.91" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="326.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="349.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="30" town="town04" length="138.0">
        <waypoint x="701.60" y="167.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="221.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="715.69" y="295.20" z="0.37" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="31" town="town04" length="74.0">
        <waypoint x="393.71" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="467.70" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="32" town="town04" length="146.1">
        <waypoint x="843.29" y="349.53" z="4.42" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="832.95" y="319.98" z="6.44" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="814.63" y="304.80" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="771.70" y="304.80" z="3.84" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="728.77" y="304.80" z="1.18" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="33" town="town04" length="130.6">
        <waypoint x="535.27" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="600.60" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="665.92" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="34" town="town04" length="90.9">
        <waypoint x="675.04" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="720.10" y="298.40" z="0.64" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="765.44" y="298.40" z="3.46" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="35" town="town04" length="64.7">
        <waypoint x="897.40" y="459.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="897.40" y="394.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="36" town="town04" length="99.2">
        <waypoint x="894.20" y="489.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="443.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="390.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="37" town="town04" length="87.3">
        <waypoint x="633.08" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="267.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="38" town="town04" length="142.9">
        <waypoint x="-64.70" y="330.23" z="5.61" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="-62.54" y="260.36" z="5.01" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="-26.10" y="199.04" z="1.45" pitch="0.0" roll="0.0" yaw="59.2"/>
    </route>
    <route id="39" town="town04" length="131.1">
        <waypoint x="19.41" y="187.81" z="0.85" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="46.16" y="232.74" z="3.37" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.05" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="83.38" y="295.20" z="6.63" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="40" town="town04" length="57.8">
        <waypoint x="226.92" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="267.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="41" town="town04" length="143.9">
        <waypoint x="420.08" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="431.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="380.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="329.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="42" town="town04" length="87.2">
        <waypoint x="451.60" y="226.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="434.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="43" town="town04" length="81.8">
        <waypoint x="256.50" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="274.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="44" town="town04" length="123.2">
        <waypoint x="425.45" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="486.71" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="548.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="45" town="town04" length="129.3">
        <waypoint x="573.40" y="406.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="342.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="46" town="town04" length="95.8">
        <waypoint x="698.40" y="355.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="717.68" y="298.40" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="741.60" y="298.40" z="1.98" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="47" town="town04" length="108.9">
        <waypoint x="-2.60" y="467.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="412.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="358.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="48" town="town04" length="124.3">
        <waypoint x="217.03" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="272.00" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="340.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="49" town="town04" length="106.3">
        <waypoint x="664.92" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="628.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="559.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="50" town="town04" length="145.6">
        <waypoint x="468.48" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="541.28" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="614.07" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="51" town="town04" length="90.7">
        <waypoint x="273.89" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="227.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="183.81" y="301.60" z="0.37" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="52" town="town04" length="86.3">
        <waypoint x="505.10" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="548.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="590.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="53" town="town04" length="72.6">
        <waypoint x="448.40" y="196.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="431.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="417.46" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="54" town="town04" length="79.8">
        <waypoint x="448.40" y="357.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="55" town="town04" length="105.9">
        <waypoint x="262.02" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="344.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="56" town="town04" length="121.0">
        <waypoint x="698.40" y="383.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="717.68" y="298.40" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="739.27" y="298.40" z="1.83" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="57" town="town04" length="141.2">
        <waypoint x="663.83" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="245.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="58" town="town04" length="110.9">
        <waypoint x="573.40" y="341.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="230.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="59" town="town04" length="97.0">
        <waypoint x="905.80" y="106.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="155.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="203.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="60" town="town04" length="129.4">
        <waypoint x="701.60" y="176.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="225.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="715.69" y="295.20" z="0.37" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="61" town="town04" length="122.0">
        <waypoint x="448.40" y="230.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="431.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="401.73" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="62" town="town04" length="113.7">
        <waypoint x="573.40" y="400.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="590.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="63" town="town04" length="99.0">
        <waypoint x="858.01" y="374.26" z="2.96" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="835.41" y="330.71" z="5.66" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="832.50" y="281.97" z="6.58" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="64" town="town04" length="99.2">
        <waypoint x="576.60" y="265.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="557.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="508.57" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="65" town="town04" length="104.8">
        <waypoint x="-2.60" y="491.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="443.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="387.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="66" town="town04" length="76.5">
        <waypoint x="174.81" y="295.20" z="0.93" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.32" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="67" town="town04" length="89.5">
        <waypoint x="201.60" y="250.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="280.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="340.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="68" town="town04" length="131.2">
        <waypoint x="576.60" y="268.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="592.70" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="638.66" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="684.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="69" town="town04" length="108.0">
        <waypoint x="541.77" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="487.78" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="433.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="70" town="town04" length="123.2">
        <waypoint x="676.89" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="231.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="187.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="71" town="town04" length="125.5">
        <waypoint x="548.76" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="611.49" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="674.23" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="72" town="town04" length="107.7">
        <waypoint x="5.80" y="139.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="193.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="5.80" y="247.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="73" town="town04" length="139.4">
        <waypoint x="647.06" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="593.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="576.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="223.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="74" town="town04" length="105.4">
        <waypoint x="420.71" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="326.60" y="166.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="75" town="town04" length="122.6">
        <waypoint x="323.40" y="358.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="236.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="76" town="town04" length="71.1">
        <waypoint x="326.60" y="394.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="307.70" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="77" town="town04" length="88.0">
        <waypoint x="383.51" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="427.20" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="470.86" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="78" town="town04" length="102.0">
        <waypoint x="489.35" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="522.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="590.70" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="79" town="town04" length="115.9">
        <waypoint x="674.74" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="616.77" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="558.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="80" town="town04" length="71.2">
        <waypoint x="478.15" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="406.94" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="81" town="town04" length="65.7">
        <waypoint x="573.40" y="198.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="556.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="550.85" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="82" town="town04" length="143.3">
        <waypoint x="887.16" y="543.30" z="0.00" pitch="0.0" roll="0.0" yaw="67.5"/>
        <waypoint x="897.40" y="472.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="897.40" y="400.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="83" town="town04" length="113.1">
        <waypoint x="428.02" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="385.20" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="326.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="84" town="town04" length="114.3">
        <waypoint x="201.60" y="192.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="235.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="216.20" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="85" town="town04" length="110.3">
        <waypoint x="355.94" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="411.07" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="466.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="86" town="town04" length="113.4">
        <waypoint x="547.18" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="490.49" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="433.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="87" town="town04" length="100.5">
        <waypoint x="-2.60" y="479.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="443.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="379.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="88" town="town04" length="113.8">
        <waypoint x="576.60" y="206.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="592.70" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="605.69" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="89" town="town04" length="99.8">
        <waypoint x="534.97" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="468.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="433.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="90" town="town04" length="76.8">
        <waypoint x="600.19" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="523.72" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="91" town="town04" length="62.3">
        <waypoint x="225.77" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="261.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="92" town="town04" length="121.9">
        <waypoint x="473.21" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="412.62" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="352.00" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="93" town="town04" length="116.9">
        <waypoint x="448.40" y="347.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="467.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="522.00" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="94" town="town04" length="106.3">
        <waypoint x="110.03" y="298.40" z="4.97" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="163.09" y="298.40" z="1.66" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="216.20" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="95" town="town04" length="106.9">
        <waypoint x="528.85" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="212.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="96" town="town04" length="115.8">
        <waypoint x="494.70" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="433.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="378.93" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="97" town="town04" length="126.1">
        <waypoint x="966.47" y="277.47" z="6.09" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="962.64" y="339.17" z="5.04" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="930.63" y="393.35" z="1.85" pitch="0.0" roll="0.0" yaw="-120.8"/>
    </route>
    <route id="98" town="town04" length="142.5">
        <waypoint x="261.47" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="308.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="404.01" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="99" town="town04" length="101.7">
        <waypoint x="448.40" y="196.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="431.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="388.63" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="100" town="town04" length="140.0">
        <waypoint x="201.60" y="166.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="222.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="216.20" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="101" town="town04" length="97.7">
        <waypoint x="326.60" y="367.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="102" town="town04" length="88.7">
        <waypoint x="847.58" y="356.73" z="4.00" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="832.50" y="318.03" z="6.58" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="834.76" y="272.15" z="5.87" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="103" town="town04" length="101.3">
        <waypoint x="323.40" y="339.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="307.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="253.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="104" town="town04" length="81.4">
        <waypoint x="448.40" y="214.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="431.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="426.37" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="105" town="town04" length="110.8">
        <waypoint x="894.20" y="450.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="395.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="340.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="106" town="town04" length="76.4">
        <waypoint x="573.40" y="216.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="558.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="107" town="town04" length="56.1">
        <waypoint x="474.37" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="418.58" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="108" town="town04" length="141.4">
        <waypoint x="698.40" y="397.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="717.68" y="298.40" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.98" y="298.40" z="2.25" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="109" town="town04" length="115.5">
        <waypoint x="576.60" y="349.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="390.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="558.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="110" town="town04" length="134.3">
        <waypoint x="701.60" y="186.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="253.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="320.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="111" town="town04" length="124.1">
        <waypoint x="448.40" y="259.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="213.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="466.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="112" town="town04" length="114.8">
        <waypoint x="576.60" y="415.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="593.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="662.04" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="113" town="town04" length="138.9">
        <waypoint x="573.40" y="274.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="221.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="591.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="114" town="town04" length="98.9">
        <waypoint x="531.87" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="207.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="115" town="town04" length="54.5">
        <waypoint x="302.95" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="254.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="116" town="town04" length="76.5">
        <waypoint x="787.86" y="295.20" z="4.85" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="864.25" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="117" town="town04" length="123.6">
        <waypoint x="201.60" y="182.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="230.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="216.20" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="118" town="town04" length="52.1">
        <waypoint x="425.24" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="259.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="119" town="town04" length="104.7">
        <waypoint x="323.40" y="391.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="340.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="120" town="town04" length="99.6">
        <waypoint x="451.60" y="223.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="272.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="121" town="town04" length="68.7">
        <waypoint x="377.47" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="308.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="122" town="town04" length="129.4">
        <waypoint x="688.21" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="623.51" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="558.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="123" town="town04" length="124.8">
        <waypoint x="448.40" y="265.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="216.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="433.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="124" town="town04" length="92.2">
        <waypoint x="61.76" y="258.95" z="4.93" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.50" y="281.97" z="6.58" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="57.61" y="348.02" z="4.51" pitch="0.0" roll="0.0" yaw="-120.8"/>
    </route>
    <route id="125" town="town04" length="123.9">
        <waypoint x="557.54" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="503.00" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="434.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="126" town="town04" length="137.9">
        <waypoint x="22.12" y="192.36" z="1.09" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="57.34" y="251.53" z="4.49" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.50" y="318.03" z="6.58" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="127" town="town04" length="73.8">
        <waypoint x="65.70" y="274.15" z="6.01" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="67.05" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="85.37" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="124.75" y="295.20" z="4.05" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="128" town="town04" length="95.7">
        <waypoint x="409.28" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="433.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="504.99" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="129" town="town04" length="127.5">
        <waypoint x="50.48" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="114.16" y="295.20" z="4.71" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="177.79" y="295.20" z="0.75" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="130" town="town04" length="114.1">
        <waypoint x="227.12" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="284.16" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="341.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="131" town="town04" length="81.3">
        <waypoint x="905.80" y="141.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="182.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="223.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="132" town="town04" length="111.7">
        <waypoint x="293.44" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="280.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="133" town="town04" length="78.4">
        <waypoint x="478.83" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="468.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="451.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="206.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="134" town="town04" length="148.0">
        <waypoint x="326.60" y="333.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="382.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="343.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="363.35" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="135" town="town04" length="121.1">
        <waypoint x="326.60" y="219.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="340.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="136" town="town04" length="116.2">
        <waypoint x="674.80" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="628.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="559.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="137" town="town04" length="69.6">
        <waypoint x="474.83" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="405.57" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="138" town="town04" length="102.0">
        <waypoint x="239.18" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="290.19" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="341.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="139" town="town04" length="113.1">
        <waypoint x="478.06" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="534.63" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="591.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="140" town="town04" length="107.7">
        <waypoint x="448.40" y="377.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="323.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="269.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="141" town="town04" length="91.5">
        <waypoint x="698.40" y="338.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="682.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="637.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="142" town="town04" length="89.6">
        <waypoint x="576.60" y="232.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="592.70" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="606.86" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="143" town="town04" length="76.2">
        <waypoint x="538.03" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="190.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="144" town="town04" length="115.4">
        <waypoint x="16.44" y="298.40" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="56.96" y="298.40" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="131.72" y="298.40" z="3.62" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="145" town="town04" length="138.9">
        <waypoint x="504.36" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="375.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="146" town="town04" length="119.4">
        <waypoint x="609.68" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="549.97" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="490.27" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="147" town="town04" length="67.2">
        <waypoint x="299.10" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="365.99" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="148" town="town04" length="87.6">
        <waypoint x="543.99" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="591.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="631.56" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="149" town="town04" length="106.6">
        <waypoint x="224.53" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="395.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="150" town="town04" length="129.6">
        <waypoint x="594.84" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="647.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="723.71" y="295.20" z="0.87" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="151" town="town04" length="117.2">
        <waypoint x="352.64" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="359.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="152" town="town04" length="70.0">
        <waypoint x="323.40" y="200.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="299.45" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="153" town="town04" length="139.1">
        <waypoint x="701.60" y="180.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="249.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="319.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="154" town="town04" length="77.6">
        <waypoint x="370.32" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="326.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="188.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="155" town="town04" length="58.9">
        <waypoint x="675.80" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="734.26" y="295.20" z="1.52" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="156" town="town04" length="122.6">
        <waypoint x="198.40" y="347.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="323.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="225.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="157" town="town04" length="66.2">
        <waypoint x="224.03" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="158.23" y="304.80" z="1.97" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="158" town="town04" length="102.2">
        <waypoint x="905.80" y="106.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="905.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="913.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="928.16" y="202.51" z="1.63" pitch="0.0" roll="0.0" yaw="-59.2"/>
    </route>
    <route id="159" town="town04" length="119.1">
        <waypoint x="201.60" y="203.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="263.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="323.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="160" town="town04" length="87.5">
        <waypoint x="673.44" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="362.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="161" town="town04" length="113.8">
        <waypoint x="483.37" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="426.47" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="369.57" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="162" town="town04" length="144.9">
        <waypoint x="698.40" y="422.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="349.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="163" town="town04" length="76.4">
        <waypoint x="428.01" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="356.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="164" town="town04" length="92.2">
        <waypoint x="738.61" y="304.80" z="1.79" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="717.68" y="304.80" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="701.60" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="363.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="165" town="town04" length="120.5">
        <waypoint x="396.52" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="431.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="376.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="166" town="town04" length="142.1">
        <waypoint x="355.98" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="284.90" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="213.83" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="167" town="town04" length="81.4">
        <waypoint x="267.90" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="306.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="419.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="168" town="town04" length="117.4">
        <waypoint x="198.40" y="403.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="216.20" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="169" town="town04" length="85.1">
        <waypoint x="512.27" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="554.83" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="597.39" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="170" town="town04" length="120.4">
        <waypoint x="226.29" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="166.47" y="304.80" z="1.45" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="106.39" y="304.80" z="5.19" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="171" town="town04" length="86.4">
        <waypoint x="291.02" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="308.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="377.39" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="172" town="town04" length="86.6">
        <waypoint x="573.40" y="226.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="558.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="173" town="town04" length="138.0">
        <waypoint x="326.60" y="424.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="306.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.00" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="174" town="town04" length="128.5">
        <waypoint x="422.68" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="358.41" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="294.14" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="175" town="town04" length="108.7">
        <waypoint x="451.60" y="407.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="468.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="522.38" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="176" town="town04" length="117.3">
        <waypoint x="502.66" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="398.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="177" town="town04" length="87.0">
        <waypoint x="943.69" y="228.60" z="3.13" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="967.96" y="283.99" z="6.51" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="961.03" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="178" town="town04" length="121.9">
        <waypoint x="806.02" y="301.60" z="5.97" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="745.18" y="301.60" z="2.20" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="684.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="179" town="town04" length="90.8">
        <waypoint x="701.60" y="257.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="717.68" y="295.20" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="757.85" y="295.20" z="2.99" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="180" town="town04" length="113.5">
        <waypoint x="326.60" y="346.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="389.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="341.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="181" town="town04" length="130.0">
        <waypoint x="359.71" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="294.69" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="229.68" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="182" town="town04" length="92.6">
        <waypoint x="362.83" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="270.26" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="183" town="town04" length="120.7">
        <waypoint x="358.74" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="423.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="478.79" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="184" town="town04" length="108.8">
        <waypoint x="523.77" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="469.36" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="414.95" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="185" town="town04" length="140.9">
        <waypoint x="377.05" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="433.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="517.99" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="186" town="town04" length="113.9">
        <waypoint x="282.44" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="341.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="396.32" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="187" town="town04" length="109.3">
        <waypoint x="232.10" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="272.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="340.70" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="188" town="town04" length="81.2">
        <waypoint x="296.40" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="341.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="377.62" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="189" town="town04" length="144.2">
        <waypoint x="485.43" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="413.32" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="190" town="town04" length="105.9">
        <waypoint x="451.60" y="218.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="271.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="324.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="191" town="town04" length="121.3">
        <waypoint x="247.03" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.70" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="368.36" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="192" town="town04" length="138.6">
        <waypoint x="451.60" y="326.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="379.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="433.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="193" town="town04" length="121.8">
        <waypoint x="326.60" y="269.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="330.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="391.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="194" town="town04" length="77.1">
        <waypoint x="512.77" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="166.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="195" town="town04" length="132.3">
        <waypoint x="451.60" y="190.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="256.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="196" town="town04" length="101.4">
        <waypoint x="576.60" y="408.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="556.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="513.27" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="197" town="town04" length="137.7">
        <waypoint x="698.40" y="379.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="319.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="198" town="town04" length="130.4">
        <waypoint x="198.40" y="406.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="365.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="181.82" y="304.80" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="166.02" y="304.80" z="1.48" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="199" town="town04" length="133.6">
        <waypoint x="475.08" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="408.28" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.49" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="200" town="town04" length="79.9">
        <waypoint x="323.40" y="211.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="300.41" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="201" town="town04" length="99.9">
        <waypoint x="410.09" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="433.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="202" town="town04" length="74.9">
        <waypoint x="-5.80" y="488.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="445.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-13.85" y="421.55" z="0.36" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="-16.62" y="416.88" z="0.61" pitch="0.0" roll="0.0" yaw="120.8"/>
    </route>
    <route id="203" town="town04" length="94.7">
        <waypoint x="517.51" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="558.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="612.19" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="204" town="town04" length="60.5">
        <waypoint x="355.57" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="295.05" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="205" town="town04" length="135.7">
        <waypoint x="654.14" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="591.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="518.46" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="206" town="town04" length="135.8">
        <waypoint x="451.60" y="186.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="254.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="207" town="town04" length="92.7">
        <waypoint x="676.15" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="701.60" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="370.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="208" town="town04" length="76.2">
        <waypoint x="767.00" y="298.40" z="3.55" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="843.04" y="298.40" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="209" town="town04" length="113.9">
        <waypoint x="512.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="557.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="236.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="210" town="town04" length="123.6">
        <waypoint x="510.70" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="558.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="634.32" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="211" town="town04" length="117.8">
        <waypoint x="352.92" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="212" town="town04" length="130.5">
        <waypoint x="481.97" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="547.21" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="612.46" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="213" town="town04" length="87.8">
        <waypoint x="678.19" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="721.72" y="295.20" z="0.75" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="765.55" y="295.20" z="3.46" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="214" town="town04" length="134.1">
        <waypoint x="944.66" y="230.22" z="3.22" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="968.41" y="285.94" z="6.63" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="953.43" y="355.04" z="4.10" pitch="0.0" roll="0.0" yaw="-120.8"/>
    </route>
    <route id="215" town="town04" length="134.3">
        <waypoint x="519.61" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="468.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="383.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="216" town="town04" length="99.5">
        <waypoint x="382.70" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="283.22" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="217" town="town04" length="90.5">
        <waypoint x="966.00" y="275.43" z="5.96" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="967.09" y="319.82" z="6.27" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="949.86" y="361.03" z="3.74" pitch="0.0" roll="0.0" yaw="-120.8"/>
    </route>
    <route id="218" town="town04" length="108.3">
        <waypoint x="486.48" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="540.62" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="594.76" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="219" town="town04" length="122.3">
        <waypoint x="550.36" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="611.53" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="672.70" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="220" town="town04" length="108.6">
        <waypoint x="357.65" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="411.92" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="466.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="221" town="town04" length="98.5">
        <waypoint x="365.56" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="326.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="214.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="222" town="town04" length="60.9">
        <waypoint x="-5.80" y="459.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="398.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="223" town="town04" length="124.0">
        <waypoint x="307.17" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="253.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="183.81" y="304.80" z="0.37" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="224" town="town04" length="133.1">
        <waypoint x="407.79" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="474.35" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="540.90" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="225" town="town04" length="139.3">
        <waypoint x="573.40" y="339.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="557.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="511.34" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="465.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="226" town="town04" length="73.4">
        <waypoint x="638.73" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="593.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="576.60" y="166.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="227" town="town04" length="82.2">
        <waypoint x="-2.60" y="490.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="449.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-2.60" y="408.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="228" town="town04" length="105.1">
        <waypoint x="284.97" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="306.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="216.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="229" town="town04" length="54.6">
        <waypoint x="674.73" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="682.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="257.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="230" town="town04" length="121.8">
        <waypoint x="299.58" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="253.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="178.49" y="304.80" z="0.70" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="231" town="town04" length="144.5">
        <waypoint x="573.40" y="215.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="593.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="655.75" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="232" town="town04" length="130.9">
        <waypoint x="323.40" y="226.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="343.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="380.30" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="233" town="town04" length="131.1">
        <waypoint x="573.40" y="343.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="212.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="234" town="town04" length="118.6">
        <waypoint x="649.86" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="254.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="235" town="town04" length="124.5">
        <waypoint x="576.60" y="381.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="593.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="637.41" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="236" town="town04" length="120.2">
        <waypoint x="480.26" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="557.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="262.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="237" town="town04" length="108.9">
        <waypoint x="423.32" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="384.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="238" town="town04" length="119.7">
        <waypoint x="698.40" y="405.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="363.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="715.69" y="298.40" z="0.37" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="239" town="town04" length="70.2">
        <waypoint x="323.40" y="360.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="307.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="305.63" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="240" town="town04" length="73.4">
        <waypoint x="551.69" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="557.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="237.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="241" town="town04" length="146.7">
        <waypoint x="451.60" y="175.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="249.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="242" town="town04" length="121.3">
        <waypoint x="448.40" y="346.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="224.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="243" town="town04" length="134.9">
        <waypoint x="395.87" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="384.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="244" town="town04" length="72.0">
        <waypoint x="505.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="433.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="245" town="town04" length="68.8">
        <waypoint x="169.08" y="298.40" z="1.29" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.82" y="298.40" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="340.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="246" town="town04" length="52.2">
        <waypoint x="902.60" y="147.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="902.60" y="199.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="247" town="town04" length="141.0">
        <waypoint x="181.53" y="304.80" z="0.52" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.45" y="304.80" z="3.51" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="85.37" y="304.80" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="67.05" y="319.98" z="6.44" pitch="0.0" roll="0.0" yaw="-102.9"/>
        <waypoint x="63.41" y="335.84" z="5.29" pitch="0.0" roll="0.0" yaw="-102.9"/>
    </route>
    <route id="248" town="town04" length="69.1">
        <waypoint x="774.06" y="295.20" z="3.99" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="843.04" y="295.20" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="249" town="town04" length="121.4">
        <waypoint x="858.07" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="845.04" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="832.95" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="865.19" y="213.67" z="2.24" pitch="0.0" roll="0.0" yaw="59.2"/>
    </route>
    <route id="250" town="town04" length="146.7">
        <waypoint x="198.40" y="426.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="353.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="280.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="251" town="town04" length="58.2">
        <waypoint x="894.20" y="471.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="412.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="252" town="town04" length="98.9">
        <waypoint x="261.99" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="216.20" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="163.81" y="301.60" z="1.62" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="253" town="town04" length="84.1">
        <waypoint x="775.02" y="295.20" z="4.05" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.95" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="77.1"/>
        <waypoint x="836.54" y="264.36" z="5.30" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="254" town="town04" length="146.5">
        <waypoint x="249.37" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="216.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="255" town="town04" length="78.8">
        <waypoint x="451.60" y="248.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="467.70" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="487.59" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="256" town="town04" length="122.5">
        <waypoint x="556.28" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="495.04" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="433.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="257" town="town04" length="81.9">
        <waypoint x="894.20" y="456.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="415.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="374.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="258" town="town04" length="80.6">
        <waypoint x="394.51" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="433.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.10" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="259" town="town04" length="88.2">
        <waypoint x="-45.53" y="368.31" z="3.31" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="-64.93" y="329.20" z="5.67" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="-68.41" y="285.94" z="6.63" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="260" town="town04" length="103.5">
        <waypoint x="285.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="198.40" y="280.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="261" town="town04" length="89.6">
        <waypoint x="753.62" y="298.40" z="2.72" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="798.31" y="298.40" z="5.49" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="843.04" y="298.40" z="7.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="262" town="town04" length="124.1">
        <waypoint x="323.40" y="218.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="343.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="382.38" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="263" town="town04" length="140.1">
        <waypoint x="533.52" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="209.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="250.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="264" town="town04" length="119.0">
        <waypoint x="-29.81" y="394.72" z="1.77" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="-60.20" y="343.66" z="4.77" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="-68.41" y="285.94" z="6.63" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="265" town="town04" length="66.6">
        <waypoint x="-5.80" y="487.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-5.80" y="420.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="266" town="town04" length="99.0">
        <waypoint x="576.60" y="234.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="277.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="333.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="267" town="town04" length="86.6">
        <waypoint x="379.78" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="423.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="465.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="268" town="town04" length="119.5">
        <waypoint x="499.60" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="466.20" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="380.07" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="269" town="town04" length="124.9">
        <waypoint x="326.60" y="197.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="260.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="270" town="town04" length="125.4">
        <waypoint x="22.32" y="192.69" z="1.11" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="47.61" y="235.18" z="3.52" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.05" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="83.38" y="295.20" z="6.63" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="271" town="town04" length="63.6">
        <waypoint x="601.28" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="592.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="260.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="272" town="town04" length="94.4">
        <waypoint x="299.72" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="371.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="273" town="town04" length="121.7">
        <waypoint x="719.48" y="295.20" z="0.61" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="767.05" y="295.20" z="3.56" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="814.63" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="832.50" y="281.97" z="6.58" pitch="0.0" roll="0.0" yaw="77.1"/>
    </route>
    <route id="274" town="town04" length="107.2">
        <waypoint x="326.60" y="357.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="343.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="346.65" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="275" town="town04" length="63.4">
        <waypoint x="894.20" y="480.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="894.20" y="445.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="886.15" y="421.55" z="0.36" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="885.00" y="419.61" z="0.46" pitch="0.0" roll="0.0" yaw="120.8"/>
    </route>
    <route id="276" town="town04" length="97.2">
        <waypoint x="244.16" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="298.00" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="340.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="277" town="town04" length="103.5">
        <waypoint x="487.68" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="539.44" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="591.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="278" town="town04" length="105.2">
        <waypoint x="448.40" y="379.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="467.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="478.13" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="279" town="town04" length="105.3">
        <waypoint x="365.34" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="280" town="town04" length="98.3">
        <waypoint x="573.40" y="392.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="559.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="281" town="town04" length="101.7">
        <waypoint x="550.74" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.61" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="652.48" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="282" town="town04" length="135.2">
        <waypoint x="576.60" y="363.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="593.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="630.61" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="283" town="town04" length="114.4">
        <waypoint x="475.47" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="516.13" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="166.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="284" town="town04" length="99.3">
        <waypoint x="576.60" y="365.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="558.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="285" town="town04" length="115.2">
        <waypoint x="451.60" y="207.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="265.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="286" town="town04" length="95.8">
        <waypoint x="225.15" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.20" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="325.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="383.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="287" town="town04" length="138.4">
        <waypoint x="395.25" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="466.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="533.68" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="288" town="town04" length="98.7">
        <waypoint x="326.60" y="372.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="306.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="302.87" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="289" town="town04" length="112.7">
        <waypoint x="552.57" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="509.97" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="467.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="451.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="290" town="town04" length="73.9">
        <waypoint x="631.36" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="557.48" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="291" town="town04" length="117.9">
        <waypoint x="227.75" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.60" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="292" town="town04" length="115.2">
        <waypoint x="201.60" y="237.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="218.20" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.10" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="293" town="town04" length="71.1">
        <waypoint x="847.37" y="356.38" z="4.02" pitch="0.0" roll="0.0" yaw="120.8"/>
        <waypoint x="832.95" y="319.98" z="6.44" pitch="0.0" roll="0.0" yaw="102.9"/>
        <waypoint x="814.63" y="304.80" z="6.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="811.57" y="304.80" z="6.32" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="294" town="town04" length="129.4">
        <waypoint x="198.40" y="409.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="344.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.40" y="280.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="295" town="town04" length="127.0">
        <waypoint x="468.33" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="512.57" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="556.80" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="171.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="296" town="town04" length="141.2">
        <waypoint x="576.60" y="172.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="223.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="559.30" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="297" town="town04" length="123.8">
        <waypoint x="550.75" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="557.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="576.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="576.60" y="401.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="298" town="town04" length="117.2">
        <waypoint x="673.14" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="731.33" y="298.40" z="1.34" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="789.80" y="298.40" z="4.97" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="299" town="town04" length="87.2">
        <waypoint x="573.40" y="182.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="593.20" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="631.11" y="148.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
</routes>
