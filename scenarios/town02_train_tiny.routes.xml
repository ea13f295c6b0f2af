<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town02" length="84.8">
        <waypoint x="78.40" y="113.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="71.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="28.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="1" town="town02" length="146.7">
        <waypoint x="216.98" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="2" town="town02" length="126.1">
        <waypoint x="78.40" y="190.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="106.54" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="3" town="town02" length="86.0">
        <waypoint x="-1.60" y="229.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="186.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="4" town="town02" length="146.9">
        <waypoint x="1.60" y="194.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="22.73" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="5" town="town02" length="87.3">
        <waypoint x="248.40" y="237.65" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="233.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="6" town="town02" length="135.4">
        <waypoint x="248.40" y="33.09" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="210.79" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="143.07" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="7" town="town02" length="146.7">
        <waypoint x="251.60" y="29.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="8" town="town02" length="72.0">
        <waypoint x="248.40" y="222.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="233.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="9" town="town02" length="84.2">
        <waypoint x="11.98" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="54.09" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="10" town="town02" length="83.7">
        <waypoint x="168.40" y="128.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="44.31" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="11" town="town02" length="130.7">
        <waypoint x="78.40" y="193.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="128.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="62.82" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="12" town="town02" length="86.1">
        <waypoint x="216.70" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="130.63" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="13" town="town02" length="60.8">
        <waypoint x="78.40" y="135.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="96.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="14" town="town02" length="93.1">
        <waypoint x="104.32" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="57.76" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="15" town="town02" length="80.9">
        <waypoint x="171.60" y="18.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="16" town="town02" length="133.6">
        <waypoint x="197.38" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="130.59" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="17" town="town02" length="118.5">
        <waypoint x="78.40" y="183.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="123.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="64.62" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="18" town="town02" length="135.5">
        <waypoint x="1.60" y="199.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="19" town="town02" length="69.5">
        <waypoint x="171.60" y="117.29" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="203.34" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="20" town="town02" length="81.4">
        <waypoint x="235.16" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="194.48" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="21" town="town02" length="122.6">
        <waypoint x="207.05" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="22" town="town02" length="132.3">
        <waypoint x="251.60" y="43.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="110.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="23" town="town02" length="146.4">
        <waypoint x="40.96" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="234.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="16.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="24" town="town02" length="125.6">
        <waypoint x="81.60" y="214.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="61.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="25" town="town02" length="66.7">
        <waypoint x="81.60" y="64.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="131.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="26" town="town02" length="133.6">
        <waypoint x="1.60" y="42.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="109.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="27" town="town02" length="128.4">
        <waypoint x="143.42" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="187.61" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="61.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="28" town="town02" length="66.1">
        <waypoint x="171.60" y="198.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="29" town="town02" length="92.0">
        <waypoint x="232.42" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.41" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="140.40" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="30" town="town02" length="53.6">
        <waypoint x="81.60" y="61.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="112.03" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="31" town="town02" length="137.0">
        <waypoint x="78.40" y="56.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="32" town="town02" length="66.0">
        <waypoint x="28.87" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="33" town="town02" length="72.8">
        <waypoint x="16.92" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="34" town="town02" length="138.4">
        <waypoint x="211.97" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="219.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="238.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="35" town="town02" length="123.3">
        <waypoint x="116.67" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="55.03" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="36" town="town02" length="98.0">
        <waypoint x="251.60" y="127.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="176.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="225.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="37" town="town02" length="131.7">
        <waypoint x="251.60" y="130.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="195.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="238.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="38" town="town02" length="99.1">
        <waypoint x="208.52" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="188.07" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="39" town="town02" length="62.5">
        <waypoint x="123.67" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="40" town="town02" length="92.6">
        <waypoint x="144.67" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="41" town="town02" length="80.3">
        <waypoint x="78.40" y="65.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="42" town="town02" length="87.4">
        <waypoint x="213.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="126.41" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="43" town="town02" length="137.1">
        <waypoint x="168.40" y="122.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="70.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="186.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="44" town="town02" length="98.6">
        <waypoint x="125.70" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="96.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="27.05" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="45" town="town02" length="85.4">
        <waypoint x="25.02" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="98.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="46" town="town02" length="73.3">
        <waypoint x="124.64" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="125.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="47" town="town02" length="129.6">
        <waypoint x="227.15" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="41.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="48" town="town02" length="97.3">
        <waypoint x="81.60" y="219.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="49" town="town02" length="59.4">
        <waypoint x="104.74" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="214.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="50" town="town02" length="53.3">
        <waypoint x="248.40" y="128.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.92" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="51" town="town02" length="64.5">
        <waypoint x="193.44" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="128.98" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="52" town="town02" length="73.2">
        <waypoint x="81.60" y="128.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="201.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="53" town="town02" length="139.4">
        <waypoint x="168.40" y="39.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="54" town="town02" length="76.7">
        <waypoint x="248.40" y="204.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="127.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="55" town="town02" length="64.7">
        <waypoint x="54.99" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="56" town="town02" length="74.9">
        <waypoint x="37.05" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="121.55" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="57" town="town02" length="61.3">
        <waypoint x="81.60" y="114.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="58" town="town02" length="68.8">
        <waypoint x="223.98" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="59" town="town02" length="78.3">
        <waypoint x="248.40" y="195.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="200.55" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="60" town="town02" length="70.5">
        <waypoint x="224.30" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="61" town="town02" length="102.9">
        <waypoint x="109.12" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="201.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="62" town="town02" length="121.5">
        <waypoint x="-1.60" y="24.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="35.43" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="63" town="town02" length="97.8">
        <waypoint x="29.51" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="196.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="64" town="town02" length="66.5">
        <waypoint x="24.49" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="116.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="65" town="town02" length="122.9">
        <waypoint x="111.08" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="49.66" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="66" town="town02" length="74.8">
        <waypoint x="171.60" y="184.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="67" town="town02" length="147.3">
        <waypoint x="214.60" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="207.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="133.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="68" town="town02" length="137.2">
        <waypoint x="228.36" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="222.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="213.30" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="69" town="town02" length="138.4">
        <waypoint x="251.60" y="55.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.46" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="145.13" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="70" town="town02" length="55.7">
        <waypoint x="51.51" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="107.23" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="71" town="town02" length="99.6">
        <waypoint x="223.25" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="123.69" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="72" town="town02" length="146.5">
        <waypoint x="81.60" y="29.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="73" town="town02" length="114.5">
        <waypoint x="102.76" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="45.50" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="74" town="town02" length="129.3">
        <waypoint x="127.36" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="191.98" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="75" town="town02" length="73.8">
        <waypoint x="119.26" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="45.45" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="76" town="town02" length="138.2">
        <waypoint x="248.40" y="46.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="222.92" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="77" town="town02" length="141.4">
        <waypoint x="215.42" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="35.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="78" town="town02" length="132.0">
        <waypoint x="41.87" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="79" town="town02" length="61.4">
        <waypoint x="171.60" y="222.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="134.76" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="80" town="town02" length="122.4">
        <waypoint x="248.40" y="196.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="134.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="81" town="town02" length="75.8">
        <waypoint x="251.60" y="121.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="197.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="82" town="town02" length="69.1">
        <waypoint x="248.40" y="119.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="50.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="83" town="town02" length="130.9">
        <waypoint x="171.60" y="45.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="110.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="84" town="town02" length="90.9">
        <waypoint x="105.11" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="150.54" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="195.96" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="85" town="town02" length="98.5">
        <waypoint x="168.40" y="70.06" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="199.77" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="86" town="town02" length="76.7">
        <waypoint x="137.94" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="115.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="87" town="town02" length="67.6">
        <waypoint x="78.40" y="52.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="88" town="town02" length="78.2">
        <waypoint x="233.38" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="89" town="town02" length="93.9">
        <waypoint x="171.60" y="39.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="125.39" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="90" town="town02" length="90.9">
        <waypoint x="81.60" y="108.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="199.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="91" town="town02" length="75.9">
        <waypoint x="78.40" y="136.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="61.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="92" town="town02" length="117.6">
        <waypoint x="168.40" y="197.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="153.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="93" town="town02" length="81.5">
        <waypoint x="168.40" y="54.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="198.84" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="94" town="town02" length="143.4">
        <waypoint x="102.35" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="72.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="127.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="95" town="town02" length="121.6">
        <waypoint x="140.29" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="201.10" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="96" town="town02" length="145.6">
        <waypoint x="39.25" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="97" town="town02" length="69.4">
        <waypoint x="107.66" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="48.28" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="98" town="town02" length="146.7">
        <waypoint x="134.91" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="61.57" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="99" town="town02" length="146.5">
        <waypoint x="210.31" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="137.06" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="100" town="town02" length="74.6">
        <waypoint x="1.60" y="115.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="190.32" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="101" town="town02" length="97.5">
        <waypoint x="78.40" y="69.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="109.56" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="102" town="town02" length="76.4">
        <waypoint x="103.24" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="103" town="town02" length="145.9">
        <waypoint x="194.19" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="104" town="town02" length="133.7">
        <waypoint x="78.40" y="207.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="140.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="105" town="town02" length="144.5">
        <waypoint x="114.88" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="187.15" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="236.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="106" town="town02" length="69.0">
        <waypoint x="139.83" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="40.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="107" town="town02" length="89.7">
        <waypoint x="248.40" y="233.46" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="188.63" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="108" town="town02" length="140.3">
        <waypoint x="210.13" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="219.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="238.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="109" town="town02" length="86.6">
        <waypoint x="81.60" y="47.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="130.21" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="110" town="town02" length="58.3">
        <waypoint x="168.40" y="114.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="130.02" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="111" town="town02" length="67.7">
        <waypoint x="78.40" y="182.32" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="114.58" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="112" town="town02" length="65.2">
        <waypoint x="78.40" y="45.45" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.14" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="113" town="town02" length="87.8">
        <waypoint x="105.59" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="149.51" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="193.43" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="114" town="town02" length="69.6">
        <waypoint x="78.40" y="143.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="115" town="town02" length="146.5">
        <waypoint x="207.10" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="194.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="116" town="town02" length="145.7">
        <waypoint x="81.60" y="30.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="117" town="town02" length="120.5">
        <waypoint x="39.76" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="77.92" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="118" town="town02" length="78.6">
        <waypoint x="1.60" y="133.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="58.99" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="119" town="town02" length="61.5">
        <waypoint x="44.14" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="183.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="120" town="town02" length="68.0">
        <waypoint x="135.99" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="203.97" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="121" town="town02" length="129.5">
        <waypoint x="200.18" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="122" town="town02" length="65.9">
        <waypoint x="248.40" y="126.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="213.89" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="123" town="town02" length="77.1">
        <waypoint x="140.87" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="124" town="town02" length="92.4">
        <waypoint x="168.40" y="32.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.65" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="125" town="town02" length="116.2">
        <waypoint x="218.64" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="126" town="town02" length="53.7">
        <waypoint x="118.21" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="22.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="127" town="town02" length="104.5">
        <waypoint x="225.18" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="128" town="town02" length="92.3">
        <waypoint x="171.60" y="16.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="150.02" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="129" town="town02" length="93.9">
        <waypoint x="222.17" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="206.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="130" town="town02" length="130.9">
        <waypoint x="198.56" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="148.38" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="131" town="town02" length="132.2">
        <waypoint x="168.40" y="212.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="153.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="132" town="town02" length="60.3">
        <waypoint x="45.50" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="133" town="town02" length="132.6">
        <waypoint x="81.60" y="127.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="179.41" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="134" town="town02" length="135.4">
        <waypoint x="171.60" y="124.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="178.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="135" town="town02" length="136.8">
        <waypoint x="49.36" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="117.78" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="136" town="town02" length="107.4">
        <waypoint x="78.40" y="26.59" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="137" town="town02" length="126.4">
        <waypoint x="248.40" y="34.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="217.00" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="138" town="town02" length="137.4">
        <waypoint x="1.60" y="119.24" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="187.93" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="139" town="town02" length="53.1">
        <waypoint x="199.25" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="224.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="140" town="town02" length="54.8">
        <waypoint x="78.40" y="127.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="72.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="141" town="town02" length="146.8">
        <waypoint x="248.40" y="55.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="227.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="142" town="town02" length="59.7">
        <waypoint x="54.47" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="195.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="143" town="town02" length="65.0">
        <waypoint x="168.40" y="138.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="144" town="town02" length="63.4">
        <waypoint x="251.60" y="49.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="225.91" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="145" town="town02" length="127.6">
        <waypoint x="222.76" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="219.99" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="238.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="146" town="town02" length="123.0">
        <waypoint x="171.60" y="53.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="114.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="147" town="town02" length="141.3">
        <waypoint x="50.93" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.51" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="148" town="town02" length="93.1">
        <waypoint x="78.40" y="121.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="142.71" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="149" town="town02" length="83.1">
        <waypoint x="81.60" y="23.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="64.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="150" town="town02" length="85.8">
        <waypoint x="51.48" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="200.82" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="151" town="town02" length="147.5">
        <waypoint x="1.60" y="28.66" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="102.43" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="152" town="town02" length="53.2">
        <waypoint x="1.60" y="123.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="153" town="town02" length="142.3">
        <waypoint x="119.45" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="190.61" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="154" town="town02" length="131.6">
        <waypoint x="78.40" y="206.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="96.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="155" town="town02" length="141.7">
        <waypoint x="113.16" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="156" town="town02" length="123.6">
        <waypoint x="248.40" y="116.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="55.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="157" town="town02" length="71.9">
        <waypoint x="171.60" y="190.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="189.07" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="158" town="town02" length="75.9">
        <waypoint x="81.60" y="37.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="112.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="159" town="town02" length="68.1">
        <waypoint x="251.60" y="106.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="233.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="160" town="town02" length="128.3">
        <waypoint x="223.36" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="207.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="161" town="town02" length="68.6">
        <waypoint x="248.40" y="121.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="206.36" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="162" town="town02" length="89.2">
        <waypoint x="171.60" y="188.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="204.08" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="163" town="town02" length="140.0">
        <waypoint x="-1.60" y="34.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="13.55" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="26.68" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="164" town="town02" length="88.5">
        <waypoint x="97.67" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="141.93" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="165" town="town02" length="145.6">
        <waypoint x="78.40" y="40.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="142.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="166" town="town02" length="70.3">
        <waypoint x="171.60" y="61.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="127.10" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="167" town="town02" length="104.3">
        <waypoint x="55.42" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="168" town="town02" length="140.3">
        <waypoint x="204.06" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="133.93" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="169" town="town02" length="132.9">
        <waypoint x="1.60" y="55.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="121.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="187.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="170" town="town02" length="142.4">
        <waypoint x="171.60" y="187.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="171" town="town02" length="68.6">
        <waypoint x="168.40" y="208.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="140.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="172" town="town02" length="73.7">
        <waypoint x="227.49" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="173" town="town02" length="80.9">
        <waypoint x="168.40" y="71.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="174" town="town02" length="78.2">
        <waypoint x="171.60" y="56.83" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="135.02" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="175" town="town02" length="80.1">
        <waypoint x="132.86" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="200.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="176" town="town02" length="96.4">
        <waypoint x="34.87" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="63.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="131.24" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="177" town="town02" length="78.3">
        <waypoint x="233.43" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="178" town="town02" length="143.0">
        <waypoint x="208.62" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="215.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="179" town="town02" length="116.5">
        <waypoint x="251.60" y="232.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="209.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.55" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="180" town="town02" length="54.9">
        <waypoint x="103.92" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="57.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="181" town="town02" length="71.4">
        <waypoint x="251.60" y="48.59" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="218.63" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="182" town="town02" length="78.9">
        <waypoint x="146.63" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="225.52" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="183" town="town02" length="73.8">
        <waypoint x="191.07" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="184" town="town02" length="134.8">
        <waypoint x="81.60" y="41.36" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="108.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="185" town="town02" length="98.4">
        <waypoint x="168.40" y="45.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="110.21" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="186" town="town02" length="143.6">
        <waypoint x="36.84" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="215.61" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="187" town="town02" length="69.2">
        <waypoint x="53.71" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="143.16" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="188" town="town02" length="72.9">
        <waypoint x="168.40" y="26.13" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="116.72" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="189" town="town02" length="147.8">
        <waypoint x="41.08" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="217.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="190" town="town02" length="120.3">
        <waypoint x="-1.60" y="202.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="142.14" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="82.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="191" town="town02" length="137.7">
        <waypoint x="32.50" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="63.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="192" town="town02" length="74.2">
        <waypoint x="207.05" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="132.82" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="193" town="town02" length="52.0">
        <waypoint x="203.94" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="151.92" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="194" town="town02" length="64.7">
        <waypoint x="251.60" y="111.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="195" town="town02" length="91.5">
        <waypoint x="78.40" y="65.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="47.66" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="196" town="town02" length="130.3">
        <waypoint x="168.40" y="187.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="121.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="56.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="197" town="town02" length="75.4">
        <waypoint x="81.60" y="59.19" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="134.61" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="198" town="town02" length="99.5">
        <waypoint x="221.35" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="232.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="199" town="town02" length="147.4">
        <waypoint x="168.40" y="57.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="200" town="town02" length="148.0">
        <waypoint x="81.60" y="111.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="201" town="town02" length="141.1">
        <waypoint x="143.53" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="214.08" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="210.79" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="202" town="town02" length="62.8">
        <waypoint x="209.07" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="146.26" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="203" town="town02" length="92.4">
        <waypoint x="168.40" y="57.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="206.10" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="204" town="town02" length="98.2">
        <waypoint x="45.16" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="143.39" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="205" town="town02" length="81.0">
        <waypoint x="78.40" y="224.77" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="184.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="206" town="town02" length="124.2">
        <waypoint x="33.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.55" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="207" town="town02" length="80.0">
        <waypoint x="1.60" y="134.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="214.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="208" town="town02" length="54.5">
        <waypoint x="40.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="209" town="town02" length="145.1">
        <waypoint x="138.47" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="210" town="town02" length="86.5">
        <waypoint x="208.86" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="206.71" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="211" town="town02" length="58.8">
        <waypoint x="143.27" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="202.09" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="212" town="town02" length="120.1">
        <waypoint x="1.60" y="136.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="196.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="213" town="town02" length="129.9">
        <waypoint x="1.60" y="46.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="111.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="214" town="town02" length="146.9">
        <waypoint x="39.31" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="112.75" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="215" town="town02" length="92.9">
        <waypoint x="1.60" y="129.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="222.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="216" town="town02" length="77.9">
        <waypoint x="46.13" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="124.03" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="217" town="town02" length="83.8">
        <waypoint x="12.39" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="54.29" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="218" town="town02" length="122.1">
        <waypoint x="37.57" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="219" town="town02" length="82.8">
        <waypoint x="29.26" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="63.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="112.07" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="220" town="town02" length="69.6">
        <waypoint x="168.40" y="214.76" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="186.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="221" town="town02" length="128.9">
        <waypoint x="168.40" y="119.22" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="68.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="222" town="town02" length="72.5">
        <waypoint x="123.07" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="195.59" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="223" town="town02" length="89.5">
        <waypoint x="171.60" y="16.73" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="61.46" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="224" town="town02" length="76.1">
        <waypoint x="20.09" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="225" town="town02" length="86.0">
        <waypoint x="218.17" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="132.16" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="226" town="town02" length="76.9">
        <waypoint x="61.77" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="143.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="227" town="town02" length="77.3">
        <waypoint x="251.60" y="47.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="124.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="228" town="town02" length="134.3">
        <waypoint x="168.40" y="124.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="71.44" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="229" town="town02" length="142.4">
        <waypoint x="115.03" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="186.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="141.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="230" town="town02" length="59.4">
        <waypoint x="248.40" y="113.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="207.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="231" town="town02" length="77.2">
        <waypoint x="-1.60" y="219.89" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.72" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="232" town="town02" length="68.3">
        <waypoint x="117.93" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="233" town="town02" length="81.2">
        <waypoint x="98.44" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="234" town="town02" length="143.3">
        <waypoint x="171.60" y="127.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="179.88" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="147.35" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="235" town="town02" length="133.6">
        <waypoint x="248.40" y="48.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="236" town="town02" length="143.7">
        <waypoint x="248.40" y="137.08" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="65.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="238.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="237" town="town02" length="71.8">
        <waypoint x="251.60" y="61.11" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="132.87" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="238" town="town02" length="80.6">
        <waypoint x="168.40" y="224.42" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="184.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="239" town="town02" length="139.4">
        <waypoint x="168.40" y="213.24" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="143.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="240" town="town02" length="59.4">
        <waypoint x="38.90" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="179.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="241" town="town02" length="146.8">
        <waypoint x="81.60" y="202.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="142.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="242" town="town02" length="147.5">
        <waypoint x="251.60" y="117.77" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="191.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="235.33" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="243" town="town02" length="89.2">
        <waypoint x="123.67" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="212.87" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="244" town="town02" length="66.7">
        <waypoint x="116.66" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="126.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="245" town="town02" length="130.0">
        <waypoint x="56.16" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="121.18" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="246" town="town02" length="77.9">
        <waypoint x="171.60" y="186.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="247" town="town02" length="54.5">
        <waypoint x="248.40" y="193.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="139.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="248" town="town02" length="58.6">
        <waypoint x="1.60" y="117.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="249" town="town02" length="115.7">
        <waypoint x="104.25" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="187.95" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
</routes>
