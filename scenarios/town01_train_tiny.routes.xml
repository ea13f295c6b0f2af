<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town01" length="70.3">
        <waypoint x="208.40" y="166.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="191.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="189.81" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="1" town="town01" length="68.9">
        <waypoint x="260.76" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="2" town="town01" length="122.1">
        <waypoint x="398.40" y="152.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="90.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="29.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="3" town="town01" length="89.9">
        <waypoint x="40.43" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="130.33" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="4" town="town01" length="57.2">
        <waypoint x="398.40" y="132.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="74.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="5" town="town01" length="75.9">
        <waypoint x="143.76" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="208.40" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="6" town="town01" length="107.6">
        <waypoint x="101.60" y="227.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="83.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="7" town="town01" length="66.9">
        <waypoint x="159.32" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="8" town="town01" length="90.0">
        <waypoint x="142.95" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="187.96" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="232.97" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="9" town="town01" length="131.3">
        <waypoint x="290.19" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="81.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="10" town="town01" length="80.5">
        <waypoint x="162.87" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="122.60" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="82.34" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="11" town="town01" length="111.6">
        <waypoint x="398.40" y="154.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="43.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="12" town="town01" length="104.2">
        <waypoint x="211.60" y="149.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="270.71" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="13" town="town01" length="88.1">
        <waypoint x="1.60" y="48.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="32.87" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="14" town="town01" length="96.3">
        <waypoint x="81.51" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="15" town="town01" length="100.8">
        <waypoint x="234.04" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="16" town="town01" length="105.8">
        <waypoint x="265.09" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="167.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="17" town="town01" length="71.4">
        <waypoint x="211.60" y="148.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="236.43" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="18" town="town01" length="102.5">
        <waypoint x="47.08" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="53.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="19" town="town01" length="133.9">
        <waypoint x="101.60" y="223.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="61.38" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="20" town="town01" length="88.8">
        <waypoint x="74.47" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="250.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="21" town="town01" length="107.8">
        <waypoint x="13.52" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="67.41" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="121.31" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="22" town="town01" length="87.5">
        <waypoint x="318.40" y="272.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="336.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="23" town="town01" length="95.0">
        <waypoint x="367.48" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="272.47" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="24" town="town01" length="127.3">
        <waypoint x="68.38" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="297.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="25" town="town01" length="59.6">
        <waypoint x="181.43" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="241.07" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="26" town="town01" length="122.6">
        <waypoint x="-1.60" y="157.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="34.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="27" town="town01" length="80.7">
        <waypoint x="375.42" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="294.69" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="28" town="town01" length="132.7">
        <waypoint x="98.40" y="255.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="178.65" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="29" town="town01" length="126.9">
        <waypoint x="401.60" y="130.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="257.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="30" town="town01" length="89.1">
        <waypoint x="43.86" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="63.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="31" town="town01" length="72.0">
        <waypoint x="1.60" y="137.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="16.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="32" town="town01" length="119.8">
        <waypoint x="134.98" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="75.07" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="15.16" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="33" town="town01" length="147.9">
        <waypoint x="321.60" y="288.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="388.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="272.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="34" town="town01" length="79.5">
        <waypoint x="71.68" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.16" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="35" town="town01" length="88.8">
        <waypoint x="321.60" y="278.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="373.61" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="36" town="town01" length="103.0">
        <waypoint x="127.04" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="82.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="37" town="town01" length="133.1">
        <waypoint x="64.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="259.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="38" town="town01" length="84.2">
        <waypoint x="383.69" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="227.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="39" town="town01" length="121.9">
        <waypoint x="1.60" y="145.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="267.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="40" town="town01" length="93.4">
        <waypoint x="211.60" y="169.44" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="279.42" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="41" town="town01" length="125.3">
        <waypoint x="98.40" y="41.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="185.12" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="42" town="town01" length="95.0">
        <waypoint x="132.61" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="37.62" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="43" town="town01" length="81.1">
        <waypoint x="370.97" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="141.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="44" town="town01" length="139.8">
        <waypoint x="36.38" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="176.19" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="45" town="town01" length="68.3">
        <waypoint x="346.50" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="46" town="town01" length="66.9">
        <waypoint x="138.76" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="71.83" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="47" town="town01" length="88.7">
        <waypoint x="-1.60" y="182.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="138.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="48" town="town01" length="108.7">
        <waypoint x="117.46" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.83" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="49" town="town01" length="116.4">
        <waypoint x="125.81" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="184.03" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="242.24" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="50" town="town01" length="115.0">
        <waypoint x="-1.60" y="300.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="259.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="16.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="51" town="town01" length="126.4">
        <waypoint x="65.61" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="261.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="221.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="52" town="town01" length="115.9">
        <waypoint x="220.35" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="278.27" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="53" town="town01" length="99.6">
        <waypoint x="318.40" y="247.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="261.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="54" town="town01" length="83.5">
        <waypoint x="101.60" y="36.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="116.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="55" town="town01" length="128.6">
        <waypoint x="288.22" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="352.51" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="298.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="56" town="town01" length="97.4">
        <waypoint x="401.60" y="81.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="130.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="178.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="57" town="town01" length="69.0">
        <waypoint x="98.40" y="40.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="129.98" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="58" town="town01" length="146.9">
        <waypoint x="71.12" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="144.56" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="218.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="59" town="town01" length="59.5">
        <waypoint x="283.21" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="290.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="60" town="town01" length="86.8">
        <waypoint x="401.60" y="169.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="256.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="61" town="town01" length="52.9">
        <waypoint x="63.77" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="218.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="62" town="town01" length="101.6">
        <waypoint x="82.24" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="89.25" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="63" town="town01" length="118.7">
        <waypoint x="380.90" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="260.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="64" town="town01" length="104.5">
        <waypoint x="98.40" y="227.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="16.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="65" town="town01" length="81.7">
        <waypoint x="401.60" y="87.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="128.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="169.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="66" town="town01" length="81.4">
        <waypoint x="208.40" y="150.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="228.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="252.19" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="67" town="town01" length="93.8">
        <waypoint x="52.15" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="145.99" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="68" town="town01" length="84.1">
        <waypoint x="25.61" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="69" town="town01" length="73.6">
        <waypoint x="138.25" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="64.66" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="70" town="town01" length="82.4">
        <waypoint x="63.86" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="83.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="146.28" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="71" town="town01" length="104.7">
        <waypoint x="321.60" y="22.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.49" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="72" town="town01" length="109.3">
        <waypoint x="321.60" y="47.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="271.83" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="73" town="town01" length="81.5">
        <waypoint x="164.38" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="208.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="157.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="74" town="town01" length="85.0">
        <waypoint x="1.60" y="144.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="229.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="75" town="town01" length="118.3">
        <waypoint x="30.71" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="54.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="76" town="town01" length="107.0">
        <waypoint x="1.60" y="54.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="161.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="77" town="town01" length="95.8">
        <waypoint x="373.74" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="48.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="78" town="town01" length="59.5">
        <waypoint x="401.60" y="66.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="79" town="town01" length="100.7">
        <waypoint x="125.47" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="175.83" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="80" town="town01" length="115.1">
        <waypoint x="401.60" y="58.21" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="173.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="81" town="town01" length="101.4">
        <waypoint x="357.04" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="254.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="82" town="town01" length="145.0">
        <waypoint x="380.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="35.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="383.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="83" town="town01" length="122.3">
        <waypoint x="302.14" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="240.97" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="179.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="84" town="town01" length="98.3">
        <waypoint x="152.55" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="208.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="152.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="85" town="town01" length="69.2">
        <waypoint x="131.39" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="62.17" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="86" town="town01" length="146.6">
        <waypoint x="321.60" y="279.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="385.45" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="282.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="87" town="town01" length="139.1">
        <waypoint x="50.77" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="291.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="88" town="town01" length="97.2">
        <waypoint x="19.03" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="67.62" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="116.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="89" town="town01" length="102.7">
        <waypoint x="1.60" y="40.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="39.59" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="90" town="town01" length="103.1">
        <waypoint x="98.40" y="268.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="135.74" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="91" town="town01" length="111.8">
        <waypoint x="128.00" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="72.10" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="16.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="92" town="town01" length="57.2">
        <waypoint x="318.40" y="31.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="287.84" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="93" town="town01" length="110.1">
        <waypoint x="296.61" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="241.54" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.48" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="94" town="town01" length="103.1">
        <waypoint x="226.54" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="95" town="town01" length="81.3">
        <waypoint x="98.40" y="34.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="46.61" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="96" town="town01" length="106.8">
        <waypoint x="288.88" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="235.50" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="182.12" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="97" town="town01" length="123.4">
        <waypoint x="208.40" y="156.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="191.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="126.89" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="98" town="town01" length="63.3">
        <waypoint x="-1.60" y="157.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="99" town="town01" length="117.8">
        <waypoint x="101.60" y="216.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="259.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="83.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="100" town="town01" length="94.2">
        <waypoint x="74.08" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="88.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="101" town="town01" length="75.8">
        <waypoint x="234.92" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="211.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="167.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="102" town="town01" length="70.9">
        <waypoint x="398.40" y="160.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="89.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="103" town="town01" length="87.0">
        <waypoint x="321.60" y="282.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="338.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="376.44" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="104" town="town01" length="56.5">
        <waypoint x="284.48" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="340.95" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="105" town="town01" length="78.7">
        <waypoint x="318.40" y="30.56" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="369.48" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="106" town="town01" length="75.0">
        <waypoint x="68.57" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="143.62" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="107" town="town01" length="87.7">
        <waypoint x="48.79" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="66.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="108" town="town01" length="90.4">
        <waypoint x="362.15" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="271.71" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="109" town="town01" length="116.2">
        <waypoint x="-1.60" y="272.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="155.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="110" town="town01" length="119.8">
        <waypoint x="236.39" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="176.47" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="116.55" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="111" town="town01" length="108.9">
        <waypoint x="73.93" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="128.38" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="182.84" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="112" town="town01" length="108.4">
        <waypoint x="271.61" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="43.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="113" town="town01" length="143.4">
        <waypoint x="401.60" y="83.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="132.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="381.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="372.03" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="114" town="town01" length="97.6">
        <waypoint x="133.03" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.83" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="230.62" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="115" town="town01" length="86.6">
        <waypoint x="270.89" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="275.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="116" town="town01" length="83.9">
        <waypoint x="101.60" y="42.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="122.81" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="117" town="town01" length="103.5">
        <waypoint x="381.89" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="278.44" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="118" town="town01" length="116.8">
        <waypoint x="211.60" y="152.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="285.66" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="119" town="town01" length="77.3">
        <waypoint x="101.60" y="53.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="127.49" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="120" town="town01" length="96.4">
        <waypoint x="365.18" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="268.73" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="121" town="town01" length="95.3">
        <waypoint x="-1.60" y="235.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="140.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="122" town="town01" length="55.3">
        <waypoint x="139.14" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="123" town="town01" length="66.0">
        <waypoint x="72.94" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="98.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="274.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="124" town="town01" length="85.4">
        <waypoint x="250.83" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="293.51" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="125" town="town01" length="64.9">
        <waypoint x="344.58" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="278.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="126" town="town01" length="109.0">
        <waypoint x="348.57" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="294.08" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="239.59" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="127" town="town01" length="120.6">
        <waypoint x="76.37" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="258.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="298.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="128" town="town01" length="73.7">
        <waypoint x="398.40" y="167.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="129" town="town01" length="120.5">
        <waypoint x="1.60" y="163.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="223.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="284.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="130" town="town01" length="109.6">
        <waypoint x="1.60" y="76.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="82.95" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="131" town="town01" length="109.5">
        <waypoint x="-1.60" y="287.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="232.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="178.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="132" town="town01" length="93.8">
        <waypoint x="132.44" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="179.32" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="133" town="town01" length="116.0">
        <waypoint x="1.60" y="40.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="52.78" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="134" town="town01" length="73.1">
        <waypoint x="354.62" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="281.50" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="135" town="town01" length="91.9">
        <waypoint x="139.72" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="116.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="47.78" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="136" town="town01" length="94.3">
        <waypoint x="1.60" y="77.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="172.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="137" town="town01" length="111.1">
        <waypoint x="225.05" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="280.63" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="138" town="town01" length="83.4">
        <waypoint x="357.06" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="62.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="139" town="town01" length="109.4">
        <waypoint x="321.60" y="220.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="261.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="336.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="140" town="town01" length="128.2">
        <waypoint x="101.60" y="266.58" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="23.85" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="141" town="town01" length="83.9">
        <waypoint x="398.40" y="177.73" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="135.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="142" town="town01" length="72.8">
        <waypoint x="153.41" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="226.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="143" town="town01" length="103.3">
        <waypoint x="232.88" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="284.54" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="144" town="town01" length="108.1">
        <waypoint x="1.60" y="18.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="72.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="145" town="town01" length="109.4">
        <waypoint x="355.64" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="38.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="146" town="town01" length="62.6">
        <waypoint x="101.60" y="64.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="123.47" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="147" town="town01" length="129.7">
        <waypoint x="353.83" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="284.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="148" town="town01" length="60.2">
        <waypoint x="352.92" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="180.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="149" town="town01" length="105.8">
        <waypoint x="-1.60" y="289.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="236.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="150" town="town01" length="81.6">
        <waypoint x="71.91" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="151" town="town01" length="84.8">
        <waypoint x="-1.60" y="178.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="136.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="152" town="town01" length="89.9">
        <waypoint x="26.28" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="71.24" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="116.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="153" town="town01" length="102.0">
        <waypoint x="295.81" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="244.81" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="193.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="154" town="town01" length="126.4">
        <waypoint x="345.58" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="273.37" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="155" town="town01" length="112.4">
        <waypoint x="156.96" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="262.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="156" town="town01" length="93.6">
        <waypoint x="177.38" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="130.59" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="157" town="town01" length="85.6">
        <waypoint x="148.26" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="116.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="62.63" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="158" town="town01" length="97.3">
        <waypoint x="318.40" y="87.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="303.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="159" town="town01" length="56.4">
        <waypoint x="353.23" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="160" town="town01" length="90.4">
        <waypoint x="350.34" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="152.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="161" town="town01" length="134.0">
        <waypoint x="283.04" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="162" town="town01" length="111.3">
        <waypoint x="101.60" y="294.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="192.72" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="163" town="town01" length="71.0">
        <waypoint x="61.30" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="164" town="town01" length="69.1">
        <waypoint x="-1.60" y="155.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="24.68" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="165" town="town01" length="107.2">
        <waypoint x="101.60" y="51.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="155.33" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="166" town="town01" length="107.5">
        <waypoint x="98.40" y="292.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="116.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="167" town="town01" length="107.8">
        <waypoint x="228.41" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="282.30" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="168" town="town01" length="61.7">
        <waypoint x="176.09" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="211.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="139.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="169" town="town01" length="117.1">
        <waypoint x="189.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="131.23" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="72.65" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="170" town="town01" length="113.5">
        <waypoint x="198.71" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="158.46" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="171" town="town01" length="102.0">
        <waypoint x="252.57" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="35.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="172" town="town01" length="115.6">
        <waypoint x="125.34" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="183.14" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="240.95" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="173" town="town01" length="97.5">
        <waypoint x="351.67" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="250.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="174" town="town01" length="120.5">
        <waypoint x="101.60" y="244.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.41" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="175" town="town01" length="99.2">
        <waypoint x="1.60" y="20.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="16.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="176" town="town01" length="81.8">
        <waypoint x="318.40" y="51.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="282.86" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="177" town="town01" length="119.4">
        <waypoint x="1.60" y="156.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="275.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="178" town="town01" length="110.8">
        <waypoint x="184.07" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="128.65" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="73.23" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="179" town="town01" length="101.9">
        <waypoint x="351.78" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="49.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="180" town="town01" length="68.8">
        <waypoint x="211.60" y="146.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="193.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="181" town="town01" length="94.6">
        <waypoint x="69.05" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="83.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="182" town="town01" length="128.5">
        <waypoint x="1.60" y="154.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="218.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="282.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="183" town="town01" length="96.2">
        <waypoint x="240.00" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="288.10" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="184" town="town01" length="83.3">
        <waypoint x="-1.60" y="238.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="155.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="185" town="town01" length="123.9">
        <waypoint x="60.47" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="122.43" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="184.39" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="186" town="town01" length="126.5">
        <waypoint x="59.10" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="273.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="187" town="town01" length="85.2">
        <waypoint x="250.97" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="293.58" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="188" town="town01" length="93.5">
        <waypoint x="177.27" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="130.53" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="189" town="town01" length="129.5">
        <waypoint x="365.59" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="234.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="190" town="town01" length="133.5">
        <waypoint x="34.60" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="269.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="191" town="town01" length="59.8">
        <waypoint x="180.67" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="240.49" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="192" town="town01" length="76.3">
        <waypoint x="258.56" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="193" town="town01" length="78.3">
        <waypoint x="142.19" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="242.65" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="194" town="town01" length="129.2">
        <waypoint x="376.58" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="262.67" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="307.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="195" town="town01" length="114.9">
        <waypoint x="297.49" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="196" town="town01" length="78.0">
        <waypoint x="98.40" y="24.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="155.22" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="197" town="town01" length="78.2">
        <waypoint x="318.40" y="242.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="357.54" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="198" town="town01" length="73.9">
        <waypoint x="1.60" y="167.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="241.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="199" town="town01" length="113.9">
        <waypoint x="101.60" y="36.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="58.03" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="200" town="town01" length="114.6">
        <waypoint x="246.65" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="189.38" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="132.10" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="201" town="town01" length="108.4">
        <waypoint x="139.71" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="211.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="149.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="202" town="town01" length="118.6">
        <waypoint x="98.40" y="51.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="26.17" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="203" town="town01" length="118.6">
        <waypoint x="401.60" y="299.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="362.06" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="302.78" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="204" town="town01" length="94.9">
        <waypoint x="318.40" y="280.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="336.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="205" town="town01" length="94.3">
        <waypoint x="98.40" y="270.64" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="81.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="69.85" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="206" town="town01" length="130.3">
        <waypoint x="98.40" y="34.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="197.14" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="207" town="town01" length="74.4">
        <waypoint x="363.05" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="288.63" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="208" town="town01" length="107.1">
        <waypoint x="208.40" y="177.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="191.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="163.63" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="209" town="town01" length="114.8">
        <waypoint x="211.60" y="149.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="281.08" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="210" town="town01" length="85.5">
        <waypoint x="341.52" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="138.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="211" town="town01" length="86.0">
        <waypoint x="250.16" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="293.18" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="212" town="town01" length="102.6">
        <waypoint x="321.60" y="40.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="285.92" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="213" town="town01" length="138.4">
        <waypoint x="401.60" y="159.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="228.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="297.79" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="214" town="town01" length="76.8">
        <waypoint x="144.12" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="75.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="215" town="town01" length="93.1">
        <waypoint x="101.60" y="273.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.54" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="216" town="town01" length="105.4">
        <waypoint x="66.62" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="69.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="217" town="town01" length="90.1">
        <waypoint x="244.75" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="321.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="218" town="town01" length="72.5">
        <waypoint x="398.40" y="172.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="383.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="219" town="town01" length="84.1">
        <waypoint x="252.11" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="294.15" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="220" town="town01" length="75.5">
        <waypoint x="133.17" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="48.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="221" town="town01" length="104.0">
        <waypoint x="101.60" y="66.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="166.88" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="222" town="town01" length="137.7">
        <waypoint x="401.60" y="141.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="279.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="223" town="town01" length="110.4">
        <waypoint x="318.40" y="223.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="226.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="224" town="town01" length="144.2">
        <waypoint x="23.76" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="40.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="11.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="225" town="town01" length="78.4">
        <waypoint x="401.60" y="137.81" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="216.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="226" town="town01" length="96.0">
        <waypoint x="345.41" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="152.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="227" town="town01" length="100.4">
        <waypoint x="184.18" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.99" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="228" town="town01" length="143.2">
        <waypoint x="266.47" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="303.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="229" town="town01" length="104.8">
        <waypoint x="398.40" y="159.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="54.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="230" town="town01" length="127.3">
        <waypoint x="1.60" y="144.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="271.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="231" town="town01" length="62.5">
        <waypoint x="401.60" y="81.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="381.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="365.10" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="232" town="town01" length="72.9">
        <waypoint x="51.58" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="124.53" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="233" town="town01" length="94.0">
        <waypoint x="401.60" y="68.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="162.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="234" town="town01" length="88.7">
        <waypoint x="172.47" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="128.14" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="83.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="235" town="town01" length="126.8">
        <waypoint x="98.40" y="90.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="138.17" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="236" town="town01" length="118.3">
        <waypoint x="367.28" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="37.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="237" town="town01" length="79.4">
        <waypoint x="252.46" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="173.06" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="238" town="town01" length="91.7">
        <waypoint x="354.82" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="263.17" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="239" town="town01" length="109.1">
        <waypoint x="401.60" y="15.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="383.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="240" town="town01" length="109.1">
        <waypoint x="68.52" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="278.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="241" town="town01" length="74.5">
        <waypoint x="398.40" y="133.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="59.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="242" town="town01" length="102.1">
        <waypoint x="187.32" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="243" town="town01" length="98.4">
        <waypoint x="356.21" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="257.79" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="244" town="town01" length="106.9">
        <waypoint x="318.40" y="92.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="336.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="245" town="town01" length="103.2">
        <waypoint x="211.60" y="171.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="211.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="191.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.01" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="246" town="town01" length="52.1">
        <waypoint x="365.60" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="175.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="247" town="town01" length="69.5">
        <waypoint x="1.60" y="56.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="126.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="248" town="town01" length="94.3">
        <waypoint x="346.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="242.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="249" town="town01" length="96.7">
        <waypoint x="42.59" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="54.51" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="250" town="town01" length="102.6">
        <waypoint x="321.60" y="85.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="240.18" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="251" town="town01" length="78.5">
        <waypoint x="272.27" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="193.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="252" town="town01" length="87.1">
        <waypoint x="321.60" y="32.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="336.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="253" town="town01" length="101.0">
        <waypoint x="401.60" y="82.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="133.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="254" town="town01" length="74.8">
        <waypoint x="-1.60" y="136.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="61.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="255" town="town01" length="78.3">
        <waypoint x="398.40" y="225.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="147.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="256" town="town01" length="66.2">
        <waypoint x="365.29" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="299.07" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="257" town="town01" length="140.2">
        <waypoint x="98.40" y="43.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="197.68" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="258" town="town01" length="88.3">
        <waypoint x="101.60" y="284.97" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="45.32" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="259" town="town01" length="65.8">
        <waypoint x="40.33" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="173.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="260" town="town01" length="83.2">
        <waypoint x="208.40" y="176.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="228.58" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="261" town="town01" length="72.5">
        <waypoint x="376.30" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="303.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="262" town="town01" length="85.8">
        <waypoint x="270.75" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="227.84" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="184.92" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="263" town="town01" length="64.0">
        <waypoint x="1.60" y="166.63" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="230.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="264" town="town01" length="54.1">
        <waypoint x="344.11" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="290.01" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="265" town="town01" length="117.8">
        <waypoint x="262.02" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="226.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="144.27" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="266" town="town01" length="77.9">
        <waypoint x="383.53" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="20.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="267" town="town01" length="78.0">
        <waypoint x="321.60" y="259.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="301.39" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="268" town="town01" length="92.8">
        <waypoint x="321.60" y="241.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="301.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="303.80" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="269" town="town01" length="143.8">
        <waypoint x="381.24" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="276.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="383.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="270" town="town01" length="126.6">
        <waypoint x="401.60" y="79.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="381.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="302.91" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="271" town="town01" length="92.4">
        <waypoint x="137.17" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="116.20" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="44.73" y="321.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="272" town="town01" length="120.5">
        <waypoint x="401.60" y="128.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="248.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="273" town="town01" length="73.3">
        <waypoint x="318.40" y="57.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="297.94" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="274" town="town01" length="95.6">
        <waypoint x="-1.60" y="240.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="56.91" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="275" town="town01" length="144.4">
        <waypoint x="262.21" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="336.20" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="398.40" y="308.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="276" town="town01" length="91.8">
        <waypoint x="354.66" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="63.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="277" town="town01" length="97.2">
        <waypoint x="1.60" y="86.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="135.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="278" town="town01" length="131.7">
        <waypoint x="156.78" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="101.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="81.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="279" town="town01" length="78.4">
        <waypoint x="37.76" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="116.20" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="280" town="town01" length="77.7">
        <waypoint x="321.60" y="44.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="339.18" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="281" town="town01" length="93.8">
        <waypoint x="98.40" y="84.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="83.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="282" town="town01" length="84.2">
        <waypoint x="353.96" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="318.40" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="58.35" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="283" town="town01" length="111.9">
        <waypoint x="318.40" y="252.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="253.82" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="284" town="town01" length="84.5">
        <waypoint x="347.68" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="381.80" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="401.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="401.60" y="143.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="285" town="town01" length="84.2">
        <waypoint x="101.60" y="53.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="101.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="118.20" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="133.89" y="108.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="286" town="town01" length="98.9">
        <waypoint x="79.34" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="128.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="136.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="287" town="town01" length="97.4">
        <waypoint x="169.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="121.09" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="72.38" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="288" town="town01" length="94.4">
        <waypoint x="34.46" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.68" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="128.89" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="289" town="town01" length="114.4">
        <waypoint x="72.16" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="248.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="290" town="town01" length="111.6">
        <waypoint x="218.10" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="259.95" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="301.80" y="318.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="318.40" y="303.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="291" town="town01" length="81.6">
        <waypoint x="183.22" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.80" y="198.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="208.40" y="181.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="208.40" y="138.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="292" town="town01" length="106.3">
        <waypoint x="387.81" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="336.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="281.55" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="293" town="town01" length="144.0">
        <waypoint x="398.40" y="237.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="165.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="398.40" y="93.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="294" town="town01" length="92.2">
        <waypoint x="321.60" y="32.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="91.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="303.80" y="111.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="295" town="town01" length="99.5">
        <waypoint x="318.40" y="274.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="318.40" y="218.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="301.80" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="288.23" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="296" town="town01" length="92.1">
        <waypoint x="77.26" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="201.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="183.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="297" town="town01" length="118.1">
        <waypoint x="98.40" y="41.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="118.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="177.89" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="298" town="town01" length="142.5">
        <waypoint x="-1.60" y="25.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="44.96" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="116.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="299" town="town01" length="130.9">
        <waypoint x="398.40" y="42.38" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="388.00" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="338.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="321.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="321.60" y="19.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
</routes>
