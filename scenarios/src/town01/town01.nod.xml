<nodes>
    <node id="J0_0" x="0.00" y="0.00" type="priority"/>
    <node id="J0_1" x="0.00" y="110.00" type="traffic_light"/>
    <node id="J0_2" x="0.00" y="200.00" type="priority_stop"/>
    <node id="J0_3" x="0.00" y="320.00" type="priority"/>
    <node id="J1_0" x="100.00" y="0.00" type="priority_stop"/>
    <node id="J1_1" x="100.00" y="110.00" type="traffic_light"/>
    <node id="J1_2" x="100.00" y="200.00" type="traffic_light"/>
    <node id="J1_3" x="100.00" y="320.00" type="priority_stop"/>
    <node id="J2_0" x="210.00" y="0.00" type="priority"/>
    <node id="J2_1" x="210.00" y="110.00" type="traffic_light"/>
    <node id="J2_2" x="210.00" y="200.00" type="traffic_light"/>
    <node id="J2_3" x="210.00" y="320.00" type="priority"/>
    <node id="J3_0" x="320.00" y="0.00" type="priority_stop"/>
    <node id="J3_1" x="320.00" y="110.00" type="traffic_light"/>
    <node id="J3_2" x="320.00" y="200.00" type="traffic_light"/>
    <node id="J3_3" x="320.00" y="320.00" type="priority_stop"/>
    <node id="J4_0" x="400.00" y="0.00" type="priority"/>
    <node id="J4_1" x="400.00" y="110.00" type="priority_stop"/>
    <node id="J4_2" x="400.00" y="200.00" type="traffic_light"/>
    <node id="J4_3" x="400.00" y="320.00" type="priority"/>
</nodes>
