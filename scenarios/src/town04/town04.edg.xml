<edges>
    <edge id="I_E0_I_S1" from="I_E0" to="I_S1" type="highway" numLanes="2" name="Loop highway" shape="899.00,100.00,0.00 897.78,84.51,0.00 894.15,69.41,0.00 888.21,55.05,0.00 880.09,41.81,0.00 870.00,30.00,0.00 858.19,19.91,0.00 844.95,11.79,0.00 830.59,5.85,0.00 815.49,2.22,0.00 800.00,1.00,0.00"/>
    <edge id="I_E1_I_Eb" from="I_E1" to="I_Eb" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="I_Ea_I_E0" from="I_Ea" to="I_E0" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="I_Eb_I_Ea" from="I_Eb" to="I_Ea" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="I_N0_I_N1" from="I_N0" to="I_N1" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="I_N1_I_E1" from="I_N1" to="I_E1" type="highway" numLanes="2" name="Loop highway" shape="800.00,599.00,0.00 815.49,597.78,0.00 830.59,594.15,0.00 844.95,588.21,0.00 858.19,580.09,0.00 870.00,570.00,0.00 880.09,558.19,0.00 888.21,544.95,0.00 894.15,530.59,0.00 897.78,515.49,0.00 899.00,500.00,0.00"/>
    <edge id="I_S0_I_W0" from="I_S0" to="I_W0" type="highway" numLanes="2" name="Loop highway" shape="100.00,1.00,0.00 84.51,2.22,0.00 69.41,5.85,0.00 55.05,11.79,0.00 41.81,19.91,0.00 30.00,30.00,0.00 19.91,41.81,0.00 11.79,55.05,0.00 5.85,69.41,0.00 2.22,84.51,0.00 1.00,100.00,0.00"/>
    <edge id="I_S1_I_S0" from="I_S1" to="I_S0" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="I_W0_I_Wa" from="I_W0" to="I_Wa" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="I_W1_I_N0" from="I_W1" to="I_N0" type="highway" numLanes="2" name="Loop highway" shape="1.00,500.00,0.00 2.22,515.49,0.00 5.85,530.59,0.00 11.79,544.95,0.00 19.91,558.19,0.00 30.00,570.00,0.00 41.81,580.09,0.00 55.05,588.21,0.00 69.41,594.15,0.00 84.51,597.78,0.00 100.00,599.00,0.00"/>
    <edge id="I_Wa_I_Wb" from="I_Wa" to="I_Wb" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="I_Wb_I_W1" from="I_Wb" to="I_W1" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="O_E0_O_Ea" from="O_E0" to="O_Ea" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="O_E1_O_N1" from="O_E1" to="O_N1" type="highway" numLanes="2" name="Loop highway" shape="901.00,500.00,0.00 899.76,515.80,0.00 896.06,531.21,0.00 889.99,545.85,0.00 881.71,559.37,0.00 871.42,571.42,0.00 859.37,581.71,0.00 845.85,589.99,0.00 831.21,596.06,0.00 815.80,599.76,0.00 800.00,601.00,0.00"/>
    <edge id="O_Ea_O_Eb" from="O_Ea" to="O_Eb" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="O_Eb_O_E1" from="O_Eb" to="O_E1" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="O_N0_O_W1" from="O_N0" to="O_W1" type="highway" numLanes="2" name="Loop highway" shape="100.00,601.00,0.00 84.20,599.76,0.00 68.79,596.06,0.00 54.15,589.99,0.00 40.63,581.71,0.00 28.58,571.42,0.00 18.29,559.37,0.00 10.01,545.85,0.00 3.94,531.21,0.00 0.24,515.80,0.00 -1.00,500.00,0.00"/>
    <edge id="O_N1_O_N0" from="O_N1" to="O_N0" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="O_S0_O_S1" from="O_S0" to="O_S1" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="O_S1_O_E0" from="O_S1" to="O_E0" type="highway" numLanes="2" name="Loop highway" shape="800.00,-1.00,0.00 815.80,0.24,0.00 831.21,3.94,0.00 845.85,10.01,0.00 859.37,18.29,0.00 871.42,28.58,0.00 881.71,40.63,0.00 889.99,54.15,0.00 896.06,68.79,0.00 899.76,84.20,0.00 901.00,100.00,0.00"/>
    <edge id="O_W0_O_S0" from="O_W0" to="O_S0" type="highway" numLanes="2" name="Loop highway" shape="-1.00,100.00,0.00 0.24,84.20,0.00 3.94,68.79,0.00 10.01,54.15,0.00 18.29,40.63,0.00 28.58,28.58,0.00 40.63,18.29,0.00 54.15,10.01,0.00 68.79,3.94,0.00 84.20,0.24,0.00 100.00,-1.00,0.00"/>
    <edge id="O_W1_O_Wb" from="O_W1" to="O_Wb" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="O_Wa_O_W0" from="O_Wa" to="O_W0" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="O_Wb_O_Wa" from="O_Wb" to="O_Wa" type="highway" numLanes="2" name="Loop highway"/>
    <edge id="T0_0_T0_1" from="T0_0" to="T0_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T0_0_T1_0" from="T0_0" to="T1_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T0_1_T0_0" from="T0_1" to="T0_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T0_1_T0_2" from="T0_1" to="T0_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T0_1_T1_1" from="T0_1" to="T0_1_T1_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="T0_1_T1_1.L" from="T0_1_T1_1_bay" to="T1_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="T0_1_XW_in" from="T0_1" to="XW_in" type="overpass" numLanes="2" name="W bridge road"/>
    <edge id="T0_2_T0_1" from="T0_2" to="T0_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T0_2_T1_2" from="T0_2" to="T1_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T1_0_T0_0" from="T1_0" to="T0_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T1_0_T1_1" from="T1_0" to="T1_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T1_0_T2_0" from="T1_0" to="T2_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T1_1_T0_1" from="T1_1" to="T1_1_T0_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="T1_1_T0_1.L" from="T1_1_T0_1_bay" to="T0_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="T1_1_T1_0" from="T1_1" to="T1_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T1_1_T1_2" from="T1_1" to="T1_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T1_1_T2_1" from="T1_1" to="T1_1_T2_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="T1_1_T2_1.L" from="T1_1_T2_1_bay" to="T2_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="T1_2_T0_2" from="T1_2" to="T0_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T1_2_T1_1" from="T1_2" to="T1_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T1_2_T2_2" from="T1_2" to="T2_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T2_0_T1_0" from="T2_0" to="T1_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T2_0_T2_1" from="T2_0" to="T2_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T2_0_T3_0" from="T2_0" to="T3_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T2_1_T1_1" from="T2_1" to="T2_1_T1_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="T2_1_T1_1.L" from="T2_1_T1_1_bay" to="T1_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="T2_1_T2_0" from="T2_1" to="T2_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T2_1_T2_2" from="T2_1" to="T2_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T2_1_T3_1" from="T2_1" to="T2_1_T3_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="T2_1_T3_1.L" from="T2_1_T3_1_bay" to="T3_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="T2_2_T1_2" from="T2_2" to="T1_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T2_2_T2_1" from="T2_2" to="T2_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T2_2_T3_2" from="T2_2" to="T3_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T3_0_T2_0" from="T3_0" to="T2_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T3_0_T3_1" from="T3_0" to="T3_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T3_0_T4_0" from="T3_0" to="T4_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T3_1_T2_1" from="T3_1" to="T3_1_T2_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="T3_1_T2_1.L" from="T3_1_T2_1_bay" to="T2_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="T3_1_T3_0" from="T3_1" to="T3_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T3_1_T3_2" from="T3_1" to="T3_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T3_1_T4_1" from="T3_1" to="T3_1_T4_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="T3_1_T4_1.L" from="T3_1_T4_1_bay" to="T4_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="T3_2_T2_2" from="T3_2" to="T2_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T3_2_T3_1" from="T3_2" to="T3_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T3_2_T4_2" from="T3_2" to="T4_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T4_0_T3_0" from="T4_0" to="T3_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T4_0_T4_1" from="T4_0" to="T4_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T4_1_T3_1" from="T4_1" to="T4_1_T3_1_bay" type="arterial" numLanes="3">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
    </edge>
    <edge id="T4_1_T3_1.L" from="T4_1_T3_1_bay" to="T3_1" type="arterial" numLanes="4">
        <lane index="0" allow="pedestrian" width="2.50"/>
        <lane index="1" disallow="pedestrian"/>
        <lane index="2" disallow="pedestrian"/>
        <lane index="3" disallow="pedestrian"/>
    </edge>
    <edge id="T4_1_T4_0" from="T4_1" to="T4_0" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T4_1_T4_2" from="T4_1" to="T4_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T4_1_XE_in" from="T4_1" to="XE_in" type="overpass" numLanes="2" name="E bridge road"/>
    <edge id="T4_2_T3_2" from="T4_2" to="T3_2" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="T4_2_T4_1" from="T4_2" to="T4_1" type="street" numLanes="2">
        <lane index="0" allow="pedestrian" width="2.00"/>
        <lane index="1" disallow="pedestrian"/>
    </edge>
    <edge id="XE_in_T4_1" from="XE_in" to="T4_1" type="overpass" numLanes="2" name="E bridge road"/>
    <edge id="XE_in_XE_out" from="XE_in" to="XE_out" type="overpass" numLanes="2" name="E bridge"/>
    <edge id="XE_out_XE_in" from="XE_out" to="XE_in" type="overpass" numLanes="2" name="E bridge"/>
    <edge id="XW_in_T0_1" from="XW_in" to="T0_1" type="overpass" numLanes="2" name="W bridge road"/>
    <edge id="XW_in_XW_out" from="XW_in" to="XW_out" type="overpass" numLanes="2" name="W bridge"/>
    <edge id="XW_out_XW_in" from="XW_out" to="XW_in" type="overpass" numLanes="2" name="W bridge"/>
    <edge id="ramp_I_Eb_XE_in" from="I_Eb" to="XE_in" type="highway_ramp" numLanes="1" name="Ramp" shape="899.00,440.00,0.00 869.00,389.60,2.00 839.00,339.20,5.00 830.00,300.00,7.00"/>
    <edge id="ramp_I_Wa_XW_in" from="I_Wa" to="XW_in" type="highway_ramp" numLanes="1" name="Ramp" shape="1.00,160.00,0.00 31.00,210.40,2.00 61.00,260.80,5.00 70.00,300.00,7.00"/>
    <edge id="ramp_O_Ea_XE_out" from="O_Ea" to="XE_out" type="highway_ramp" numLanes="1" name="Ramp" shape="901.00,160.00,0.00 931.00,210.40,2.00 961.00,260.80,5.00 970.00,300.00,7.00"/>
    <edge id="ramp_O_Wb_XW_out" from="O_Wb" to="XW_out" type="highway_ramp" numLanes="1" name="Ramp" shape="-1.00,440.00,0.00 -31.00,389.60,2.00 -61.00,339.20,5.00 -70.00,300.00,7.00"/>
    <edge id="ramp_XE_in_I_Ea" from="XE_in" to="I_Ea" type="highway_ramp" numLanes="1" name="Ramp" shape="830.00,300.00,7.00 839.00,260.80,5.00 869.00,210.40,2.00 899.00,160.00,0.00"/>
    <edge id="ramp_XE_out_O_Eb" from="XE_out" to="O_Eb" type="highway_ramp" numLanes="1" name="Ramp" shape="970.00,300.00,7.00 961.00,339.20,5.00 931.00,389.60,2.00 901.00,440.00,0.00"/>
    <edge id="ramp_XW_in_I_Wb" from="XW_in" to="I_Wb" type="highway_ramp" numLanes="1" name="Ramp" shape="70.00,300.00,7.00 61.00,339.20,5.00 31.00,389.60,2.00 1.00,440.00,0.00"/>
    <edge id="ramp_XW_out_O_Wa" from="XW_out" to="O_Wa" type="highway_ramp" numLanes="1" name="Ramp" shape="-70.00,300.00,7.00 -61.00,260.80,5.00 -31.00,210.40,2.00 -1.00,160.00,0.00"/>
</edges>
