<?xml version='1.0' encoding='UTF-8'?>
<routes>
    <route id="18" town="town04" length="1137.2">
        <waypoint x="398.25" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="231.45" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="198.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="273.85" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="349.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="424.55" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="254.49" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="308.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="405.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="480.55" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="555.90" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="631.26" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="698.40" y="438.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
    </route>
    <route id="19" town="town04" length="1602.3">
        <waypoint x="701.60" y="338.14" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="701.60" y="416.34" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="656.02" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="591.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="499.61" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="421.41" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="365.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="234.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="228.12" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="205.15" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="280.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="362.50" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="438.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="274.44" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="353.12" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="431.80" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="448.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="448.40" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="465.70" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="20" town="town04" length="1463.6">
        <waypoint x="947.84" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="879.08" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="810.34" y="304.80" z="6.24" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="741.71" y="304.80" z="1.98" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="673.00" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="602.00" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="536.14" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="467.70" y="308.00" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="451.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="431.80" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="387.50" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="343.20" y="451.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="365.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="322.60" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="234.10" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="230.03" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="201.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="181.82" y="301.60" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="119.41" y="301.60" z="4.38" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="56.96" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
    </route>
    <route id="21" town="town04" length="1813.7">
        <waypoint x="698.40" y="377.90" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="698.40" y="321.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="682.30" y="304.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="630.00" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="558.43" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="503.00" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="414.62" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="342.70" y="301.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="323.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="323.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="306.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="230.03" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="201.33" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="181.82" y="301.60" z="0.50" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="118.41" y="301.60" z="4.45" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="54.96" y="301.60" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-17.04" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-59.03" y="304.80" z="7.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="-51.11" y="241.07" z="3.87" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-12.82" y="176.74" z="0.27" pitch="0.0" roll="0.0" yaw="59.2"/>
        <waypoint x="-5.31" y="93.56" z="0.00" pitch="0.0" roll="0.0" yaw="85.5"/>
        <waypoint x="23.81" y="26.78" z="0.00" pitch="0.0" roll="0.0" yaw="49.5"/>
        <waypoint x="93.56" y="-5.31" z="0.00" pitch="0.0" roll="0.0" yaw="4.5"/>
        <waypoint x="171.70" y="-5.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="249.47" y="-5.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="327.24" y="-5.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="405.01" y="-5.80" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="22" town="town04" length="1225.7">
        <waypoint x="427.53" y="5.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="351.48" y="5.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="275.42" y="5.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="199.36" y="5.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="123.30" y="5.80" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="50.84" y="20.00" z="0.00" pitch="0.0" roll="0.0" yaw="-148.5"/>
        <waypoint x="8.44" y="79.18" z="0.00" pitch="0.0" roll="0.0" yaw="-103.5"/>
        <waypoint x="5.80" y="154.57" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="13.85" y="178.45" z="0.36" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="43.37" y="228.07" z="3.10" pitch="0.0" roll="0.0" yaw="-59.2"/>
        <waypoint x="67.05" y="280.02" z="6.44" pitch="0.0" roll="0.0" yaw="-77.1"/>
        <waypoint x="85.37" y="295.20" z="6.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="133.59" y="295.20" z="3.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="181.82" y="298.40" z="0.50" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="244.67" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.22" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="369.75" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="432.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="451.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="451.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="466.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
    <route id="23" town="town04" length="1120.1">
        <waypoint x="379.86" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="434.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="498.14" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="557.30" y="292.00" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="573.40" y="275.40" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="221.80" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="573.40" y="168.20" z="0.00" pitch="0.0" roll="0.0" yaw="90.0"/>
        <waypoint x="556.80" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="488.18" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="419.57" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="350.95" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="282.34" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="213.72" y="151.60" z="0.00" pitch="0.0" roll="0.0" yaw="-180.0"/>
        <waypoint x="201.60" y="209.48" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="201.60" y="278.10" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="218.20" y="295.20" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="270.00" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="307.30" y="298.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
        <waypoint x="326.60" y="324.60" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="378.20" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="326.60" y="431.80" z="0.00" pitch="0.0" roll="0.0" yaw="-90.0"/>
        <waypoint x="341.20" y="448.40" z="0.00" pitch="0.0" roll="0.0" yaw="0.0"/>
    </route>
</routes>
