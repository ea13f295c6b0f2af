<nodes>
    <node id="I_E0" x="899.00" y="100.00" type="priority"/>
    <node id="I_E1" x="899.00" y="500.00" type="priority"/>
    <node id="I_Ea" x="899.00" y="160.00" type="priority"/>
    <node id="I_Eb" x="899.00" y="440.00" type="priority"/>
    <node id="I_N0" x="100.00" y="599.00" type="priority"/>
    <node id="I_N1" x="800.00" y="599.00" type="priority"/>
    <node id="I_S0" x="100.00" y="1.00" type="priority"/>
    <node id="I_S1" x="800.00" y="1.00" type="priority"/>
    <node id="I_W0" x="1.00" y="100.00" type="priority"/>
    <node id="I_W1" x="1.00" y="500.00" type="priority"/>
    <node id="I_Wa" x="1.00" y="160.00" type="priority"/>
    <node id="I_Wb" x="1.00" y="440.00" type="priority"/>
    <node id="O_E0" x="901.00" y="100.00" type="priority"/>
    <node id="O_E1" x="901.00" y="500.00" type="priority"/>
    <node id="O_Ea" x="901.00" y="160.00" type="priority"/>
    <node id="O_Eb" x="901.00" y="440.00" type="priority"/>
    <node id="O_N0" x="100.00" y="601.00" type="priority"/>
    <node id="O_N1" x="800.00" y="601.00" type="priority"/>
    <node id="O_S0" x="100.00" y="-1.00" type="priority"/>
    <node id="O_S1" x="800.00" y="-1.00" type="priority"/>
    <node id="O_W0" x="-1.00" y="100.00" type="priority"/>
    <node id="O_W1" x="-1.00" y="500.00" type="priority"/>
    <node id="O_Wa" x="-1.00" y="160.00" type="priority"/>
    <node id="O_Wb" x="-1.00" y="440.00" type="priority"/>
    <node id="T0_0" x="200.00" y="150.00" type="priority"/>
    <node id="T0_1" x="200.00" y="300.00" type="traffic_light"/>
    <node id="T0_1_T1_1_bay" x="285.00" y="300.00" type="priority"/>
    <node id="T0_2" x="200.00" y="450.00" type="priority"/>
    <node id="T1_0" x="325.00" y="150.00" type="priority_stop"/>
    <node id="T1_1" x="325.00" y="300.00" type="traffic_light"/>
    <node id="T1_1_T0_1_bay" x="240.00" y="300.00" type="priority"/>
    <node id="T1_1_T2_1_bay" x="410.00" y="300.00" type="priority"/>
    <node id="T1_2" x="325.00" y="450.00" type="priority_stop"/>
    <node id="T2_0" x="450.00" y="150.00" type="priority_stop"/>
    <node id="T2_1" x="450.00" y="300.00" type="traffic_light"/>
    <node id="T2_1_T1_1_bay" x="365.00" y="300.00" type="priority"/>
    <node id="T2_1_T3_1_bay" x="535.00" y="300.00" type="priority"/>
    <node id="T2_2" x="450.00" y="450.00" type="priority_stop"/>
    <node id="T3_0" x="575.00" y="150.00" type="priority_stop"/>
    <node id="T3_1" x="575.00" y="300.00" type="traffic_light"/>
    <node id="T3_1_T2_1_bay" x="490.00" y="300.00" type="priority"/>
    <node id="T3_1_T4_1_bay" x="660.00" y="300.00" type="priority"/>
    <node id="T3_2" x="575.00" y="450.00" type="priority_stop"/>
    <node id="T4_0" x="700.00" y="150.00" type="priority"/>
    <node id="T4_1" x="700.00" y="300.00" type="traffic_light"/>
    <node id="T4_1_T3_1_bay" x="615.00" y="300.00" type="priority"/>
    <node id="T4_2" x="700.00" y="450.00" type="priority"/>
    <node id="XE_in" x="830.00" y="300.00" z="7.00" type="traffic_light"/>
    <node id="XE_out" x="970.00" y="300.00" z="7.00" type="priority"/>
    <node id="XW_in" x="70.00" y="300.00" z="7.00" type="traffic_light"/>
    <node id="XW_out" x="-70.00" y="300.00" z="7.00" type="priority"/>
</nodes>
