<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town06" length="119.1">
        <waypoint x="445.20" y="81.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="396.32" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="1" town="town06" length="143.0">
        <waypoint x="472.68" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="544.19" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="615.70" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="2" town="town06" length="142.9">
        <waypoint x="270.69" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="385.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="413.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="3" town="town06" length="138.9">
        <waypoint x="476.32" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="545.76" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="615.20" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="4" town="town06" length="121.4">
        <waypoint x="4.80" y="164.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="225.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="5" town="town06" length="117.2">
        <waypoint x="416.52" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="474.90" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="533.51" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="6" town="town06" length="129.7">
        <waypoint x="-4.80" y="296.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="231.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="7" town="town06" length="110.2">
        <waypoint x="390.27" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="335.48" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="280.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="8" town="town06" length="120.6">
        <waypoint x="148.40" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="167.20" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.11" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="9" town="town06" length="145.4">
        <waypoint x="295.20" y="103.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="242.41" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="10" town="town06" length="106.9">
        <waypoint x="516.80" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="11" town="town06" length="98.4">
        <waypoint x="601.60" y="297.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="615.70" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="12" town="town06" length="128.8">
        <waypoint x="333.66" y="398.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="269.49" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="205.09" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="13" town="town06" length="89.2">
        <waypoint x="190.63" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="165.70" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.45" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="14" town="town06" length="95.0">
        <waypoint x="1.60" y="73.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="107.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="168.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="15" town="town06" length="133.8">
        <waypoint x="553.12" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.30" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="598.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="293.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="16" town="town06" length="125.3">
        <waypoint x="363.04" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.31" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="487.73" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="17" town="town06" length="146.8">
        <waypoint x="126.92" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.73" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="237.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="18" town="town06" length="118.2">
        <waypoint x="653.73" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="284.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="19" town="town06" length="92.6">
        <waypoint x="304.80" y="40.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="322.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="20" town="town06" length="115.7">
        <waypoint x="-4.80" y="222.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-8.00" y="165.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="107.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="21" town="town06" length="133.6">
        <waypoint x="411.79" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="367.76" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="22" town="town06" length="146.2">
        <waypoint x="301.60" y="353.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="278.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="233.34" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.08" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="23" town="town06" length="120.6">
        <waypoint x="4.80" y="66.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.90" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="73.14" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="24" town="town06" length="121.8">
        <waypoint x="418.31" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="93.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="25" town="town06" length="95.4">
        <waypoint x="151.60" y="213.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="132.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.72" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="26" town="town06" length="87.6">
        <waypoint x="442.00" y="34.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="380.67" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="27" town="town06" length="115.0">
        <waypoint x="-1.60" y="351.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="294.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="237.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="28" town="town06" length="139.8">
        <waypoint x="682.17" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="615.20" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="542.33" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="29" town="town06" length="84.1">
        <waypoint x="151.60" y="179.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="166.35" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="30" town="town06" length="129.0">
        <waypoint x="406.45" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="341.92" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="31" town="town06" length="146.7">
        <waypoint x="423.98" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="363.00" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.90" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="32" town="town06" length="116.3">
        <waypoint x="353.63" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="413.00" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="469.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="33" town="town06" length="85.7">
        <waypoint x="419.79" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="427.90" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="505.23" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="34" town="town06" length="112.0">
        <waypoint x="454.80" y="317.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="505.68" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="35" town="town06" length="106.5">
        <waypoint x="448.40" y="27.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="471.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="531.64" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="36" town="town06" length="145.8">
        <waypoint x="451.60" y="93.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="425.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="381.27" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="37" town="town06" length="98.4">
        <waypoint x="718.58" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="284.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="330.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="38" town="town06" length="143.2">
        <waypoint x="329.35" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="400.98" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="472.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="39" town="town06" length="143.8">
        <waypoint x="451.60" y="227.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="425.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="40" town="town06" length="112.6">
        <waypoint x="454.80" y="20.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="61.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="472.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="41" town="town06" length="90.5">
        <waypoint x="148.40" y="42.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="167.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="200.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="42" town="town06" length="90.5">
        <waypoint x="375.13" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="304.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="294.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="43" town="town06" length="110.9">
        <waypoint x="445.20" y="97.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="420.92" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="44" town="town06" length="123.5">
        <waypoint x="301.60" y="293.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="278.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="270.59" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="45" town="town06" length="112.2">
        <waypoint x="53.00" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="109.10" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="165.20" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="46" town="town06" length="116.5">
        <waypoint x="751.60" y="32.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="731.10" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="47" town="town06" length="140.0">
        <waypoint x="448.40" y="92.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="471.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="499.84" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="48" town="town06" length="121.6">
        <waypoint x="493.57" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="554.38" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="615.20" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="49" town="town06" length="116.5">
        <waypoint x="448.40" y="355.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="472.10" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="50" town="town06" length="93.2">
        <waypoint x="376.79" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="423.05" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="469.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="51" town="town06" length="94.0">
        <waypoint x="751.60" y="189.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="754.80" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="282.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="52" town="town06" length="57.8">
        <waypoint x="122.98" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="148.40" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="83.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="53" town="town06" length="106.1">
        <waypoint x="690.87" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="637.84" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="584.80" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="54" town="town06" length="112.5">
        <waypoint x="577.20" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="352.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="55" town="town06" length="86.4">
        <waypoint x="458.00" y="227.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.10" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="523.34" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="56" town="town06" length="112.3">
        <waypoint x="685.98" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="630.17" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="574.37" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="57" town="town06" length="137.0">
        <waypoint x="417.09" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="363.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="280.60" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="58" town="town06" length="115.0">
        <waypoint x="4.80" y="17.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="61.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.90" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="59" town="town06" length="105.4">
        <waypoint x="481.88" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="353.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="60" town="town06" length="133.0">
        <waypoint x="601.60" y="152.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="219.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="61" town="town06" length="80.4">
        <waypoint x="-8.00" y="162.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-8.00" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="82.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="62" town="town06" length="143.5">
        <waypoint x="329.19" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="387.00" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="472.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="63" town="town06" length="112.9">
        <waypoint x="751.60" y="170.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="754.80" y="226.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="282.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="64" town="town06" length="80.9">
        <waypoint x="-1.60" y="291.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="20.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="52.57" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="65" town="town06" length="120.2">
        <waypoint x="448.40" y="29.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="471.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="543.18" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="66" town="town06" length="111.4">
        <waypoint x="237.38" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="169.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="67" town="town06" length="109.9">
        <waypoint x="577.08" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="632.04" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="687.00" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="68" town="town06" length="88.1">
        <waypoint x="722.93" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="49.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="69" town="town06" length="119.3">
        <waypoint x="148.40" y="40.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="167.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="230.82" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="70" town="town06" length="102.4">
        <waypoint x="328.95" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="226.71" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="71" town="town06" length="123.6">
        <waypoint x="451.60" y="290.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="423.77" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="72" town="town06" length="107.8">
        <waypoint x="390.06" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="428.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="445.20" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="329.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="73" town="town06" length="84.6">
        <waypoint x="77.63" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="74" town="town06" length="145.8">
        <waypoint x="-1.60" y="163.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="20.90" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="67.13" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="113.00" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="75" town="town06" length="60.1">
        <waypoint x="458.00" y="97.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="497.11" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="76" town="town06" length="123.9">
        <waypoint x="292.00" y="26.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="230.79" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.18" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="77" town="town06" length="75.5">
        <waypoint x="497.53" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="471.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="40.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="78" town="town06" length="109.4">
        <waypoint x="601.60" y="220.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="329.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="79" town="town06" length="91.9">
        <waypoint x="751.60" y="93.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="693.47" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="80" town="town06" length="110.9">
        <waypoint x="601.60" y="323.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="582.30" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="553.97" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="81" town="town06" length="59.5">
        <waypoint x="29.33" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="309.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="82" town="town06" length="110.9">
        <waypoint x="211.75" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="267.17" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="83" town="town06" length="138.1">
        <waypoint x="174.40" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="105.70" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="37.00" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="84" town="town06" length="121.5">
        <waypoint x="524.64" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="196.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="85" town="town06" length="120.0">
        <waypoint x="334.01" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="274.21" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="214.19" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="86" town="town06" length="142.0">
        <waypoint x="628.31" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="557.66" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="487.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="87" town="town06" length="141.9">
        <waypoint x="122.01" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="71.27" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="107.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="88" town="town06" length="68.6">
        <waypoint x="631.33" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="563.13" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="89" town="town06" length="58.9">
        <waypoint x="719.11" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="82.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="90" town="town06" length="108.1">
        <waypoint x="4.80" y="189.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.90" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="53.93" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="91" town="town06" length="95.8">
        <waypoint x="674.58" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="90.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="92" town="town06" length="97.6">
        <waypoint x="448.40" y="80.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="469.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="93" town="town06" length="91.3">
        <waypoint x="454.80" y="315.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="482.55" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="94" town="town06" length="118.7">
        <waypoint x="395.99" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.90" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="95" town="town06" length="95.5">
        <waypoint x="1.60" y="190.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="237.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="96" town="town06" length="133.4">
        <waypoint x="563.45" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="513.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="430.60" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="97" town="town06" length="107.9">
        <waypoint x="724.08" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="158.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="98" town="town06" length="114.3">
        <waypoint x="301.60" y="163.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="277.90" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="99" town="town06" length="72.3">
        <waypoint x="598.40" y="306.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="100" town="town06" length="58.6">
        <waypoint x="331.78" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="359.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="101" town="town06" length="147.8">
        <waypoint x="745.20" y="188.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="152.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="40.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="102" town="town06" length="118.3">
        <waypoint x="751.60" y="36.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="722.22" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="103" town="town06" length="76.0">
        <waypoint x="331.22" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="255.40" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="104" town="town06" length="112.4">
        <waypoint x="508.11" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="152.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="105" town="town06" length="117.0">
        <waypoint x="442.00" y="25.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="384.13" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.85" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="106" town="town06" length="113.4">
        <waypoint x="69.48" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="126.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="182.91" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="107" town="town06" length="96.7">
        <waypoint x="375.19" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.90" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="108" town="town06" length="136.6">
        <waypoint x="564.75" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="519.25" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="109" town="town06" length="139.6">
        <waypoint x="745.20" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="304.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="110" town="town06" length="53.2">
        <waypoint x="292.00" y="27.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="258.10" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="111" town="town06" length="107.3">
        <waypoint x="751.60" y="171.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="731.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="112" town="town06" length="131.8">
        <waypoint x="124.90" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="72.72" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="113" town="town06" length="96.9">
        <waypoint x="298.40" y="200.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="114" town="town06" length="124.4">
        <waypoint x="151.60" y="202.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="132.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.60" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="115" town="town06" length="109.3">
        <waypoint x="421.35" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.98" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="530.62" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="116" town="town06" length="130.7">
        <waypoint x="34.48" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="99.84" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="165.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="117" town="town06" length="88.9">
        <waypoint x="334.46" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="322.60" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="245.79" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="118" town="town06" length="85.6">
        <waypoint x="148.40" y="213.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="134.80" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="119" town="town06" length="116.6">
        <waypoint x="301.60" y="39.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="97.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="120" town="town06" length="110.9">
        <waypoint x="298.40" y="93.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="319.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="121" town="town06" length="88.0">
        <waypoint x="354.99" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="319.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="266.94" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="122" town="town06" length="74.2">
        <waypoint x="4.80" y="58.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.90" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="123" town="town06" length="128.3">
        <waypoint x="341.63" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="387.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="469.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="124" town="town06" length="78.1">
        <waypoint x="332.79" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="254.89" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="125" town="town06" length="113.4">
        <waypoint x="-8.00" y="164.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="107.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="51.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="126" town="town06" length="53.5">
        <waypoint x="266.09" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="319.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="127" town="town06" length="117.7">
        <waypoint x="445.20" y="351.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="292.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="128" town="town06" length="99.6">
        <waypoint x="301.60" y="181.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="277.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="129" town="town06" length="95.1">
        <waypoint x="751.60" y="50.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="731.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="130" town="town06" length="146.0">
        <waypoint x="474.53" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="528.66" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="152.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="131" town="town06" length="67.3">
        <waypoint x="173.69" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="106.38" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="132" town="town06" length="133.5">
        <waypoint x="103.53" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="170.27" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="237.00" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="133" town="town06" length="147.6">
        <waypoint x="424.98" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="363.00" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.90" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="134" town="town06" length="136.4">
        <waypoint x="479.54" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="537.00" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="615.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="135" town="town06" length="137.2">
        <waypoint x="601.60" y="319.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="617.70" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="676.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="136" town="town06" length="76.3">
        <waypoint x="151.60" y="79.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="137" town="town06" length="128.2">
        <waypoint x="194.44" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="263.00" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.10" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="138" town="town06" length="75.4">
        <waypoint x="148.40" y="49.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="167.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="177.89" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="139" town="town06" length="73.8">
        <waypoint x="185.87" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.40" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="89.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="140" town="town06" length="147.4">
        <waypoint x="266.17" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="385.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="413.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="141" town="town06" length="145.3">
        <waypoint x="730.13" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="657.46" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="584.80" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="142" town="town06" length="111.2">
        <waypoint x="388.52" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="333.29" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.90" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="143" town="town06" length="87.4">
        <waypoint x="748.40" y="305.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="748.40" y="282.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="748.40" y="218.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="144" town="town06" length="106.7">
        <waypoint x="-1.60" y="211.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="158.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="105.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="145" town="town06" length="83.4">
        <waypoint x="148.40" y="69.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="165.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="146" town="town06" length="119.7">
        <waypoint x="634.52" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="574.67" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="514.82" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="147" town="town06" length="89.8">
        <waypoint x="301.60" y="356.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="278.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="240.86" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="148" town="town06" length="131.1">
        <waypoint x="416.75" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="482.08" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="547.65" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="149" town="town06" length="125.7">
        <waypoint x="413.28" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.90" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="223.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="150" town="town06" length="108.7">
        <waypoint x="-1.60" y="220.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.90" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="151" town="town06" length="77.4">
        <waypoint x="304.80" y="57.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.03" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="152" town="town06" length="137.0">
        <waypoint x="546.43" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="477.92" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="409.42" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="153" town="town06" length="76.4">
        <waypoint x="308.00" y="97.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="363.19" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="154" town="town06" length="103.6">
        <waypoint x="151.60" y="52.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="104.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="155" town="town06" length="96.8">
        <waypoint x="374.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="326.07" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="156" town="town06" length="109.8">
        <waypoint x="486.24" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="223.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="157" town="town06" length="96.3">
        <waypoint x="680.33" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="632.56" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="584.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="158" town="town06" length="134.9">
        <waypoint x="404.44" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="472.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="539.36" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="159" town="town06" length="121.1">
        <waypoint x="251.97" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="280.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.11" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="160" town="town06" length="71.8">
        <waypoint x="298.40" y="28.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="321.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="346.16" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="161" town="town06" length="101.9">
        <waypoint x="308.00" y="363.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="391.48" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="162" town="town06" length="98.3">
        <waypoint x="601.60" y="354.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="617.70" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="672.63" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="163" town="town06" length="124.5">
        <waypoint x="-1.60" y="231.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="107.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="164" town="town06" length="92.3">
        <waypoint x="183.60" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.30" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="91.34" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="165" town="town06" length="56.4">
        <waypoint x="308.00" y="358.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="324.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="340.67" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="166" town="town06" length="145.4">
        <waypoint x="481.79" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="409.32" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="167" town="town06" length="77.6">
        <waypoint x="598.40" y="196.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="582.80" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="575.91" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="168" town="town06" length="59.1">
        <waypoint x="482.82" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="176.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="169" town="town06" length="79.7">
        <waypoint x="601.60" y="324.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="584.30" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="170" town="town06" length="129.0">
        <waypoint x="601.60" y="349.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="617.70" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="657.77" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="697.83" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="171" town="town06" length="132.3">
        <waypoint x="637.63" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="683.54" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="282.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="172" town="town06" length="133.4">
        <waypoint x="544.42" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="478.10" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="411.63" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="173" town="town06" length="86.9">
        <waypoint x="207.86" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.40" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="228.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="174" town="town06" length="140.1">
        <waypoint x="274.85" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="204.83" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.80" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="175" town="town06" length="142.7">
        <waypoint x="230.25" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.40" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="65.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="176" town="town06" length="124.1">
        <waypoint x="361.62" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="423.31" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="485.14" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="177" town="town06" length="108.5">
        <waypoint x="445.20" y="101.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="427.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="178" town="town06" length="103.6">
        <waypoint x="336.61" y="398.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="280.60" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="233.20" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="179" town="town06" length="120.6">
        <waypoint x="751.60" y="157.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="731.10" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="180" town="town06" length="127.1">
        <waypoint x="85.41" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="64.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="181" town="town06" length="133.7">
        <waypoint x="186.28" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="237.00" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="319.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="182" town="town06" length="121.0">
        <waypoint x="347.89" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="319.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="226.91" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="183" town="town06" length="54.8">
        <waypoint x="-8.00" y="292.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="237.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="184" town="town06" length="120.7">
        <waypoint x="751.60" y="95.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="660.75" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="185" town="town06" length="113.9">
        <waypoint x="239.51" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="182.89" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="126.29" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="186" town="town06" length="77.9">
        <waypoint x="124.41" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="184.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="187" town="town06" length="97.6">
        <waypoint x="458.00" y="355.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="528.87" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="188" town="town06" length="133.6">
        <waypoint x="723.38" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="670.11" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="617.20" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="601.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="189" town="town06" length="110.8">
        <waypoint x="661.75" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="155.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="190" town="town06" length="145.5">
        <waypoint x="702.50" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="630.12" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="557.75" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="191" town="town06" length="65.4">
        <waypoint x="25.35" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="216.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="192" town="town06" length="124.5">
        <waypoint x="530.88" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="471.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="56.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="193" town="town06" length="97.9">
        <waypoint x="525.32" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="476.36" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="427.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="194" town="town06" length="135.9">
        <waypoint x="720.70" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="652.75" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="584.80" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="195" town="town06" length="56.0">
        <waypoint x="271.83" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="327.65" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="196" town="town06" length="134.4">
        <waypoint x="448.40" y="224.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="474.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="493.77" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="197" town="town06" length="117.8">
        <waypoint x="652.11" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="152.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="198" town="town06" length="88.9">
        <waypoint x="568.09" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="319.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="199" town="town06" length="140.5">
        <waypoint x="745.20" y="160.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="90.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="20.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="200" town="town06" length="136.7">
        <waypoint x="414.12" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="345.76" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="277.40" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="201" town="town06" length="103.3">
        <waypoint x="745.20" y="350.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="284.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="729.10" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="721.21" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="202" town="town06" length="145.1">
        <waypoint x="178.25" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="237.00" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.79" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="203" town="town06" length="128.8">
        <waypoint x="388.22" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.13" y="398.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.95" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="204" town="town06" length="99.6">
        <waypoint x="304.80" y="59.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="158.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="205" town="town06" length="147.6">
        <waypoint x="277.12" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="222.16" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.40" y="237.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="206" town="town06" length="87.8">
        <waypoint x="717.76" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="185.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="207" town="town06" length="67.5">
        <waypoint x="332.79" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="265.51" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="208" town="town06" length="73.5">
        <waypoint x="748.40" y="177.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="748.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="209" town="town06" length="100.1">
        <waypoint x="669.81" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="751.60" y="152.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="210" town="town06" length="103.7">
        <waypoint x="1.60" y="52.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="103.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="211" town="town06" length="89.3">
        <waypoint x="413.72" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="427.40" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="502.76" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="212" town="town06" length="129.0">
        <waypoint x="148.40" y="196.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="167.20" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="214.73" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="213" town="town06" length="110.9">
        <waypoint x="562.25" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.30" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="598.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="307.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="214" town="town06" length="96.1">
        <waypoint x="-8.00" y="164.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-8.00" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="68.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="215" town="town06" length="113.9">
        <waypoint x="366.22" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="422.79" y="125.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="479.52" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="216" town="town06" length="136.9">
        <waypoint x="451.60" y="363.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="382.64" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="217" town="town06" length="100.3">
        <waypoint x="304.80" y="296.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="322.60" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="218" town="town06" length="145.7">
        <waypoint x="176.95" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="249.77" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="219" town="town06" length="93.0">
        <waypoint x="523.04" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="476.87" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="430.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="220" town="town06" length="113.4">
        <waypoint x="342.95" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="384.61" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.90" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="445.20" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="221" town="town06" length="111.7">
        <waypoint x="392.20" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="430.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="503.88" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="222" town="town06" length="103.7">
        <waypoint x="368.92" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="420.44" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="472.10" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="223" town="town06" length="117.0">
        <waypoint x="214.26" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="165.70" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="97.29" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="224" town="town06" length="110.0">
        <waypoint x="126.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="236.89" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="225" town="town06" length="127.1">
        <waypoint x="295.20" y="293.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="230.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="226" town="town06" length="77.1">
        <waypoint x="1.60" y="84.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="161.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="227" town="town06" length="106.4">
        <waypoint x="384.51" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="228" town="town06" length="62.5">
        <waypoint x="758.00" y="226.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="754.80" y="288.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="229" town="town06" length="120.5">
        <waypoint x="199.42" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="263.00" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="319.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="230" town="town06" length="122.9">
        <waypoint x="454.80" y="33.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="94.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="231" town="town06" length="124.1">
        <waypoint x="-1.60" y="209.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="86.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="232" town="town06" length="137.6">
        <waypoint x="415.74" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="369.74" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="324.10" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="233" town="town06" length="122.1">
        <waypoint x="199.73" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="234" town="town06" length="126.7">
        <waypoint x="601.60" y="162.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="617.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="642.38" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="235" town="town06" length="91.1">
        <waypoint x="598.40" y="338.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="615.20" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="236" town="town06" length="139.9">
        <waypoint x="76.45" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="342.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="237" town="town06" length="102.3">
        <waypoint x="380.49" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="427.90" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="482.18" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="238" town="town06" length="116.4">
        <waypoint x="448.40" y="220.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="162.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="239" town="town06" length="97.8">
        <waypoint x="519.29" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="568.17" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="617.05" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="240" town="town06" length="121.2">
        <waypoint x="454.80" y="27.37" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="474.10" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="487.98" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="241" town="town06" length="74.7">
        <waypoint x="751.60" y="225.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="729.10" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="706.33" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="242" town="town06" length="134.3">
        <waypoint x="197.29" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="130.15" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.00" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="243" town="town06" length="69.0">
        <waypoint x="628.74" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="560.14" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="244" town="town06" length="144.9">
        <waypoint x="451.60" y="355.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="428.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.00" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="398.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="245" town="town06" length="53.3">
        <waypoint x="563.09" y="255.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="616.04" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="246" town="town06" length="125.9">
        <waypoint x="414.21" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="93.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="247" town="town06" length="99.7">
        <waypoint x="445.20" y="224.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="442.00" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="425.37" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="248" town="town06" length="121.9">
        <waypoint x="114.98" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="67.76" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="249" town="town06" length="88.7">
        <waypoint x="345.51" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="304.80" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="56.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="250" town="town06" length="121.8">
        <waypoint x="148.40" y="31.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="132.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="91.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="50.29" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="251" town="town06" length="79.1">
        <waypoint x="745.20" y="206.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="731.10" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="252" town="town06" length="129.2">
        <waypoint x="-4.80" y="236.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-8.00" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="107.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="253" town="town06" length="106.7">
        <waypoint x="650.19" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="729.10" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="745.20" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="254" town="town06" length="120.3">
        <waypoint x="398.56" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="337.00" y="398.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="278.83" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="255" town="town06" length="122.0">
        <waypoint x="295.20" y="225.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="165.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="256" town="town06" length="110.7">
        <waypoint x="292.00" y="29.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="202.54" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="257" town="town06" length="73.7">
        <waypoint x="298.40" y="162.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="324.10" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="345.51" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="258" town="town06" length="121.2">
        <waypoint x="114.26" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="67.40" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="20.90" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="259" town="town06" length="122.5">
        <waypoint x="523.68" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.80" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="601.60" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="308.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="260" town="town06" length="120.7">
        <waypoint x="601.60" y="215.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="335.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="261" town="town06" length="122.2">
        <waypoint x="745.20" y="208.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="152.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="745.20" y="86.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="262" town="town06" length="144.9">
        <waypoint x="325.07" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="387.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="469.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="263" town="town06" length="125.1">
        <waypoint x="568.71" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="521.22" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="264" town="town06" length="105.8">
        <waypoint x="200.58" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="265" town="town06" length="69.5">
        <waypoint x="448.40" y="36.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="471.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="485.96" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="266" town="town06" length="67.8">
        <waypoint x="4.80" y="225.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="20.90" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="49.07" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="267" town="town06" length="89.5">
        <waypoint x="292.00" y="33.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="275.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="227.85" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="268" town="town06" length="129.0">
        <waypoint x="458.00" y="94.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="158.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.00" y="223.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="269" town="town06" length="127.2">
        <waypoint x="554.64" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="491.02" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="427.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="270" town="town06" length="73.7">
        <waypoint x="301.60" y="225.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="275.90" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.43" y="264.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="271" town="town06" length="108.7">
        <waypoint x="190.45" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.30" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.75" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="272" town="town06" length="85.3">
        <waypoint x="601.60" y="176.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="615.20" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="273" town="town06" length="127.9">
        <waypoint x="-1.60" y="216.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="157.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="20.90" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="44.50" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="274" town="town06" length="126.1">
        <waypoint x="292.00" y="162.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="99.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="37.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="275" town="town06" length="96.1">
        <waypoint x="601.60" y="196.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="601.60" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="582.80" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="565.22" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="276" town="town06" length="102.8">
        <waypoint x="4.80" y="30.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="105.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.90" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="277" town="town06" length="81.3">
        <waypoint x="477.26" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="471.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="67.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="278" town="town06" length="54.3">
        <waypoint x="415.00" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="425.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="445.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="445.20" y="220.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="279" town="town06" length="83.9">
        <waypoint x="148.40" y="42.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="167.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="193.60" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="280" town="town06" length="139.3">
        <waypoint x="-4.80" y="217.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-8.00" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="78.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="281" town="town06" length="53.9">
        <waypoint x="328.62" y="394.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="274.95" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="282" town="town06" length="98.9">
        <waypoint x="70.09" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.60" y="20.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="283" town="town06" length="100.8">
        <waypoint x="758.00" y="223.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="758.00" y="234.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="754.80" y="323.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="284" town="town06" length="76.0">
        <waypoint x="410.06" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="486.06" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="285" town="town06" length="126.6">
        <waypoint x="151.60" y="59.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="167.20" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="219.06" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="286" town="town06" length="121.5">
        <waypoint x="751.60" y="26.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="751.60" y="102.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="731.10" y="134.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="287" town="town06" length="120.5">
        <waypoint x="298.40" y="103.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="63.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="298.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="319.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="288" town="town06" length="112.4">
        <waypoint x="544.58" y="268.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="474.10" y="271.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="454.80" y="287.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="297.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="289" town="town06" length="93.7">
        <waypoint x="66.56" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="132.80" y="118.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="148.40" y="104.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="290" town="town06" length="104.7">
        <waypoint x="225.57" y="252.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="295.20" y="210.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="291" town="town06" length="128.1">
        <waypoint x="235.72" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="261.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.40" y="235.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="148.40" y="215.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="292" town="town06" length="142.0">
        <waypoint x="545.84" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="582.30" y="385.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="598.40" y="368.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="598.40" y="292.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="293" town="town06" length="130.4">
        <waypoint x="308.00" y="223.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="304.80" y="288.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="308.00" y="353.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="294" town="town06" length="104.7">
        <waypoint x="244.45" y="138.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="167.20" y="141.20" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="295" town="town06" length="109.3">
        <waypoint x="264.23" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="248.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="295.20" y="232.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="292.00" y="167.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="296" town="town06" length="81.9">
        <waypoint x="-4.80" y="165.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="83.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="297" town="town06" length="136.5">
        <waypoint x="1.60" y="99.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="167.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="236.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="298" town="town06" length="64.5">
        <waypoint x="458.00" y="225.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="454.80" y="289.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="299" town="town06" length="137.8">
        <waypoint x="184.01" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="230.13" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.90" y="258.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.60" y="285.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
</routes>
