<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town03" length="128.4">
        <waypoint x="-4.80" y="348.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="298.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="220.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="1" town="town03" length="129.9">
        <waypoint x="-1.60" y="147.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="23.90" y="26.79" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
    </route>
    <route id="2" town="town03" length="110.5">
        <waypoint x="202.41" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="215.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="241.60" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="165.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="3" town="town03" length="107.5">
        <waypoint x="91.60" y="61.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="115.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="169.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="4" town="town03" length="128.8">
        <waypoint x="391.60" y="337.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="371.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="371.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="312.56" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="5" town="town03" length="118.2">
        <waypoint x="91.60" y="135.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="175.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="74.30" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="6" town="town03" length="111.0">
        <waypoint x="461.90" y="44.80" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
        <waypoint x="419.81" y="10.43" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
        <waypoint x="365.16" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="7" town="town03" length="123.4">
        <waypoint x="232.00" y="116.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="68.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="217.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="8" town="town03" length="59.3">
        <waypoint x="238.40" y="26.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="261.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="275.07" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="9" town="town03" length="86.1">
        <waypoint x="333.76" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="374.30" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="419.09" y="469.87" z="0.00" pitch="0.0" roll="0.0" yaw="22.5"/>
    </route>
    <route id="10" town="town03" length="91.5">
        <waypoint x="222.43" y="267.49" z="0.00" pitch="0.0" roll="0.0" yaw="147.8"/>
        <waypoint x="220.90" y="213.47" z="0.00" pitch="0.0" roll="0.0" yaw="32.2"/>
        <waypoint x="238.40" y="194.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="11" town="town03" length="142.7">
        <waypoint x="475.20" y="216.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="145.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="473.51" y="74.08" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
    </route>
    <route id="12" town="town03" length="134.0">
        <waypoint x="371.93" y="194.39" z="0.00" pitch="0.0" roll="0.0" yaw="79.1"/>
        <waypoint x="404.62" y="136.58" z="0.00" pitch="0.0" roll="0.0" yaw="79.1"/>
        <waypoint x="388.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="13" town="town03" length="72.8">
        <waypoint x="442.07" y="465.20" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
        <waypoint x="374.30" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="14" town="town03" length="113.2">
        <waypoint x="388.40" y="326.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="270.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="373.38" y="216.49" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
    </route>
    <route id="15" town="town03" length="146.9">
        <waypoint x="366.96" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="298.00" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="220.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="16" town="town03" length="132.1">
        <waypoint x="241.60" y="300.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="216.11" y="376.81" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="190.41" y="376.01" z="0.00" pitch="0.0" roll="0.0" yaw="-152.2"/>
    </route>
    <route id="17" town="town03" length="110.5">
        <waypoint x="179.88" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="18" town="town03" length="134.3">
        <waypoint x="91.60" y="121.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="168.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="107.70" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="116.03" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="19" town="town03" length="99.0">
        <waypoint x="172.32" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="122.83" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.76" y="480.02" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    </route>
    <route id="20" town="town03" length="76.8">
        <waypoint x="168.73" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="215.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="235.20" y="74.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="21" town="town03" length="57.7">
        <waypoint x="416.53" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="359.07" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="22" town="town03" length="141.2">
        <waypoint x="478.63" y="412.04" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="440.24" y="466.32" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
        <waypoint x="374.30" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="23" town="town03" length="88.8">
        <waypoint x="269.80" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="220.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="181.25" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="24" town="town03" length="127.4">
        <waypoint x="126.65" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="64.00" y="477.68" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="15.04" y="442.46" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
    </route>
    <route id="25" town="town03" length="77.9">
        <waypoint x="141.39" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="64.47" y="477.80" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    </route>
    <route id="26" town="town03" length="135.7">
        <waypoint x="88.40" y="434.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="413.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="110.29" y="401.30" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="176.08" y="380.05" z="0.00" pitch="0.0" roll="0.0" yaw="35.7"/>
    </route>
    <route id="27" town="town03" length="118.3">
        <waypoint x="248.00" y="65.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="72.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="305.77" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="346.94" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="28" town="town03" length="75.1">
        <waypoint x="451.96" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="289.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="29" town="town03" length="139.1">
        <waypoint x="91.60" y="106.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="160.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="105.70" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="30" town="town03" length="117.7">
        <waypoint x="1.60" y="195.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="220.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="313.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="31" town="town03" length="141.8">
        <waypoint x="88.40" y="343.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="272.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="202.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="32" town="town03" length="72.6">
        <waypoint x="232.00" y="26.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="178.00" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="33" town="town03" length="87.8">
        <waypoint x="307.89" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.10" y="266.53" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="241.60" y="285.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="34" town="town03" length="101.1">
        <waypoint x="57.72" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="108.52" y="400.37" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="152.73" y="396.87" z="0.00" pitch="0.0" roll="0.0" yaw="35.8"/>
    </route>
    <route id="35" town="town03" length="97.5">
        <waypoint x="388.40" y="276.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="375.99" y="183.58" z="0.00" pitch="0.0" roll="0.0" yaw="62.2"/>
    </route>
    <route id="36" town="town03" length="141.0">
        <waypoint x="457.46" y="446.71" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
        <waypoint x="478.40" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="308.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="37" town="town03" length="85.5">
        <waypoint x="388.40" y="312.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="405.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="38" town="town03" length="128.3">
        <waypoint x="475.40" y="68.25" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="437.34" y="15.66" z="0.00" pitch="0.0" roll="0.0" yaw="148.5"/>
        <waypoint x="374.30" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="39" town="town03" length="60.3">
        <waypoint x="488.00" y="210.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="270.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="40" town="town03" length="129.5">
        <waypoint x="270.20" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.00" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="371.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="41" town="town03" length="135.9">
        <waypoint x="211.06" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="159.63" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="108.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="42" town="town03" length="125.4">
        <waypoint x="460.55" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="391.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="307.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="43" town="town03" length="125.6">
        <waypoint x="388.40" y="304.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="376.24" y="183.10" z="0.00" pitch="0.0" roll="0.0" yaw="62.2"/>
    </route>
    <route id="44" town="town03" length="75.7">
        <waypoint x="122.42" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="91.60" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="53.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="45" town="town03" length="108.8">
        <waypoint x="299.84" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="362.83" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="391.60" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="46" town="town03" length="128.5">
        <waypoint x="27.87" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="177.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="136.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="47" town="town03" length="86.3">
        <waypoint x="54.29" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="73.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="136.40" y="404.65" z="0.00" pitch="0.0" roll="0.0" yaw="10.9"/>
    </route>
    <route id="48" town="town03" length="119.7">
        <waypoint x="65.53" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="309.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="49" town="town03" length="134.9">
        <waypoint x="-1.60" y="271.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.40" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="63.57" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="105.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="50" town="town03" length="66.1">
        <waypoint x="62.97" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="128.74" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="51" town="town03" length="117.2">
        <waypoint x="209.20" y="-8.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="267.57" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.18" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="52" town="town03" length="95.7">
        <waypoint x="-8.00" y="269.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="220.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="173.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="53" town="town03" length="114.4">
        <waypoint x="91.60" y="131.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="173.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="105.70" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="54" town="town03" length="119.9">
        <waypoint x="481.60" y="288.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="330.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="460.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="55" town="town03" length="135.9">
        <waypoint x="25.63" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="315.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="366.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="56" town="town03" length="85.2">
        <waypoint x="459.00" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="416.40" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="373.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="57" town="town03" length="87.5">
        <waypoint x="91.60" y="29.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="73.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="117.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="58" town="town03" length="96.7">
        <waypoint x="11.97" y="437.45" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
        <waypoint x="-0.02" y="406.24" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="-1.60" y="344.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="59" town="town03" length="135.4">
        <waypoint x="407.25" y="139.87" z="0.00" pitch="0.0" roll="0.0" yaw="-100.9"/>
        <waypoint x="374.44" y="198.32" z="0.00" pitch="0.0" roll="0.0" yaw="-100.9"/>
        <waypoint x="391.60" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="60" town="town03" length="102.5">
        <waypoint x="420.26" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="479.57" y="408.12" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="471.17" y="432.32" z="0.00" pitch="0.0" roll="0.0" yaw="-121.5"/>
    </route>
    <route id="61" town="town03" length="99.1">
        <waypoint x="232.00" y="28.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.52" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="62" town="town03" length="72.3">
        <waypoint x="-1.60" y="140.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.84" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="24.05" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="63" town="town03" length="141.0">
        <waypoint x="-1.13" y="64.66" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
        <waypoint x="40.27" y="9.62" z="0.00" pitch="0.0" roll="0.0" yaw="31.5"/>
        <waypoint x="108.25" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="64" town="town03" length="135.5">
        <waypoint x="88.40" y="209.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="141.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="65" town="town03" length="79.4">
        <waypoint x="52.45" y="3.24" z="0.00" pitch="0.0" roll="0.0" yaw="22.5"/>
        <waypoint x="130.86" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="66" town="town03" length="95.2">
        <waypoint x="269.10" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="220.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="174.13" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="67" town="town03" length="90.1">
        <waypoint x="155.91" y="398.51" z="0.00" pitch="0.0" roll="0.0" yaw="-144.3"/>
        <waypoint x="108.41" y="403.93" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="88.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="68" town="town03" length="101.5">
        <waypoint x="478.40" y="118.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.17" y="67.27" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="447.66" y="23.36" z="0.00" pitch="0.0" roll="0.0" yaw="139.5"/>
    </route>
    <route id="69" town="town03" length="78.1">
        <waypoint x="321.53" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="371.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="70" town="town03" length="93.2">
        <waypoint x="335.05" y="478.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="374.30" y="478.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="428.12" y="469.59" z="0.00" pitch="0.0" roll="0.0" yaw="22.5"/>
    </route>
    <route id="71" town="town03" length="78.2">
        <waypoint x="235.20" y="71.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="217.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="72" town="town03" length="123.3">
        <waypoint x="433.05" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="413.15" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="403.92" y="108.41" z="0.00" pitch="0.0" roll="0.0" yaw="-62.2"/>
        <waypoint x="386.50" y="172.60" z="0.00" pitch="0.0" roll="0.0" yaw="-125.8"/>
    </route>
    <route id="73" town="town03" length="128.0">
        <waypoint x="69.72" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="179.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="74" town="town03" length="123.8">
        <waypoint x="182.79" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="447.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="75" town="town03" length="83.1">
        <waypoint x="411.85" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="391.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="314.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="76" town="town03" length="89.2">
        <waypoint x="238.40" y="72.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="259.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="77" town="town03" length="83.1">
        <waypoint x="241.60" y="323.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="364.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="405.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="78" town="town03" length="121.9">
        <waypoint x="62.46" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="88.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="174.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="132.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="79" town="town03" length="141.7">
        <waypoint x="370.56" y="203.50" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
        <waypoint x="393.11" y="157.95" z="0.00" pitch="0.0" roll="0.0" yaw="54.2"/>
        <waypoint x="401.30" y="110.29" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
        <waypoint x="411.15" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="80" town="town03" length="88.4">
        <waypoint x="248.00" y="360.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="405.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="448.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="81" town="town03" length="77.0">
        <waypoint x="177.59" y="379.15" z="0.00" pitch="0.0" roll="0.0" yaw="27.8"/>
        <waypoint x="217.99" y="374.18" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="235.20" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="361.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="82" town="town03" length="122.0">
        <waypoint x="-1.60" y="186.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="125.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="1.87" y="65.88" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
    </route>
    <route id="83" town="town03" length="100.8">
        <waypoint x="335.26" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.60" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="244.80" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="84" town="town03" length="136.9">
        <waypoint x="244.80" y="360.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="409.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="220.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="85" town="town03" length="145.3">
        <waypoint x="325.05" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="262.60" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="179.78" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="86" town="town03" length="105.2">
        <waypoint x="327.49" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.10" y="266.53" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="244.80" y="285.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="87" town="town03" length="88.2">
        <waypoint x="26.19" y="446.05" z="0.00" pitch="0.0" roll="0.0" yaw="-49.6"/>
        <waypoint x="62.24" y="470.42" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
        <waypoint x="105.70" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="88" town="town03" length="101.9">
        <waypoint x="53.82" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="339.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="89" town="town03" length="102.4">
        <waypoint x="388.40" y="280.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="376.34" y="182.90" z="0.00" pitch="0.0" roll="0.0" yaw="62.2"/>
    </route>
    <route id="90" town="town03" length="113.6">
        <waypoint x="88.40" y="153.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="39.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="91" town="town03" length="112.1">
        <waypoint x="409.67" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="182.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="92" town="town03" length="145.0">
        <waypoint x="287.08" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="359.58" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="430.86" y="4.61" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
    </route>
    <route id="93" town="town03" length="87.1">
        <waypoint x="-4.80" y="160.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="116.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-3.20" y="73.30" z="0.00" pitch="0.0" roll="0.0" yaw="76.5"/>
    </route>
    <route id="94" town="town03" length="109.4">
        <waypoint x="235.20" y="319.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="222.62" y="267.61" z="0.00" pitch="0.0" roll="0.0" yaw="147.8"/>
        <waypoint x="212.39" y="222.62" z="0.00" pitch="0.0" roll="0.0" yaw="57.8"/>
    </route>
    <route id="95" town="town03" length="128.0">
        <waypoint x="248.00" y="359.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="408.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="262.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="96" town="town03" length="89.8">
        <waypoint x="316.37" y="478.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="361.26" y="478.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="406.41" y="476.68" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
    </route>
    <route id="97" town="town03" length="131.3">
        <waypoint x="59.33" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="88.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="170.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="126.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="98" town="town03" length="90.0">
        <waypoint x="235.20" y="312.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="213.47" y="259.10" z="0.00" pitch="0.0" roll="0.0" yaw="122.2"/>
        <waypoint x="194.98" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="99" town="town03" length="118.0">
        <waypoint x="22.57" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="91.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="292.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="100" town="town03" length="122.6">
        <waypoint x="7.87" y="421.99" z="0.00" pitch="0.0" roll="0.0" yaw="-67.5"/>
        <waypoint x="49.34" y="468.44" z="0.00" pitch="0.0" roll="0.0" yaw="-31.5"/>
        <waypoint x="110.41" y="478.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="101" town="town03" length="126.7">
        <waypoint x="119.60" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="70.52" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="102" town="town03" length="63.8">
        <waypoint x="448.39" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="274.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="103" town="town03" length="129.4">
        <waypoint x="469.69" y="60.48" z="0.00" pitch="0.0" roll="0.0" yaw="112.5"/>
        <waypoint x="427.51" y="13.62" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
        <waypoint x="364.28" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="104" town="town03" length="129.4">
        <waypoint x="91.60" y="450.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="107.70" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.59" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="199.48" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="105" town="town03" length="132.7">
        <waypoint x="88.40" y="443.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="310.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="106" town="town03" length="121.5">
        <waypoint x="169.97" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="217.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="291.50" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="107" town="town03" length="60.1">
        <waypoint x="118.55" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="206.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="108" town="town03" length="120.7">
        <waypoint x="481.60" y="285.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="346.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="480.02" y="406.24" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
    </route>
    <route id="109" town="town03" length="79.1">
        <waypoint x="391.60" y="363.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="371.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="408.20" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.65" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="110" town="town03" length="94.3">
        <waypoint x="475.20" y="327.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="460.60" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="111" town="town03" length="130.8">
        <waypoint x="4.80" y="154.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="21.40" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="58.00" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="112" town="town03" length="70.5">
        <waypoint x="475.20" y="144.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="473.51" y="74.08" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
    </route>
    <route id="113" town="town03" length="132.1">
        <waypoint x="366.51" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="315.56" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.60" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="244.80" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="114" town="town03" length="78.0">
        <waypoint x="408.79" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="115" town="town03" length="146.2">
        <waypoint x="450.35" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="479.57" y="408.12" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="458.07" y="450.91" z="0.00" pitch="0.0" roll="0.0" yaw="-130.5"/>
        <waypoint x="418.00" y="477.21" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
    </route>
    <route id="116" town="town03" length="90.8">
        <waypoint x="455.11" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="410.02" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="364.83" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="117" town="town03" length="82.9">
        <waypoint x="248.00" y="358.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="305.13" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="118" town="town03" length="79.5">
        <waypoint x="238.40" y="114.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="264.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="297.62" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="119" town="town03" length="79.7">
        <waypoint x="31.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="108.52" y="400.37" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
    </route>
    <route id="120" town="town03" length="103.9">
        <waypoint x="262.56" y="263.58" z="0.00" pitch="0.0" roll="0.0" yaw="-135.0"/>
        <waypoint x="259.10" y="266.53" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="244.80" y="287.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="358.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="121" town="town03" length="108.0">
        <waypoint x="435.36" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="473.05" y="72.14" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="445.16" y="25.43" z="0.00" pitch="0.0" roll="0.0" yaw="139.6"/>
    </route>
    <route id="122" town="town03" length="141.2">
        <waypoint x="195.53" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="124.91" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="54.29" y="9.41" z="0.00" pitch="0.0" roll="0.0" yaw="-157.5"/>
    </route>
    <route id="123" town="town03" length="86.7">
        <waypoint x="232.00" y="29.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="166.77" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="124" town="town03" length="84.1">
        <waypoint x="218.22" y="264.36" z="0.00" pitch="0.0" roll="0.0" yaw="135.0"/>
        <waypoint x="220.90" y="213.47" z="0.00" pitch="0.0" roll="0.0" yaw="32.2"/>
        <waypoint x="235.20" y="194.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="125" town="town03" length="78.5">
        <waypoint x="421.33" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.01" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="126" town="town03" length="127.9">
        <waypoint x="46.91" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.84" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="6.95" y="407.86" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
        <waypoint x="49.21" y="464.60" z="0.00" pitch="0.0" roll="0.0" yaw="-31.5"/>
    </route>
    <route id="127" town="town03" length="84.8">
        <waypoint x="391.60" y="328.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="370.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="412.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="128" town="town03" length="103.0">
        <waypoint x="451.58" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="317.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="129" town="town03" length="77.1">
        <waypoint x="30.81" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="302.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="130" town="town03" length="117.2">
        <waypoint x="421.54" y="468.86" z="0.00" pitch="0.0" roll="0.0" yaw="22.5"/>
        <waypoint x="464.51" y="430.94" z="0.00" pitch="0.0" roll="0.0" yaw="58.5"/>
        <waypoint x="475.20" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="131" town="town03" length="106.3">
        <waypoint x="88.40" y="445.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="411.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="339.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="132" town="town03" length="131.3">
        <waypoint x="91.60" y="56.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="122.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="188.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="133" town="town03" length="125.4">
        <waypoint x="238.40" y="156.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="32.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="134" town="town03" length="117.6">
        <waypoint x="244.80" y="22.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="72.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="302.64" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="135" town="town03" length="124.5">
        <waypoint x="475.20" y="157.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="457.04" y="37.73" z="0.00" pitch="0.0" roll="0.0" yaw="130.4"/>
    </route>
    <route id="136" town="town03" length="79.2">
        <waypoint x="16.05" y="444.03" z="0.00" pitch="0.0" roll="0.0" yaw="130.5"/>
        <waypoint x="0.43" y="408.12" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="22.28" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="137" town="town03" length="129.2">
        <waypoint x="238.40" y="71.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="261.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="299.96" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="138" town="town03" length="113.2">
        <waypoint x="384.20" y="175.78" z="0.00" pitch="0.0" roll="0.0" yaw="-125.8"/>
        <waypoint x="375.59" y="212.65" z="0.00" pitch="0.0" roll="0.0" yaw="-79.1"/>
        <waypoint x="362.83" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="334.42" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="139" town="town03" length="81.0">
        <waypoint x="244.80" y="25.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="65.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="140" town="town03" length="139.6">
        <waypoint x="408.40" y="472.92" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="463.13" y="433.19" z="0.00" pitch="0.0" roll="0.0" yaw="58.5"/>
        <waypoint x="475.20" y="365.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="141" town="town03" length="131.9">
        <waypoint x="130.65" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="196.63" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="142" town="town03" length="141.6">
        <waypoint x="391.60" y="418.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="407.86" y="473.05" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="463.98" y="431.81" z="0.00" pitch="0.0" roll="0.0" yaw="58.5"/>
    </route>
    <route id="143" town="town03" length="99.3">
        <waypoint x="238.40" y="25.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="261.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="316.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="144" town="town03" length="119.5">
        <waypoint x="469.32" y="38.53" z="0.00" pitch="0.0" roll="0.0" yaw="-58.5"/>
        <waypoint x="483.20" y="73.30" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
        <waypoint x="484.80" y="155.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="145" town="town03" length="107.7">
        <waypoint x="456.16" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="405.70" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="349.03" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="146" town="town03" length="87.4">
        <waypoint x="418.68" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="405.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="331.47" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="147" town="town03" length="61.3">
        <waypoint x="430.73" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="413.15" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="403.92" y="108.41" z="0.00" pitch="0.0" roll="0.0" yaw="-62.2"/>
        <waypoint x="408.08" y="119.45" z="0.00" pitch="0.0" roll="0.0" yaw="-79.1"/>
    </route>
    <route id="148" town="town03" length="144.4">
        <waypoint x="235.20" y="65.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="144.82" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="149" town="town03" length="62.8">
        <waypoint x="208.84" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="271.38" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="150" town="town03" length="121.7">
        <waypoint x="408.25" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="292.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="151" town="town03" length="123.1">
        <waypoint x="428.51" y="7.10" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
        <waypoint x="470.89" y="47.22" z="0.00" pitch="0.0" roll="0.0" yaw="-58.5"/>
        <waypoint x="481.60" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="152" town="town03" length="62.0">
        <waypoint x="-4.80" y="270.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="208.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="153" town="town03" length="106.2">
        <waypoint x="459.71" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="391.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="289.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="154" town="town03" length="75.3">
        <waypoint x="269.83" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="194.75" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="155" town="town03" length="143.5">
        <waypoint x="267.66" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="339.41" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="411.15" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="156" town="town03" length="82.9">
        <waypoint x="241.60" y="449.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="218.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="185.21" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="157" town="town03" length="94.5">
        <waypoint x="238.40" y="67.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="261.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="269.56" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="158" town="town03" length="130.0">
        <waypoint x="235.20" y="301.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="213.99" y="259.94" z="0.00" pitch="0.0" roll="0.0" yaw="122.2"/>
        <waypoint x="220.90" y="213.47" z="0.00" pitch="0.0" roll="0.0" yaw="32.2"/>
        <waypoint x="235.20" y="194.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="159" town="town03" length="86.3">
        <waypoint x="319.99" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="362.80" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="405.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="160" town="town03" length="146.5">
        <waypoint x="88.40" y="363.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="290.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="161" town="town03" length="137.7">
        <waypoint x="120.20" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="70.81" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="220.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="162" town="town03" length="109.0">
        <waypoint x="208.01" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.31" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="316.83" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="163" town="town03" length="105.3">
        <waypoint x="404.41" y="137.66" z="0.00" pitch="0.0" roll="0.0" yaw="79.1"/>
        <waypoint x="400.37" y="108.52" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
        <waypoint x="388.40" y="36.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="164" town="town03" length="81.8">
        <waypoint x="88.40" y="58.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="107.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="115.18" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="165" town="town03" length="124.3">
        <waypoint x="475.20" y="117.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="458.16" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="415.98" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="373.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="166" town="town03" length="132.9">
        <waypoint x="271.02" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="204.80" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="138.34" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="167" town="town03" length="137.9">
        <waypoint x="478.40" y="145.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="476.68" y="73.59" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="440.03" y="17.30" z="0.00" pitch="0.0" roll="0.0" yaw="148.5"/>
    </route>
    <route id="168" town="town03" length="96.6">
        <waypoint x="391.60" y="41.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="408.50" y="133.38" z="0.00" pitch="0.0" roll="0.0" yaw="-100.9"/>
    </route>
    <route id="169" town="town03" length="71.2">
        <waypoint x="444.99" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="373.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="170" town="town03" length="118.6">
        <waypoint x="187.88" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.00" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="171" town="town03" length="130.3">
        <waypoint x="238.40" y="163.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="264.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="298.90" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="172" town="town03" length="75.7">
        <waypoint x="68.89" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="173" town="town03" length="102.5">
        <waypoint x="297.68" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="372.30" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.40" y="460.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="174" town="town03" length="130.0">
        <waypoint x="123.41" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="169.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="215.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="241.60" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="175" town="town03" length="101.0">
        <waypoint x="304.22" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.10" y="266.53" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="241.60" y="287.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="301.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="176" town="town03" length="68.2">
        <waypoint x="209.31" y="371.68" z="0.00" pitch="0.0" roll="0.0" yaw="-10.9"/>
        <waypoint x="217.99" y="374.18" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
        <waypoint x="241.60" y="407.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="422.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="177" town="town03" length="129.8">
        <waypoint x="334.58" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="374.30" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="457.18" y="23.13" z="0.00" pitch="0.0" roll="0.0" yaw="-49.5"/>
    </route>
    <route id="178" town="town03" length="108.0">
        <waypoint x="411.44" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="131.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="179" town="town03" length="144.0">
        <waypoint x="456.09" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="372.71" y="214.63" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
        <waypoint x="383.74" y="170.96" z="0.00" pitch="0.0" roll="0.0" yaw="54.3"/>
    </route>
    <route id="180" town="town03" length="118.0">
        <waypoint x="91.60" y="293.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="352.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="411.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="181" town="town03" length="91.6">
        <waypoint x="388.40" y="305.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="373.38" y="216.49" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
    </route>
    <route id="182" town="town03" length="102.6">
        <waypoint x="37.95" y="457.22" z="0.00" pitch="0.0" roll="0.0" yaw="-40.4"/>
        <waypoint x="74.08" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="136.31" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="183" town="town03" length="123.2">
        <waypoint x="1.60" y="367.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="10.74" y="428.91" z="0.00" pitch="0.0" roll="0.0" yaw="-67.5"/>
        <waypoint x="56.50" y="471.50" z="0.00" pitch="0.0" roll="0.0" yaw="-22.5"/>
    </route>
    <route id="184" town="town03" length="126.9">
        <waypoint x="388.40" y="329.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="266.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="371.08" y="206.17" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
    </route>
    <route id="185" town="town03" length="126.1">
        <waypoint x="478.40" y="343.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="280.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="186" town="town03" length="107.7">
        <waypoint x="127.53" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.68" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="19.84" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="187" town="town03" length="109.6">
        <waypoint x="49.61" y="15.15" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
        <waypoint x="12.85" y="54.36" z="0.00" pitch="0.0" roll="0.0" yaw="-112.5"/>
        <waypoint x="4.80" y="107.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="188" town="town03" length="133.2">
        <waypoint x="206.81" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="140.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.32" y="3.38" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
    </route>
    <route id="189" town="town03" length="80.3">
        <waypoint x="88.40" y="113.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="71.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="26.43" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="190" town="town03" length="130.0">
        <waypoint x="232.00" y="31.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="170.21" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="125.02" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="191" town="town03" length="125.5">
        <waypoint x="35.68" y="24.71" z="0.00" pitch="0.0" roll="0.0" yaw="-139.6"/>
        <waypoint x="6.49" y="74.08" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="4.80" y="140.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="192" town="town03" length="79.0">
        <waypoint x="461.60" y="33.22" z="0.00" pitch="0.0" roll="0.0" yaw="-49.5"/>
        <waypoint x="481.60" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="193" town="town03" length="135.7">
        <waypoint x="88.40" y="298.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="107.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="169.09" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="194" town="town03" length="95.7">
        <waypoint x="484.80" y="210.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="259.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="305.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="195" town="town03" length="80.1">
        <waypoint x="456.10" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="391.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="266.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="196" town="town03" length="134.4">
        <waypoint x="276.77" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="343.96" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="411.15" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="197" town="town03" length="121.4">
        <waypoint x="238.40" y="190.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="149.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="262.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="198" town="town03" length="101.4">
        <waypoint x="88.40" y="154.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="71.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="46.88" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="199" town="town03" length="82.1">
        <waypoint x="455.87" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="414.83" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="373.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="200" town="town03" length="67.3">
        <waypoint x="360.32" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="426.26" y="466.90" z="0.00" pitch="0.0" roll="0.0" yaw="22.5"/>
    </route>
    <route id="201" town="town03" length="115.2">
        <waypoint x="478.40" y="126.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.48" y="68.57" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="443.28" y="19.62" z="0.00" pitch="0.0" roll="0.0" yaw="139.5"/>
    </route>
    <route id="202" town="town03" length="146.3">
        <waypoint x="331.51" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="238.40" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="331.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="203" town="town03" length="125.1">
        <waypoint x="421.43" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="372.71" y="214.63" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
        <waypoint x="393.10" y="157.96" z="0.00" pitch="0.0" roll="0.0" yaw="54.2"/>
    </route>
    <route id="204" town="town03" length="140.9">
        <waypoint x="241.60" y="24.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="74.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="164.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="205" town="town03" length="146.4">
        <waypoint x="235.20" y="177.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="32.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="206" town="town03" length="130.2">
        <waypoint x="91.60" y="132.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="197.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="207" town="town03" length="106.2">
        <waypoint x="88.40" y="180.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="126.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="208" town="town03" length="132.1">
        <waypoint x="431.65" y="15.93" z="0.00" pitch="0.0" roll="0.0" yaw="148.5"/>
        <waypoint x="367.70" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="301.65" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="209" town="town03" length="89.1">
        <waypoint x="391.60" y="429.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="372.30" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="349.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="210" town="town03" length="77.1">
        <waypoint x="185.53" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="262.60" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="211" town="town03" length="88.3">
        <waypoint x="88.40" y="162.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="117.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="212" town="town03" length="101.6">
        <waypoint x="69.82" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="287.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="213" town="town03" length="133.5">
        <waypoint x="209.73" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="215.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="241.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="63.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="214" town="town03" length="91.1">
        <waypoint x="406.01" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="259.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="215" town="town03" length="72.9">
        <waypoint x="27.02" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="191.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="216" town="town03" length="84.8">
        <waypoint x="232.00" y="121.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="173.68" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="217" town="town03" length="101.1">
        <waypoint x="210.27" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="260.58" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="311.12" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="218" town="town03" length="140.5">
        <waypoint x="244.80" y="180.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="267.61" y="222.62" z="0.00" pitch="0.0" roll="0.0" yaw="-57.8"/>
        <waypoint x="222.62" y="267.61" z="0.00" pitch="0.0" roll="0.0" yaw="147.8"/>
    </route>
    <route id="219" town="town03" length="78.5">
        <waypoint x="488.00" y="209.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="288.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="220" town="town03" length="140.3">
        <waypoint x="305.83" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="262.60" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="172.15" y="386.82" z="0.00" pitch="0.0" roll="0.0" yaw="-144.2"/>
    </route>
    <route id="221" town="town03" length="131.5">
        <waypoint x="235.20" y="66.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="158.77" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="222" town="town03" length="140.1">
        <waypoint x="269.43" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="264.60" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="238.40" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="412.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="366.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="223" town="town03" length="109.8">
        <waypoint x="189.69" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.54" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="91.60" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="224" town="town03" length="118.6">
        <waypoint x="481.60" y="343.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="406.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="225" town="town03" length="119.3">
        <waypoint x="127.14" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="172.87" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="235.20" y="460.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="226" town="town03" length="132.0">
        <waypoint x="388.40" y="270.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="371.44" y="208.07" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
        <waypoint x="398.46" y="150.11" z="0.00" pitch="0.0" roll="0.0" yaw="62.2"/>
    </route>
    <route id="227" town="town03" length="120.0">
        <waypoint x="434.39" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="408.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="388.40" y="371.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="313.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="228" town="town03" length="117.7">
        <waypoint x="388.40" y="432.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="373.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="314.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="229" town="town03" length="116.8">
        <waypoint x="235.20" y="326.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="285.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="212.39" y="222.62" z="0.00" pitch="0.0" roll="0.0" yaw="57.8"/>
    </route>
    <route id="230" town="town03" length="113.0">
        <waypoint x="26.52" y="460.09" z="0.00" pitch="0.0" roll="0.0" yaw="139.5"/>
        <waypoint x="-1.87" y="412.23" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
        <waypoint x="-4.80" y="355.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="231" town="town03" length="117.6">
        <waypoint x="268.97" y="488.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="210.42" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.63" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="232" town="town03" length="97.9">
        <waypoint x="24.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="71.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="91.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="123.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="233" town="town03" length="147.2">
        <waypoint x="66.71" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="336.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="234" town="town03" length="124.8">
        <waypoint x="410.40" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="169.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="235" town="town03" length="54.5">
        <waypoint x="248.00" y="62.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="116.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="236" town="town03" length="117.0">
        <waypoint x="478.40" y="147.95" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="478.40" y="105.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="457.87" y="33.77" z="0.00" pitch="0.0" roll="0.0" yaw="130.5"/>
    </route>
    <route id="237" town="town03" length="91.9">
        <waypoint x="158.49" y="396.66" z="0.00" pitch="0.0" roll="0.0" yaw="-144.3"/>
        <waypoint x="115.84" y="407.38" z="0.00" pitch="0.0" roll="0.0" yaw="169.1"/>
        <waypoint x="73.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="238" town="town03" length="94.8">
        <waypoint x="415.30" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="372.71" y="214.63" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
        <waypoint x="379.14" y="177.61" z="0.00" pitch="0.0" roll="0.0" yaw="62.2"/>
    </route>
    <route id="239" town="town03" length="117.8">
        <waypoint x="171.29" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="217.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="288.55" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="240" town="town03" length="90.5">
        <waypoint x="91.60" y="186.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="276.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="241" town="town03" length="78.6">
        <waypoint x="21.52" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="88.40" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="242" town="town03" length="53.2">
        <waypoint x="241.60" y="358.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="364.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="216.11" y="376.81" z="0.00" pitch="0.0" roll="0.0" yaw="152.2"/>
        <waypoint x="210.36" y="375.15" z="0.00" pitch="0.0" roll="0.0" yaw="169.1"/>
    </route>
    <route id="243" town="town03" length="71.5">
        <waypoint x="405.72" y="130.89" z="0.00" pitch="0.0" roll="0.0" yaw="79.1"/>
        <waypoint x="401.30" y="110.29" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
        <waypoint x="413.15" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="423.06" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="244" town="town03" length="135.4">
        <waypoint x="4.80" y="127.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="194.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="245" town="town03" length="123.3">
        <waypoint x="4.80" y="276.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="324.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="19.84" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="246" town="town03" length="104.2">
        <waypoint x="335.15" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="372.30" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.40" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="420.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="247" town="town03" length="85.0">
        <waypoint x="91.60" y="21.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="63.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="248" town="town03" length="101.3">
        <waypoint x="147.45" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="105.70" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="48.91" y="471.83" z="0.00" pitch="0.0" roll="0.0" yaw="157.5"/>
    </route>
    <route id="249" town="town03" length="92.9">
        <waypoint x="50.33" y="465.29" z="0.00" pitch="0.0" roll="0.0" yaw="-31.5"/>
        <waypoint x="74.08" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="-13.5"/>
        <waypoint x="141.51" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="250" town="town03" length="85.9">
        <waypoint x="20.43" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="63.08" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="105.70" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="251" town="town03" length="112.7">
        <waypoint x="132.90" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="174.15" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="215.40" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="235.20" y="74.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="252" town="town03" length="86.3">
        <waypoint x="158.29" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.70" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="88.40" y="460.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="253" town="town03" length="140.0">
        <waypoint x="392.85" y="163.77" z="0.00" pitch="0.0" roll="0.0" yaw="-125.7"/>
        <waypoint x="376.01" y="214.60" z="0.00" pitch="0.0" roll="0.0" yaw="-62.2"/>
        <waypoint x="391.60" y="295.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="254" town="town03" length="142.1">
        <waypoint x="388.40" y="355.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="284.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="373.38" y="216.49" z="0.00" pitch="0.0" roll="0.0" yaw="117.8"/>
    </route>
    <route id="255" town="town03" length="144.7">
        <waypoint x="91.60" y="125.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="197.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="269.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="256" town="town03" length="112.1">
        <waypoint x="461.36" y="451.99" z="0.00" pitch="0.0" roll="0.0" yaw="-130.5"/>
        <waypoint x="414.59" y="481.31" z="0.00" pitch="0.0" roll="0.0" yaw="-166.5"/>
        <waypoint x="358.70" y="484.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="257" town="town03" length="74.7">
        <waypoint x="391.60" y="411.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="405.92" y="473.51" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
    </route>
    <route id="258" town="town03" length="108.4">
        <waypoint x="488.00" y="210.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="264.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.80" y="318.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="259" town="town03" length="103.7">
        <waypoint x="235.20" y="177.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="122.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="74.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="260" town="town03" length="147.0">
        <waypoint x="391.60" y="309.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="391.60" y="371.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="371.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="322.03" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="261" town="town03" length="142.1">
        <waypoint x="244.80" y="413.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="248.00" y="458.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="264.60" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="331.38" y="475.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="262" town="town03" length="97.6">
        <waypoint x="388.40" y="31.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="372.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="314.53" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="263" town="town03" length="135.0">
        <waypoint x="414.50" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="407.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="372.71" y="214.63" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
        <waypoint x="401.84" y="143.67" z="0.00" pitch="0.0" roll="0.0" yaw="62.2"/>
    </route>
    <route id="264" town="town03" length="140.0">
        <waypoint x="412.92" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.92" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="272.93" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="265" town="town03" length="126.9">
        <waypoint x="281.04" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.67" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="372.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="391.60" y="19.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="266" town="town03" length="81.6">
        <waypoint x="155.22" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="114.75" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="74.30" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="267" town="town03" length="129.5">
        <waypoint x="275.29" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="323.55" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="371.80" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="391.60" y="406.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="268" town="town03" length="144.6">
        <waypoint x="244.80" y="113.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="244.80" y="172.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="266.53" y="220.90" z="0.00" pitch="0.0" roll="0.0" yaw="-57.8"/>
        <waypoint x="285.02" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="269" town="town03" length="130.5">
        <waypoint x="286.69" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="362.83" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="372.71" y="214.63" z="0.00" pitch="0.0" roll="0.0" yaw="100.9"/>
        <waypoint x="372.31" y="192.45" z="0.00" pitch="0.0" roll="0.0" yaw="79.1"/>
    </route>
    <route id="270" town="town03" length="141.9">
        <waypoint x="11.18" y="436.16" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
        <waypoint x="-1.60" y="368.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="298.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="271" town="town03" length="108.3">
        <waypoint x="465.88" y="440.95" z="0.00" pitch="0.0" roll="0.0" yaw="-121.5"/>
        <waypoint x="426.27" y="473.83" z="0.00" pitch="0.0" roll="0.0" yaw="-157.5"/>
        <waypoint x="374.30" y="481.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="272" town="town03" length="74.7">
        <waypoint x="339.93" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="414.66" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="273" town="town03" length="112.5">
        <waypoint x="88.40" y="48.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="107.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="156.25" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="274" town="town03" length="97.6">
        <waypoint x="464.16" y="36.24" z="0.00" pitch="0.0" roll="0.0" yaw="-58.5"/>
        <waypoint x="479.57" y="71.88" z="0.00" pitch="0.0" roll="0.0" yaw="-76.5"/>
        <waypoint x="458.16" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="439.06" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="275" town="town03" length="52.3">
        <waypoint x="209.26" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="261.29" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="276" town="town03" length="66.4">
        <waypoint x="388.40" y="53.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="21.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="372.30" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="367.02" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="277" town="town03" length="62.1">
        <waypoint x="232.00" y="415.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.20" y="353.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="278" town="town03" length="110.0">
        <waypoint x="4.80" y="290.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="331.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="19.84" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="279" town="town03" length="124.9">
        <waypoint x="24.15" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="74.30" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="148.43" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="280" town="town03" length="100.3">
        <waypoint x="48.72" y="15.70" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
        <waypoint x="6.95" y="72.14" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="19.84" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="281" town="town03" length="96.3">
        <waypoint x="235.20" y="161.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="232.00" y="107.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.40" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="202.42" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="282" town="town03" length="113.2">
        <waypoint x="335.53" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="291.98" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="259.10" y="266.53" z="0.00" pitch="0.0" roll="0.0" yaw="-147.8"/>
        <waypoint x="244.80" y="285.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="283" town="town03" length="110.4">
        <waypoint x="481.60" y="309.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="458.16" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="448.40" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="284" town="town03" length="57.1">
        <waypoint x="62.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="72.30" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="88.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="88.40" y="197.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="285" town="town03" length="86.6">
        <waypoint x="423.64" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.16" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="479.57" y="408.12" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="475.90" y="421.27" z="0.00" pitch="0.0" roll="0.0" yaw="-112.5"/>
    </route>
    <route id="286" town="town03" length="135.4">
        <waypoint x="475.20" y="209.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="141.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="473.51" y="74.08" z="0.00" pitch="0.0" roll="0.0" yaw="103.5"/>
    </route>
    <route id="287" town="town03" length="83.3">
        <waypoint x="-8.00" y="271.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-8.00" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="187.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="288" town="town03" length="100.2">
        <waypoint x="241.60" y="23.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="241.60" y="72.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="215.40" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="204.01" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="289" town="town03" length="122.9">
        <waypoint x="417.21" y="474.09" z="0.00" pitch="0.0" roll="0.0" yaw="13.5"/>
        <waypoint x="465.81" y="434.95" z="0.00" pitch="0.0" roll="0.0" yaw="58.5"/>
        <waypoint x="478.40" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="290" town="town03" length="114.5">
        <waypoint x="425.41" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="408.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="388.40" y="371.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.40" y="309.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="291" town="town03" length="138.0">
        <waypoint x="64.18" y="481.01" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="10.15" y="440.61" z="0.00" pitch="0.0" roll="0.0" yaw="121.5"/>
        <waypoint x="-4.80" y="374.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="292" town="town03" length="68.3">
        <waypoint x="91.60" y="434.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="458.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="71.88" y="479.57" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
        <waypoint x="65.91" y="478.14" z="0.00" pitch="0.0" roll="0.0" yaw="166.5"/>
    </route>
    <route id="293" town="town03" length="115.4">
        <waypoint x="4.80" y="323.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="372.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="21.84" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="59.04" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="294" town="town03" length="138.8">
        <waypoint x="449.63" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="481.60" y="261.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="306.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="481.60" y="351.08" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="295" town="town03" length="76.6">
        <waypoint x="34.85" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="108.52" y="400.37" z="0.00" pitch="0.0" roll="0.0" yaw="-27.8"/>
    </route>
    <route id="296" town="town03" length="91.8">
        <waypoint x="91.60" y="313.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.60" y="371.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="73.80" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="297" town="town03" length="139.8">
        <waypoint x="455.85" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="406.20" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="316.06" y="391.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="298" town="town03" length="88.3">
        <waypoint x="413.84" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="458.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="475.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="475.20" y="202.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="299" town="town03" length="91.1">
        <waypoint x="238.40" y="460.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.40" y="407.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="262.60" y="388.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
</routes>
