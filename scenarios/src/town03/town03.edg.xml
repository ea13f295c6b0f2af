<edges>
    <edge id="J0_1_J0_2" from="J0_1" to="J0_2" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J0_1_J1_0" from="J0_1" to="J1_0" type="arterial" numLanes="3" name="Ring" shape="0.00,90.00,0.00 1.11,75.92,0.00 4.40,62.19,0.00 9.81,49.14,0.00 17.19,37.10,0.00 26.36,26.36,0.00 37.10,17.19,0.00 49.14,9.81,0.00 62.19,4.40,0.00 75.92,1.11,0.00 90.00,0.00,0.00">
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
    <edge id="J0_3_J1_3" from="J0_3" to="J1_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J0_3_J1_4" from="J0_3" to="J1_4" type="arterial" numLanes="3" name="Ring" shape="0.00,390.00,0.00 1.11,404.08,0.00 4.40,417.81,0.00 9.81,430.86,0.00 17.19,442.90,0.00 26.36,453.64,0.00 37.10,462.81,0.00 49.14,470.19,0.00 62.19,475.60,0.00 75.92,478.89,0.00 90.00,480.00,0.00">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_0_J0_1" from="J1_0" to="J0_1" type="arterial" numLanes="3" name="Ring" shape="90.00,0.00,0.00 75.92,1.11,0.00 62.19,4.40,0.00 49.14,9.81,0.00 37.10,17.19,0.00 26.36,26.36,0.00 17.19,37.10,0.00 9.81,49.14,0.00 4.40,62.19,0.00 1.11,75.92,0.00 0.00,90.00,0.00">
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
    <edge id="J1_2_RB_W" from="J1_2" to="RB_W" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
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
    <edge id="J1_3_J2_3" from="J1_3" to="J2_3" type="side" numLanes="2" shape="90.00,390.00,0.00 102.50,399.00,0.00 115.00,405.59,0.00 127.50,408.00,0.00 140.00,405.59,0.00 152.50,399.00,0.00 165.00,390.00,0.00 177.50,381.00,0.00 190.00,374.41,0.00 202.50,372.00,0.00 215.00,374.41,0.00 227.50,381.00,0.00 240.00,390.00,0.00">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J0_3" from="J1_4" to="J0_3" type="arterial" numLanes="3" name="Ring" shape="90.00,480.00,0.00 75.92,478.89,0.00 62.19,475.60,0.00 49.14,470.19,0.00 37.10,462.81,0.00 26.36,453.64,0.00 17.19,442.90,0.00 9.81,430.86,0.00 4.40,417.81,0.00 1.11,404.08,0.00 0.00,390.00,0.00">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J1_3" from="J1_4" to="J1_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J1_4_J2_4" from="J1_4" to="J2_4" type="arterial" numLanes="3">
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
    <edge id="J2_0_J3_0" from="J2_0" to="J3_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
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
    <edge id="J2_1_J3_1" from="J2_1" to="J3_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J2_1_RB_S" from="J2_1" to="RB_S" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_3_J1_3" from="J2_3" to="J1_3" type="side" numLanes="2" shape="240.00,390.00,0.00 227.50,381.00,0.00 215.00,374.41,0.00 202.50,372.00,0.00 190.00,374.41,0.00 177.50,381.00,0.00 165.00,390.00,0.00 152.50,399.00,0.00 140.00,405.59,0.00 127.50,408.00,0.00 115.00,405.59,0.00 102.50,399.00,0.00 90.00,390.00,0.00">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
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
    <edge id="J2_3_RB_N" from="J2_3" to="RB_N" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J2_4_J1_4" from="J2_4" to="J1_4" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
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
    <edge id="J2_4_J3_4" from="J2_4" to="J3_4" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J2_0" from="J3_0" to="J2_0" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J3_1" from="J3_0" to="J3_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_0_J4_1" from="J3_0" to="J4_1" type="arterial" numLanes="3" name="Ring" shape="390.00,0.00,0.00 404.08,1.11,0.00 417.81,4.40,0.00 430.86,9.81,0.00 442.90,17.19,0.00 453.64,26.36,0.00 462.81,37.10,0.00 470.19,49.14,0.00 475.60,62.19,0.00 478.89,75.92,0.00 480.00,90.00,0.00">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J2_1" from="J3_1" to="J2_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J3_0" from="J3_1" to="J3_0" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J3_2" from="J3_1" to="J3_2" type="side" numLanes="2" shape="390.00,90.00,0.00 399.00,102.50,0.00 405.59,115.00,0.00 408.00,127.50,0.00 405.59,140.00,0.00 399.00,152.50,0.00 390.00,165.00,0.00 381.00,177.50,0.00 374.41,190.00,0.00 372.00,202.50,0.00 374.41,215.00,0.00 381.00,227.50,0.00 390.00,240.00,0.00">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_1_J4_1" from="J3_1" to="J4_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J3_1" from="J3_2" to="J3_1" type="side" numLanes="2" shape="390.00,240.00,0.00 381.00,227.50,0.00 374.41,215.00,0.00 372.00,202.50,0.00 374.41,190.00,0.00 381.00,177.50,0.00 390.00,165.00,0.00 399.00,152.50,0.00 405.59,140.00,0.00 408.00,127.50,0.00 405.59,115.00,0.00 399.00,102.50,0.00 390.00,90.00,0.00">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_2_J3_3" from="J3_2" to="J3_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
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
    <edge id="J3_2_RB_E" from="J3_2" to="RB_E" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J2_3" from="J3_3" to="J2_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J3_2" from="J3_3" to="J3_2" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_3_J3_4" from="J3_3" to="J3_4" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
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
    <edge id="J3_4_J3_3" from="J3_4" to="J3_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J3_4_J4_3" from="J3_4" to="J4_3" type="arterial" numLanes="3" name="Ring" shape="390.00,480.00,0.00 404.08,478.89,0.00 417.81,475.60,0.00 430.86,470.19,0.00 442.90,462.81,0.00 453.64,453.64,0.00 462.81,442.90,0.00 470.19,430.86,0.00 475.60,417.81,0.00 478.89,404.08,0.00 480.00,390.00,0.00">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J3_0" from="J4_1" to="J3_0" type="arterial" numLanes="3" name="Ring" shape="480.00,90.00,0.00 478.89,75.92,0.00 475.60,62.19,0.00 470.19,49.14,0.00 462.81,37.10,0.00 453.64,26.36,0.00 442.90,17.19,0.00 430.86,9.81,0.00 417.81,4.40,0.00 404.08,1.11,0.00 390.00,0.00,0.00">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_1_J3_1" from="J4_1" to="J3_1" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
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
    <edge id="J4_2_J4_1" from="J4_2" to="J4_1" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_2_J4_3" from="J4_2" to="J4_3" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J3_3" from="J4_3" to="J3_3" type="side" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J3_4" from="J4_3" to="J3_4" type="arterial" numLanes="3" name="Ring" shape="480.00,390.00,0.00 478.89,404.08,0.00 475.60,417.81,0.00 470.19,430.86,0.00 462.81,442.90,0.00 453.64,453.64,0.00 442.90,462.81,0.00 430.86,470.19,0.00 417.81,475.60,0.00 404.08,478.89,0.00 390.00,480.00,0.00">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="J4_3_J4_2" from="J4_3" to="J4_2" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="RB_E_J3_2" from="RB_E" to="RB_E_J3_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="RB_E_J3_2.L" from="RB_E_J3_2_bay" to="J3_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="RB_E_RB_N" from="RB_E" to="RB_N" type="roundabout" numLanes="3" name="Roundabout" shape="268.00,240.00,0.00 267.30,246.23,0.00 265.23,252.15,0.00 261.89,257.46,0.00 257.46,261.89,0.00 252.15,265.23,0.00 246.23,267.30,0.00 240.00,268.00,0.00">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="RB_N_J2_3" from="RB_N" to="RB_N_J2_3_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="RB_N_J2_3.L" from="RB_N_J2_3_bay" to="J2_3" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="RB_N_RB_W" from="RB_N" to="RB_W" type="roundabout" numLanes="3" name="Roundabout" shape="240.00,268.00,0.00 233.77,267.30,0.00 227.85,265.23,0.00 222.54,261.89,0.00 218.11,257.46,0.00 214.77,252.15,0.00 212.70,246.23,0.00 212.00,240.00,0.00">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="RB_S_J2_1" from="RB_S" to="RB_S_J2_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="RB_S_J2_1.L" from="RB_S_J2_1_bay" to="J2_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="RB_S_RB_E" from="RB_S" to="RB_E" type="roundabout" numLanes="3" name="Roundabout" shape="240.00,212.00,0.00 246.23,212.70,0.00 252.15,214.77,0.00 257.46,218.11,0.00 261.89,222.54,0.00 265.23,227.85,0.00 267.30,233.77,0.00 268.00,240.00,0.00">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="RB_W_J1_2" from="RB_W" to="RB_W_J1_2_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="RB_W_J1_2.L" from="RB_W_J1_2_bay" to="J1_2" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="RB_W_RB_S" from="RB_W" to="RB_S" type="roundabout" numLanes="3" name="Roundabout" shape="212.00,240.00,0.00 212.70,233.77,0.00 214.77,227.85,0.00 218.11,222.54,0.00 222.54,218.11,0.00 227.85,214.77,0.00 233.77,212.70,0.00 240.00,212.00,0.00">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
</edges>
