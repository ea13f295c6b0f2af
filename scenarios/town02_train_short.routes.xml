<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town02" length="443.0">
        <waypoint x="227.52" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="202.87" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="137.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="72.83" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="62.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="1" town="town02" length="375.5">
        <waypoint x="192.00" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="153.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="2" town="town02" length="132.3">
        <waypoint x="81.60" y="48.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="114.31" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="180.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="3" town="town02" length="279.8">
        <waypoint x="78.40" y="191.54" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="4" town="town02" length="149.3">
        <waypoint x="118.98" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="5" town="town02" length="215.2">
        <waypoint x="168.40" y="216.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="6" town="town02" length="326.9">
        <waypoint x="1.60" y="98.18" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="63.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="7" town="town02" length="258.5">
        <waypoint x="151.76" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="96.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="22.49" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="208.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="8" town="town02" length="315.8">
        <waypoint x="251.60" y="111.12" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="9" town="town02" length="317.7">
        <waypoint x="1.60" y="23.91" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="103.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="182.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="16.77" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="10" town="town02" length="216.3">
        <waypoint x="168.40" y="32.23" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="238.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="233.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="11" town="town02" length="308.0">
        <waypoint x="218.32" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="12" town="town02" length="231.3">
        <waypoint x="1.60" y="57.94" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="135.04" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="212.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="43.82" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="13" town="town02" length="382.6">
        <waypoint x="214.04" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="137.52" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="61.00" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="235.04" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="82.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="14" town="town02" length="281.8">
        <waypoint x="251.60" y="128.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="230.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="15" town="town02" length="134.7">
        <waypoint x="122.54" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="55.19" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="238.41" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="16" town="town02" length="341.7">
        <waypoint x="-1.60" y="79.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="56.76" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="125.10" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="193.43" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="17" town="town02" length="453.5">
        <waypoint x="199.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="96.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="22.44" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="46.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="111.52" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="18" town="town02" length="314.3">
        <waypoint x="251.60" y="189.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="186.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="19" town="town02" length="377.4">
        <waypoint x="22.92" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="20.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="98.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="20" town="town02" length="148.9">
        <waypoint x="251.60" y="197.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="228.26" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="21" town="town02" length="189.5">
        <waypoint x="24.47" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="34.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="82.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="16.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="22" town="town02" length="476.9">
        <waypoint x="105.48" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="238.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="23" town="town02" length="326.7">
        <waypoint x="78.40" y="221.91" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="142.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="24" town="town02" length="368.2">
        <waypoint x="225.82" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="176.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="187.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="25" town="town02" length="166.6">
        <waypoint x="148.31" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="63.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="26" town="town02" length="404.9">
        <waypoint x="248.40" y="223.34" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="20.86" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="198.78" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="131.29" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="27" town="town02" length="221.8">
        <waypoint x="1.60" y="216.03" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="44.57" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="118.51" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="192.46" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="28" town="town02" length="368.0">
        <waypoint x="1.60" y="53.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="98.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="142.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="29" town="town02" length="458.5">
        <waypoint x="203.55" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="30" town="town02" length="415.2">
        <waypoint x="251.60" y="12.17" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="31" town="town02" length="129.1">
        <waypoint x="215.99" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="228.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="233.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="32" town="town02" length="229.5">
        <waypoint x="251.60" y="207.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="216.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="140.30" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="33" town="town02" length="423.9">
        <waypoint x="190.11" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="187.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="34" town="town02" length="130.6">
        <waypoint x="168.40" y="115.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="66.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="186.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="35" town="town02" length="145.8">
        <waypoint x="251.60" y="199.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="238.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="36" town="town02" length="210.1">
        <waypoint x="248.40" y="36.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="235.00" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="153.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="37" town="town02" length="226.1">
        <waypoint x="35.72" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="111.07" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.42" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="38" town="town02" length="210.5">
        <waypoint x="-1.60" y="113.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="43.57" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="26.03" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="39" town="town02" length="225.8">
        <waypoint x="1.60" y="109.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="61.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="40" town="town02" length="299.5">
        <waypoint x="219.37" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="20.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="41" town="town02" length="382.5">
        <waypoint x="1.60" y="208.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="33.51" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="104.44" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="238.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="233.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="42" town="town02" length="171.1">
        <waypoint x="34.07" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="36.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="43" town="town02" length="295.9">
        <waypoint x="251.60" y="49.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="115.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="180.92" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="44" town="town02" length="233.7">
        <waypoint x="248.40" y="233.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="45" town="town02" length="372.8">
        <waypoint x="220.46" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="234.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="209.99" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="46" town="town02" length="448.8">
        <waypoint x="140.09" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="200.85" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="47" town="town02" length="168.6">
        <waypoint x="81.60" y="181.09" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="142.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="48" town="town02" length="306.3">
        <waypoint x="108.81" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="238.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="177.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="233.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="49" town="town02" length="201.3">
        <waypoint x="220.36" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="207.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="140.88" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="50" town="town02" length="427.7">
        <waypoint x="171.60" y="226.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="234.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="15.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="51" town="town02" length="174.6">
        <waypoint x="171.60" y="180.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="52" town="town02" length="126.8">
        <waypoint x="248.40" y="198.48" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="53" town="town02" length="370.2">
        <waypoint x="231.45" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="61.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="82.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="54" town="town02" length="450.7">
        <waypoint x="207.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="233.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="55" town="town02" length="363.3">
        <waypoint x="81.60" y="130.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="61.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="62.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="16.68" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="56" town="town02" length="401.2">
        <waypoint x="228.57" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="238.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="233.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="57" town="town02" length="228.8">
        <waypoint x="230.55" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="58" town="town02" length="212.2">
        <waypoint x="40.57" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="34.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="105.47" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="59" town="town02" length="327.7">
        <waypoint x="-1.60" y="232.28" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="82.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="11.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="60" town="town02" length="294.3">
        <waypoint x="121.12" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="61" town="town02" length="392.6">
        <waypoint x="62.16" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="15.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="82.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="234.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="61.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="62" town="town02" length="291.1">
        <waypoint x="219.28" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="61.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="63" town="town02" length="444.3">
        <waypoint x="139.29" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="96.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="64" town="town02" length="246.5">
        <waypoint x="50.64" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="177.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="116.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="54.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="65" town="town02" length="219.5">
        <waypoint x="219.83" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="66" town="town02" length="474.7">
        <waypoint x="47.66" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="36.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="115.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="194.27" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="27.97" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="107.09" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="67" town="town02" length="391.4">
        <waypoint x="1.60" y="40.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="118.51" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="196.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="29.65" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="107.92" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="68" town="town02" length="339.0">
        <waypoint x="1.60" y="128.05" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="78.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="69" town="town02" length="172.7">
        <waypoint x="78.40" y="67.84" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="142.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="70" town="town02" length="197.4">
        <waypoint x="226.27" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="223.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="71" town="town02" length="268.9">
        <waypoint x="251.60" y="62.89" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="72" town="town02" length="161.4">
        <waypoint x="-1.60" y="64.66" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="42.39" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="73" town="town02" length="353.1">
        <waypoint x="168.40" y="190.96" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="74" town="town02" length="357.7">
        <waypoint x="78.40" y="194.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="75" town="town02" length="454.3">
        <waypoint x="168.40" y="38.21" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="73.74" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="76" town="town02" length="307.5">
        <waypoint x="1.60" y="34.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="110.96" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="187.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="19.32" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="77" town="town02" length="300.6">
        <waypoint x="78.40" y="25.19" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="98.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="227.48" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="41.56" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="78" town="town02" length="378.1">
        <waypoint x="248.40" y="43.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="225.01" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="79" town="town02" length="277.4">
        <waypoint x="144.23" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="213.57" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="212.49" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="143.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="80" town="town02" length="468.6">
        <waypoint x="206.23" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="128.14" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="50.04" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="222.52" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="66.33" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="11.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="81" town="town02" length="295.3">
        <waypoint x="168.40" y="38.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="96.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="29.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="36.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="98.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="82" town="town02" length="160.4">
        <waypoint x="191.24" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="238.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="197.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="83" town="town02" length="422.0">
        <waypoint x="145.17" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="188.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="233.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="84" town="town02" length="297.2">
        <waypoint x="226.85" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="238.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="186.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="233.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="85" town="town02" length="306.1">
        <waypoint x="248.40" y="54.05" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="222.94" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="146.42" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="96.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="86" town="town02" length="311.7">
        <waypoint x="81.60" y="206.35" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="61.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="186.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="123.93" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="61.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="87" town="town02" length="473.2">
        <waypoint x="125.90" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="47.03" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="218.72" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="139.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="60.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="17.33" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="88" town="town02" length="246.0">
        <waypoint x="22.30" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="142.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="186.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="89" town="town02" length="246.4">
        <waypoint x="251.60" y="27.06" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="231.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="186.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="90" town="town02" length="375.4">
        <waypoint x="216.71" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="186.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.94" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="52.85" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="17.84" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="91" town="town02" length="293.9">
        <waypoint x="57.75" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="131.22" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="204.68" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="217.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="92" town="town02" length="362.3">
        <waypoint x="193.27" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="93" town="town02" length="157.5">
        <waypoint x="51.60" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="101.70" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="204.39" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="94" town="town02" length="205.2">
        <waypoint x="34.78" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="18.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="65.01" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="11.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="95" town="town02" length="315.6">
        <waypoint x="-1.60" y="130.17" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="65.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="62.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="96" town="town02" length="303.7">
        <waypoint x="248.40" y="218.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="11.74" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="16.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="97" town="town02" length="228.3">
        <waypoint x="37.75" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="233.26" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="18.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="182.69" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="98" town="town02" length="458.2">
        <waypoint x="248.40" y="213.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="99" town="town02" length="462.2">
        <waypoint x="123.27" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="153.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="248.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="187.68" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="122.92" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="58.15" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="100" town="town02" length="477.1">
        <waypoint x="120.27" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="199.78" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="28.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="108.23" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="187.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="233.31" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="101" town="town02" length="230.0">
        <waypoint x="251.60" y="31.75" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="108.42" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="185.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="238.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="102" town="town02" length="385.3">
        <waypoint x="251.60" y="51.49" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="128.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="205.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="217.91" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="140.86" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="103" town="town02" length="461.1">
        <waypoint x="133.94" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="74.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="18.20" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="61.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="81.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="96.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="104" town="town02" length="328.1">
        <waypoint x="110.74" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="238.80" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="50.01" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="105" town="town02" length="481.6">
        <waypoint x="132.76" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="81.60" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="61.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="11.20" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="199.99" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="143.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="106" town="town02" length="152.5">
        <waypoint x="248.40" y="125.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="248.40" y="49.02" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="218.16" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="107" town="town02" length="394.9">
        <waypoint x="78.40" y="69.36" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="21.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="99.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="1.60" y="178.16" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="11.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="108" town="town02" length="472.1">
        <waypoint x="81.60" y="114.53" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="248.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="168.40" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="153.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="109" town="town02" length="231.2">
        <waypoint x="189.17" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="184.98" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="238.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="110" town="town02" length="164.9">
        <waypoint x="-1.60" y="68.15" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="13.18" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="41.23" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="96.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="111" town="town02" length="295.4">
        <waypoint x="216.42" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="106.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="188.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="112" town="town02" length="225.7">
        <waypoint x="81.60" y="32.62" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="81.60" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="98.20" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="151.80" y="88.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="171.60" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="113" town="town02" length="370.7">
        <waypoint x="219.87" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="168.40" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="108.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="98.20" y="91.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="78.40" y="71.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="78.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="61.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="1.60" y="11.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="114" town="town02" length="130.0">
        <waypoint x="251.60" y="44.86" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="73.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="141.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="233.80" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="115" town="town02" length="223.0">
        <waypoint x="54.45" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-1.60" y="230.68" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="176.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="82.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="116" town="town02" length="151.5">
        <waypoint x="168.40" y="38.03" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="168.40" y="18.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="151.80" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="100.90" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="49.99" y="1.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="117" town="town02" length="228.2">
        <waypoint x="209.89" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="188.20" y="161.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="171.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="107.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="63.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="118" town="town02" length="219.0">
        <waypoint x="216.35" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="231.80" y="158.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="251.60" y="178.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="251.60" y="234.39" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="209.99" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="153.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="119" town="town02" length="155.7">
        <waypoint x="171.60" y="126.64" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="179.22" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="171.60" y="231.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="151.80" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="136.33" y="251.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
</routes>
