<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="0" town="town05" length="448.3">
        <waypoint x="303.20" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="375.80" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="437.40" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="516.44" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="587.52" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="658.60" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="681.60" y="367.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="684.80" y="423.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="1" town="town05" length="159.4">
        <waypoint x="684.80" y="208.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="681.60" y="270.26" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="681.60" y="332.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="660.60" y="351.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="2" town="town05" length="413.3">
        <waypoint x="-1.60" y="49.94" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.61" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="92.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="111.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="111.60" y="66.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="111.60" y="111.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="128.20" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="185.40" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="242.60" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="3" town="town05" length="139.2">
        <waypoint x="600.31" y="458.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="658.60" y="458.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="681.60" y="481.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="681.60" y="521.76" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="4" town="town05" length="329.8">
        <waypoint x="491.69" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="433.15" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="374.60" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="358.00" y="20.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="358.00" y="67.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="358.00" y="145.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="361.20" y="203.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="5" town="town05" length="120.4">
        <waypoint x="422.82" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="435.40" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="455.20" y="112.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="452.00" y="37.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="6" town="town05" length="458.1">
        <waypoint x="-1.60" y="330.81" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="262.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="190.43" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="114.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="49.50" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.83" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="92.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="111.60" y="19.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="7" town="town05" length="208.0">
        <waypoint x="458.40" y="433.75" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="458.40" y="367.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="484.60" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="535.40" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="586.20" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="8" town="town05" length="426.7">
        <waypoint x="553.37" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="494.85" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="436.32" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="377.80" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="358.00" y="147.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="361.20" y="217.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="358.00" y="287.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="358.00" y="365.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="9" town="town05" length="238.5">
        <waypoint x="212.00" y="274.27" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.20" y="194.98" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="215.20" y="114.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="212.00" y="37.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="10" town="town05" length="316.8">
        <waypoint x="84.00" y="235.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="139.69" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="195.40" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="221.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="224.80" y="334.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="224.80" y="423.00" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="11" town="town05" length="401.1">
        <waypoint x="464.80" y="60.45" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="468.00" y="112.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.60" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="542.60" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="600.60" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="658.60" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="675.20" y="112.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="675.20" y="54.29" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="665.10" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="12" town="town05" length="420.1">
        <waypoint x="76.64" y="455.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="137.98" y="458.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="197.40" y="455.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="260.83" y="458.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.20" y="458.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="351.60" y="484.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="351.60" y="526.78" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="351.60" y="569.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="327.40" y="591.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="13" town="town05" length="218.3">
        <waypoint x="604.08" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="531.68" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="482.60" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="387.00" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="14" town="town05" length="459.6">
        <waypoint x="468.00" y="562.25" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="468.00" y="568.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="484.60" y="585.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="552.30" y="585.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="568.40" y="568.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="568.40" y="526.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="568.40" y="484.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="587.70" y="458.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="615.00" y="455.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="658.60" y="452.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="675.20" y="435.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="675.20" y="384.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="675.20" y="334.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="15" town="town05" length="151.6">
        <waypoint x="338.80" y="34.37" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="338.80" y="20.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="322.20" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="301.90" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="241.40" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="224.80" y="19.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="16" town="town05" length="217.5">
        <waypoint x="-4.80" y="494.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="421.71" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="365.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-4.80" y="277.00" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="17" town="town05" length="186.5">
        <waypoint x="37.69" y="4.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="42.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="112.30" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="21.40" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="39.64" y="128.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="18" town="town05" length="166.2">
        <waypoint x="255.34" y="244.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="191.46" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="127.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="108.40" y="217.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="19" town="town05" length="127.7">
        <waypoint x="648.31" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="587.70" y="241.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="568.40" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="568.40" y="188.69" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="20" town="town05" length="146.3">
        <waypoint x="643.30" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="658.60" y="232.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="675.20" y="215.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="675.20" y="164.85" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="675.20" y="114.30" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="21" town="town05" length="395.7">
        <waypoint x="348.40" y="33.78" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="348.40" y="20.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="374.60" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="433.70" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="492.88" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="552.30" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="571.60" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="571.60" y="83.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="571.60" y="146.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="22" town="town05" length="349.7">
        <waypoint x="221.60" y="366.07" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="224.80" y="433.54" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="221.60" y="501.13" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="221.60" y="568.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="198.60" y="591.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="127.70" y="591.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="108.40" y="570.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="23" town="town05" length="346.9">
        <waypoint x="361.20" y="562.72" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="361.20" y="569.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="377.80" y="585.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="438.60" y="588.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="484.60" y="588.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="552.30" y="585.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="587.70" y="585.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="663.10" y="588.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="678.40" y="575.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="24" town="town05" length="422.3">
        <waypoint x="458.40" y="426.12" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="458.40" y="367.70" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="484.60" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="542.60" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="600.60" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="658.60" y="348.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="681.60" y="367.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="684.80" y="423.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="681.60" y="479.40" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="25" town="town05" length="176.2">
        <waypoint x="218.40" y="33.11" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="218.40" y="21.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="241.40" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="268.10" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="322.20" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="351.60" y="18.90" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
    </route>
    <route id="26" town="town05" length="465.1">
        <waypoint x="135.20" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="127.70" y="248.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="111.60" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="111.60" y="331.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="91.80" y="351.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="21.40" y="351.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="4.80" y="367.70" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="440.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="4.80" y="518.38" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="14.90" y="585.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="27" town="town05" length="444.8">
        <waypoint x="433.72" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="377.80" y="131.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="348.40" y="112.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="348.40" y="66.67" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="348.40" y="20.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="374.60" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="437.40" y="-4.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="515.15" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="585.70" y="-1.60" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="28" town="town05" length="251.6">
        <waypoint x="79.04" y="452.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="92.30" y="452.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="108.40" y="435.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="108.40" y="378.47" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="108.40" y="321.53" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="108.40" y="264.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="125.70" y="238.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="29" town="town05" length="223.5">
        <waypoint x="-1.60" y="559.97" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="-1.60" y="484.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="21.40" y="458.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="73.56" y="455.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="125.70" y="458.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
</routes>
