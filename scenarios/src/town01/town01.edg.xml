<edges>
    <edge id="J0_0_J0_1" from="J0_0" to="J0_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_0_J1_0" from="J0_0" to="J1_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_1_J0_0" from="J0_1" to="J0_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_1_J0_2" from="J0_1" to="J0_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_1_J1_1" from="J0_1" to="J1_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_2_J0_1" from="J0_2" to="J0_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_2_J0_3" from="J0_2" to="J0_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_2_J1_2" from="J0_2" to="J1_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_3_J0_2" from="J0_3" to="J0_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_3_J1_3" from="J0_3" to="J1_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_0_J0_0" from="J1_0" to="J0_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_0_J1_1" from="J1_0" to="J1_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_0_J2_0" from="J1_0" to="J2_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_1_J0_1" from="J1_1" to="J0_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_1_J1_0" from="J1_1" to="J1_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_1_J2_1" from="J1_1" to="J2_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J0_2" from="J1_2" to="J0_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J1_3" from="J1_2" to="J1_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J2_2" from="J1_2" to="J2_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_3_J0_3" from="J1_3" to="J0_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_3_J1_2" from="J1_3" to="J1_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_3_J2_3" from="J1_3" to="J2_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_0_J1_0" from="J2_0" to="J1_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_0_J3_0" from="J2_0" to="J3_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J1_1" from="J2_1" to="J1_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J2_2" from="J2_1" to="J2_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J3_1" from="J2_1" to="J3_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J1_2" from="J2_2" to="J1_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J2_1" from="J2_2" to="J2_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J3_2" from="J2_2" to="J3_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J1_3" from="J2_3" to="J1_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J3_3" from="J2_3" to="J3_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J2_0" from="J3_0" to="J2_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J3_1" from="J3_0" to="J3_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J4_0" from="J3_0" to="J4_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J2_1" from="J3_1" to="J2_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J3_0" from="J3_1" to="J3_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J4_1" from="J3_1" to="J4_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J2_2" from="J3_2" to="J2_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J3_3" from="J3_2" to="J3_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J4_2" from="J3_2" to="J4_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J2_3" from="J3_3" to="J2_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J3_2" from="J3_3" to="J3_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J4_3" from="J3_3" to="J4_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_0_J3_0" from="J4_0" to="J3_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_0_J4_1" from="J4_0" to="J4_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J3_1" from="J4_1" to="J3_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J4_0" from="J4_1" to="J4_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J4_2" from="J4_1" to="J4_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J3_2" from="J4_2" to="J3_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J4_1" from="J4_2" to="J4_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J4_3" from="J4_2" to="J4_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J3_3" from="J4_3" to="J3_3" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J4_2" from="J4_3" to="J4_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
</edges>
