<edges>
    <edge id="EL_north_T_EL_north_top" from="EL_north_T" to="EL_north_top" type="ramp" numLanes="2" name="Skyway ramp"/>
    <edge id="EL_north_T_J2_5" from="EL_north_T" to="EL_north_T_J2_5_bay" type="arterial" numLanes="3" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="EL_north_T_J2_5.L" from="EL_north_T_J2_5_bay" to="J2_5" type="arterial" numLanes="4" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="EL_north_T_J3_5" from="EL_north_T" to="J3_5" type="arterial" numLanes="3" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="EL_north_top_EL_north_T" from="EL_north_top" to="EL_north_T" type="ramp" numLanes="2" name="Skyway ramp"/>
    <edge id="EL_north_top_EL_south_top" from="EL_north_top" to="EL_south_top" type="elevated" numLanes="2" name="Skyway"/>
    <edge id="EL_south_T_EL_south_top" from="EL_south_T" to="EL_south_top" type="ramp" numLanes="2" name="Skyway ramp"/>
    <edge id="EL_south_T_J2_0" from="EL_south_T" to="J2_0" type="arterial" numLanes="3" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="EL_south_T_J3_0" from="EL_south_T" to="EL_south_T_J3_0_bay" type="arterial" numLanes="3" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="EL_south_T_J3_0.L" from="EL_south_T_J3_0_bay" to="J3_0" type="arterial" numLanes="4" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="EL_south_top_EL_north_top" from="EL_south_top" to="EL_north_top" type="elevated" numLanes="2" name="Skyway"/>
    <edge id="EL_south_top_EL_south_T" from="EL_south_top" to="EL_south_T" type="ramp" numLanes="2" name="Skyway ramp"/>
    <edge id="J0_0_J0_1" from="J0_0" to="J0_1" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_0_J1_0" from="J0_0" to="J1_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_1_J0_0" from="J0_1" to="J0_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_1_J0_2" from="J0_1" to="J0_2" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_1_J1_1" from="J0_1" to="J1_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_2_J0_1" from="J0_2" to="J0_1" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_2_J0_3" from="J0_2" to="J0_3" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_2_J1_2" from="J0_2" to="J0_2_J1_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_2_J1_2.L" from="J0_2_J1_2_bay" to="J1_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J0_3_J0_2" from="J0_3" to="J0_3_J0_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_3_J0_2.L" from="J0_3_J0_2_bay" to="J0_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J0_3_J0_4" from="J0_3" to="J0_4" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_3_J1_3" from="J0_3" to="J1_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_4_J0_3" from="J0_4" to="J0_3" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_4_J0_5" from="J0_4" to="J0_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_4_J1_4" from="J0_4" to="J0_4_J1_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_4_J1_4.L" from="J0_4_J1_4_bay" to="J1_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J0_5_J0_4" from="J0_5" to="J0_5_J0_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_5_J0_4.L" from="J0_5_J0_4_bay" to="J0_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J0_5_J1_5" from="J0_5" to="J1_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_0_J0_0" from="J1_0" to="J0_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_0_J1_1" from="J1_0" to="J1_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_0_J2_0" from="J1_0" to="J1_0_J2_0_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_0_J2_0.L" from="J1_0_J2_0_bay" to="J2_0" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J1_1_J0_1" from="J1_1" to="J0_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_1_J1_0" from="J1_1" to="J1_0" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_1_J1_2" from="J1_1" to="J1_2" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_1_J2_1" from="J1_1" to="J2_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J0_2" from="J1_2" to="J1_2_J0_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J0_2.L" from="J1_2_J0_2_bay" to="J0_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J1_1" from="J1_2" to="J1_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J1_3" from="J1_2" to="J1_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J2_2" from="J1_2" to="J1_2_J2_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_2_J2_2.L" from="J1_2_J2_2_bay" to="J2_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J1_3_J0_3" from="J1_3" to="J0_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_3_J1_2" from="J1_3" to="J1_2" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_3_J1_4" from="J1_3" to="J1_4" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_3_J2_3" from="J1_3" to="J2_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J0_4" from="J1_4" to="J1_4_J0_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J0_4.L" from="J1_4_J0_4_bay" to="J0_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J1_3" from="J1_4" to="J1_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J1_5" from="J1_4" to="J1_5" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J2_4" from="J1_4" to="J1_4_J2_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J2_4.L" from="J1_4_J2_4_bay" to="J2_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J1_5_J0_5" from="J1_5" to="J0_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_5_J1_4" from="J1_5" to="J1_4" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_5_J2_5" from="J1_5" to="J2_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_0_EL_south_T" from="J2_0" to="EL_south_T" type="arterial" numLanes="3" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_0_J1_0" from="J2_0" to="J1_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_0_J2_1" from="J2_0" to="J2_0_J2_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_0_J2_1.L" from="J2_0_J2_1_bay" to="J2_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J1_1" from="J2_1" to="J1_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J2_0" from="J2_1" to="J2_1_J2_0_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J2_0.L" from="J2_1_J2_0_bay" to="J2_0" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J2_2" from="J2_1" to="J2_1_J2_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J2_2.L" from="J2_1_J2_2_bay" to="J2_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_J3_1" from="J2_1" to="J3_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J1_2" from="J2_2" to="J2_2_J1_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J1_2.L" from="J2_2_J1_2_bay" to="J1_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J2_1" from="J2_2" to="J2_2_J2_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J2_1.L" from="J2_2_J2_1_bay" to="J2_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J2_3" from="J2_2" to="J2_2_J2_3_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J2_3.L" from="J2_2_J2_3_bay" to="J2_3" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J3_2" from="J2_2" to="J2_2_J3_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_2_J3_2.L" from="J2_2_J3_2_bay" to="J3_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J1_3" from="J2_3" to="J1_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J2_2" from="J2_3" to="J2_3_J2_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J2_2.L" from="J2_3_J2_2_bay" to="J2_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J2_4" from="J2_3" to="J2_3_J2_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J2_4.L" from="J2_3_J2_4_bay" to="J2_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J3_3" from="J2_3" to="J3_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J1_4" from="J2_4" to="J2_4_J1_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J1_4.L" from="J2_4_J1_4_bay" to="J1_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J2_3" from="J2_4" to="J2_4_J2_3_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J2_3.L" from="J2_4_J2_3_bay" to="J2_3" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J2_5" from="J2_4" to="J2_4_J2_5_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J2_5.L" from="J2_4_J2_5_bay" to="J2_5" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J3_4" from="J2_4" to="J2_4_J3_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J3_4.L" from="J2_4_J3_4_bay" to="J3_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J2_5_EL_north_T" from="J2_5" to="EL_north_T" type="arterial" numLanes="3" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_5_J1_5" from="J2_5" to="J1_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_5_J2_4" from="J2_5" to="J2_5_J2_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_5_J2_4.L" from="J2_5_J2_4_bay" to="J2_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_EL_south_T" from="J3_0" to="EL_south_T" type="arterial" numLanes="3" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J3_1" from="J3_0" to="J3_0_J3_1_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J3_1.L" from="J3_0_J3_1_bay" to="J3_1" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J4_0" from="J3_0" to="J3_0_J4_0_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J4_0.L" from="J3_0_J4_0_bay" to="J4_0" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J2_1" from="J3_1" to="J2_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J3_0" from="J3_1" to="J3_1_J3_0_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J3_0.L" from="J3_1_J3_0_bay" to="J3_0" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J3_2" from="J3_1" to="J3_1_J3_2_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J3_2.L" from="J3_1_J3_2_bay" to="J3_2" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J4_1" from="J3_1" to="J4_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J2_2" from="J3_2" to="J3_2_J2_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J2_2.L" from="J3_2_J2_2_bay" to="J2_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J3_1" from="J3_2" to="J3_2_J3_1_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J3_1.L" from="J3_2_J3_1_bay" to="J3_1" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J3_3" from="J3_2" to="J3_2_J3_3_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J3_3.L" from="J3_2_J3_3_bay" to="J3_3" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J4_2" from="J3_2" to="J3_2_J4_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J4_2.L" from="J3_2_J4_2_bay" to="J4_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J2_3" from="J3_3" to="J2_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J3_2" from="J3_3" to="J3_3_J3_2_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J3_2.L" from="J3_3_J3_2_bay" to="J3_2" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J3_4" from="J3_3" to="J3_3_J3_4_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J3_4.L" from="J3_3_J3_4_bay" to="J3_4" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J4_3" from="J3_3" to="J4_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J2_4" from="J3_4" to="J3_4_J2_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J2_4.L" from="J3_4_J2_4_bay" to="J2_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J3_3" from="J3_4" to="J3_4_J3_3_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J3_3.L" from="J3_4_J3_3_bay" to="J3_3" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J3_5" from="J3_4" to="J3_4_J3_5_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J3_5.L" from="J3_4_J3_5_bay" to="J3_5" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J4_4" from="J3_4" to="J3_4_J4_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J4_4.L" from="J3_4_J4_4_bay" to="J4_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_5_EL_north_T" from="J3_5" to="EL_north_T" type="arterial" numLanes="3" name="Ring">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_5_J3_4" from="J3_5" to="J3_5_J3_4_bay" type="boulevard" numLanes="4">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J3_5_J3_4.L" from="J3_5_J3_4_bay" to="J3_4" type="boulevard" numLanes="5">
        <lane index="0" allow="pedestrian" width="3.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
        <lane index="4" disallow="pedestrian"/>
    </edge>
    <edge id="J3_5_J4_5" from="J3_5" to="J4_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_0_J3_0" from="J4_0" to="J3_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_0_J4_1" from="J4_0" to="J4_0_J4_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_0_J4_1.L" from="J4_0_J4_1_bay" to="J4_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_0_J5_0" from="J4_0" to="J5_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J3_1" from="J4_1" to="J3_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J4_0" from="J4_1" to="J4_1_J4_0_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J4_0.L" from="J4_1_J4_0_bay" to="J4_0" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J4_2" from="J4_1" to="J4_1_J4_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J4_2.L" from="J4_1_J4_2_bay" to="J4_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J5_1" from="J4_1" to="J5_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J3_2" from="J4_2" to="J4_2_J3_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J3_2.L" from="J4_2_J3_2_bay" to="J3_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J4_1" from="J4_2" to="J4_2_J4_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J4_1.L" from="J4_2_J4_1_bay" to="J4_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J4_3" from="J4_2" to="J4_2_J4_3_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J4_3.L" from="J4_2_J4_3_bay" to="J4_3" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J5_2" from="J4_2" to="J4_2_J5_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J5_2.L" from="J4_2_J5_2_bay" to="J5_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J3_3" from="J4_3" to="J3_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J4_2" from="J4_3" to="J4_3_J4_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J4_2.L" from="J4_3_J4_2_bay" to="J4_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J4_4" from="J4_3" to="J4_3_J4_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J4_4.L" from="J4_3_J4_4_bay" to="J4_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J5_3" from="J4_3" to="J5_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_4_J3_4" from="J4_4" to="J4_4_J3_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_4_J3_4.L" from="J4_4_J3_4_bay" to="J3_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_4_J4_3" from="J4_4" to="J4_4_J4_3_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_4_J4_3.L" from="J4_4_J4_3_bay" to="J4_3" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_4_J4_5" from="J4_4" to="J4_4_J4_5_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_4_J4_5.L" from="J4_4_J4_5_bay" to="J4_5" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_4_J5_4" from="J4_4" to="J4_4_J5_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_4_J5_4.L" from="J4_4_J5_4_bay" to="J5_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_5_J3_5" from="J4_5" to="J4_5_J3_5_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_5_J3_5.L" from="J4_5_J3_5_bay" to="J3_5" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_5_J4_4" from="J4_5" to="J4_5_J4_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_5_J4_4.L" from="J4_5_J4_4_bay" to="J4_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J4_5_J5_5" from="J4_5" to="J5_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J5_0_J4_0" from="J5_0" to="J4_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J5_0_J5_1" from="J5_0" to="J5_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_0_J6_0" from="J5_0" to="J6_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J5_1_J4_1" from="J5_1" to="J4_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_1_J5_0" from="J5_1" to="J5_0" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_1_J5_2" from="J5_1" to="J5_2" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_1_J6_1" from="J5_1" to="J6_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_2_J4_2" from="J5_2" to="J5_2_J4_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J5_2_J4_2.L" from="J5_2_J4_2_bay" to="J4_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J5_2_J5_1" from="J5_2" to="J5_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_2_J5_3" from="J5_2" to="J5_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_2_J6_2" from="J5_2" to="J5_2_J6_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J5_2_J6_2.L" from="J5_2_J6_2_bay" to="J6_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J5_3_J4_3" from="J5_3" to="J4_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_3_J5_2" from="J5_3" to="J5_2" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_3_J5_4" from="J5_3" to="J5_4" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_3_J6_3" from="J5_3" to="J6_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_4_J4_4" from="J5_4" to="J5_4_J4_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J5_4_J4_4.L" from="J5_4_J4_4_bay" to="J4_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J5_4_J5_3" from="J5_4" to="J5_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_4_J5_5" from="J5_4" to="J5_5" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_4_J6_4" from="J5_4" to="J5_4_J6_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J5_4_J6_4.L" from="J5_4_J6_4_bay" to="J6_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J5_5_J4_5" from="J5_5" to="J5_5_J4_5_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J5_5_J4_5.L" from="J5_5_J4_5_bay" to="J4_5" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J5_5_J5_4" from="J5_5" to="J5_4" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J5_5_J6_5" from="J5_5" to="J6_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_0_J5_0" from="J6_0" to="J5_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_0_J6_1" from="J6_0" to="J6_1" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_1_J5_1" from="J6_1" to="J5_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J6_1_J6_0" from="J6_1" to="J6_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_1_J6_2" from="J6_1" to="J6_1_J6_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_1_J6_2.L" from="J6_1_J6_2_bay" to="J6_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J6_2_J5_2" from="J6_2" to="J6_2_J5_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_2_J5_2.L" from="J6_2_J5_2_bay" to="J5_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J6_2_J6_1" from="J6_2" to="J6_1" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_2_J6_3" from="J6_2" to="J6_3" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_3_J5_3" from="J6_3" to="J5_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J6_3_J6_2" from="J6_3" to="J6_2" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_3_J6_4" from="J6_3" to="J6_3_J6_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_3_J6_4.L" from="J6_3_J6_4_bay" to="J6_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J6_4_J5_4" from="J6_4" to="J6_4_J5_4_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_4_J5_4.L" from="J6_4_J5_4_bay" to="J5_4" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="J6_4_J6_3" from="J6_4" to="J6_3" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_4_J6_5" from="J6_4" to="J6_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_5_J5_5" from="J6_5" to="J5_5" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J6_5_J6_4" from="J6_5" to="J6_4" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
</edges>
