<nodes>
    <node id="J0_0" x="0.00" y="0.00" type="priority"/>
    <node id="J0_1" x="0.00" y="90.00" type="priority"/>
    <node id="J0_2" x="0.00" y="160.00" type="priority_stop"/>
    <node id="J0_3" x="0.00" y="250.00" type="priority"/>
    <node id="J1_0" x="80.00" y="0.00" type="traffic_light"/>
    <node id="J1_1" x="80.00" y="90.00" type="priority_stop"/>
    <node id="J1_2" x="80.00" y="160.00" type="priority_stop"/>
    <node id="J1_3" x="80.00" y="250.00" type="priority_stop"/>
    <node id="J2_0" x="170.00" y="0.00" type="priority_stop"/>
    <node id="J2_1" x="170.00" y="90.00" type="allway_stop"/>
    <node id="J2_2" x="170.00" y="160.00" type="traffic_light"/>
    <node id="J2_3" x="170.00" y="250.00" type="priority_stop"/>
    <node id="J3_0" x="250.00" y="0.00" type="priority"/>
    <node id="J3_1" x="250.00" y="90.00" type="priority_stop"/>
    <node id="J3_2" x="250.00" y="160.00" type="priority_stop"/>
    <node id="J3_3" x="250.00" y="250.00" type="priority"/>
</nodes>
